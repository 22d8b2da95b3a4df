// The FCL octree check against brute force with veer's GJK over every voxel cube (two libraries),
// and against the hull check: the hull contains the voxels, so a voxel hit implies a hull hit.
#include "veer/collision/octree_checker.hpp"

#include <gtest/gtest.h>

#include <random>

#include "veer/collision/distance_monitor.hpp"
#include "veer/perception/voxel_obstacles.hpp"
#include "veer/perception/voxel_octree.hpp"
#include "veer/robot/baxter.hpp"

namespace veer::collision {
namespace {

using Eigen::Vector3d;

constexpr double kResolution = 0.02;

// A random blob of voxels (union of balls of 1 to 4 voxels) about world point p.
std::vector<perception::VoxelKey> blob(std::mt19937& rng, const Vector3d& p) {
  std::uniform_int_distribution<int> offset(-3, 3);
  std::uniform_int_distribution<int> radius(1, 4);
  perception::VoxelKey centre;
  if (!perception::voxel_key(p.cast<float>(), 1.0 / kResolution, centre)) return {};
  std::vector<perception::VoxelKey> keys;
  for (int b = 0; b < 3; ++b) {
    const int cx = centre.x + offset(rng), cy = centre.y + offset(rng), cz = centre.z + offset(rng), r = radius(rng);
    for (int x = -r; x <= r; ++x)
      for (int y = -r; y <= r; ++y)
        for (int z = -r; z <= r; ++z) {
          if (x * x + y * y + z * z > r * r) continue;
          keys.push_back({static_cast<std::uint16_t>(cx + x), static_cast<std::uint16_t>(cy + y),
                          static_cast<std::uint16_t>(cz + z)});
        }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

// Smallest distance from the padded shapes to the voxel cubes (our GJK, cold, per voxel box).
double brute_force_voxels(const robot::CollisionModel& model, std::span<const Eigen::Isometry3d> X_WS,
                          std::span<const perception::VoxelKey> voxels, int only_shape = -1) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < model.shapes.size(); ++s) {
    if (only_shape >= 0 && static_cast<int>(s) != only_shape) continue;
    const geometry::PlacedShape a{model.shapes[s].shape, X_WS[s], model.shapes[s].padding};
    for (const auto& v : voxels) {
      geometry::PlacedShape b{geometry::Box::from_size(Vector3d::Constant(kResolution))};
      b.X_WS.translation() = perception::voxel_centre(v, kResolution);
      geometry::DistanceCache cache;
      best = std::min(best, geometry::distance(a, b, geometry::DistanceOptions{}, cache).distance);
    }
  }
  return best;
}

TEST(OctreeChecker, AgreesWithBruteForceAndTheHull) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft, robot::BaxterCollision::kDetailed, 0.005);
  const auto& chain = robot.chain;
  OctreeChecker octree(robot.collision);
  DistanceMonitor monitor(chain, robot.collision);
  int hits = 0, cases = 0, hull_only = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> q(7);
    for (int j = 0; j < 7; ++j)
      q[j] = chain.lower_limits()[j] + (0.2 + 0.6 * u(rng)) * (chain.upper_limits()[j] - chain.lower_limits()[j]);
    robot::LinkPoses poses(chain);
    robot::forward_kinematics(chain, q, poses);
    std::vector<Eigen::Isometry3d> X_WS(robot.collision.shapes.size());
    robot::shape_poses(robot.collision, poses, X_WS);
    const int near_shape = static_cast<int>(u(rng) * 9.99);
    const Vector3d p = X_WS[near_shape].translation() + 0.4 * Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);

    perception::ObstacleSet set;
    set.status = perception::FrameStatus::kOk;
    set.resolution_m = kResolution;
    perception::add_voxel_obstacle(blob(rng, p), set);
    octree.set_octree(set.octree());
    ASSERT_TRUE(octree.has_voxels());
    monitor.set_obstacles(set);
    const double truth = brute_force_voxels(robot.collision, X_WS, set.voxels);
    for (double inflation : {0.0, 0.01, 0.03}) {
      ++cases;
      const OctreeHit hit = octree.collide(X_WS, inflation);
      // FCL (libccd) and our GJK agree away from grazing contact.
      if (std::abs(truth - inflation) > 1e-5) {
        EXPECT_EQ(hit.hit, truth < inflation) << "seed " << seed << " inflation " << inflation << " truth " << truth;
      }
      MeasureRequest grown;
      grown.obstacle_margin_m = inflation;
      const double hull = monitor.measure(poses, grown).distance;
      if (hit.hit) {
        ++hits;
        EXPECT_LE(hull, 1e-6) << "voxel hit without hull hit, seed " << seed;
        EXPECT_LT(brute_force_voxels(robot.collision, X_WS, set.voxels, hit.shape), inflation + 1e-5);
      } else if (hull <= 0.0) {
        ++hull_only;  // the hull is larger than the voxels: contact with the hull only
      }
      // Apart, the hull clearance is a lower bound of the voxel clearance.
      if (truth > inflation) {
        EXPECT_LE(hull, truth - inflation + 1e-6) << "seed " << seed;
      }
    }
    // FCL's distance of one shape to the voxels.
    const double d = octree.distance(near_shape, X_WS[near_shape]);
    const double expected = brute_force_voxels(robot.collision, X_WS, set.voxels, near_shape);
    if (expected > 1e-4) {
      EXPECT_NEAR(d, expected, 1e-4) << "seed " << seed;
    } else {
      EXPECT_LE(d, 1e-4) << "seed " << seed;
    }
    // A shifted octree is the same as shifted voxels: shifting far away clears everything.
    EXPECT_FALSE(octree.collide(X_WS, 0.0, Vector3d(0.0, 0.0, 5.0)).hit);
  }
  EXPECT_GT(hits, cases / 5) << "the random set should contain hits";
  EXPECT_LT(hits, cases * 4 / 5) << "and misses";
  std::printf("%d cases, %d voxel hits, %d hull-only contacts\n", cases, hits, hull_only);
}

TEST(OctreeChecker, WithoutAnOctreeNothingIsHit) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  OctreeChecker octree(robot.collision);
  EXPECT_FALSE(octree.has_voxels());
  std::vector<Eigen::Isometry3d> X_WS(robot.collision.shapes.size(), Eigen::Isometry3d::Identity());
  EXPECT_FALSE(octree.collide(X_WS, 0.1).hit);
  EXPECT_TRUE(std::isinf(octree.distance(0, X_WS[0])));
}

}  // namespace
}  // namespace veer::collision
