// Adaptive DCD against fixed steps and dense ground truth.
#include "veer/collision/path_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "support/dense_truth.hpp"
#include "support/voxel_boxes.hpp"
#include "veer/geometry/capsule.hpp"
#include "veer/perception/voxel_key.hpp"
#include "veer/perception/voxel_obstacles.hpp"
#include "veer/robot/baxter.hpp"

namespace veer::collision {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;
using test::VoxelBox;

constexpr double kResolution = 0.01;

VectorXd arm(double s0, double s1, double e0, double e1, double w0, double w1, double w2) {
  VectorXd q(7);
  q << s0, s1, e0, e1, w0, w1, w2;
  return q;
}

struct Scene {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  robot::MotionBound bound{robot.chain, robot.collision};

  // Centre (world) of the hand's shape at q.
  [[nodiscard]] Vector3d hand_at(const VectorXd& q) const {
    robot::LinkPoses poses(robot.chain);
    robot::forward_kinematics(robot.chain, std::span<const double>(q.data(), 7), poses);
    const auto& s = robot.collision.shapes.back();
    return (poses.X_WL[s.link] * s.X_LS).translation();
  }
};

// A horizontal sweep of the outstretched arm about the shoulder (s0 from -0.6 to 0.6 rad).
std::vector<VectorXd> sweep() {
  return {arm(-0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0), arm(0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0)};
}

// A thin obstacle across the sweep at the hand's position halfway between two coarse samples:
// `thin` metres along the axis closest to the motion, `wide` metres along the others.
VoxelBox across_sweep(const Scene& scene, const std::vector<VectorXd>& path, double f, double thin, double wide,
                      double tall) {
  const VectorXd q = path[0] + f * (path[1] - path[0]);
  const Vector3d p = scene.hand_at(q);
  const Vector3d tangent = scene.hand_at(path[0] + (f + 1e-3) * (path[1] - path[0])) - p;
  int axis = 0;
  tangent.cwiseAbs().maxCoeff(&axis);
  Vector3d half(wide / 2, wide / 2, tall / 2);
  half[axis] = thin / 2;
  return test::voxel_box(p - half, p + half, kResolution);
}

PathCheckOptions adaptive_options() {
  PathCheckOptions o;
  o.method = StepMethod::kAdaptive;
  return o;
}

PathCheckOptions fixed_options(double step) {
  PathCheckOptions o;
  o.method = StepMethod::kFixedStep;
  o.fixed_step = step;
  return o;
}

void expect_thin_obstacle_caught(const Scene& scene, const VoxelBox& box, const char* what) {
  const std::vector<VectorXd> path = sweep();
  const auto obstacles = test::make_obstacles(std::span<const VoxelBox>(&box, 1), kResolution);
  const geometry::PlacedShape shape = box.shape(kResolution);
  const test::DenseTruth truth = test::dense_truth(scene.robot.chain, scene.robot.collision, scene.bound, path,
                                                   std::span<const geometry::PlacedShape>(&shape, 1), 0.0, 5e-4);
  ASSERT_TRUE(truth.collides) << what << ": the scene must put the obstacle across the path";

  PathChecker checker(scene.robot.chain, scene.robot.collision);
  // Fixed coarse steps (0.4 rad: the hand moves about 0.35 m per step) jump over the obstacle.
  const PathCheckResult& coarse = checker.check(path, {}, obstacles, fixed_options(0.4));
  EXPECT_EQ(coarse.status, PathStatus::kFree) << what << ": fixed coarse steps should tunnel through";
  const int coarse_checks = coarse.checks;
  const char* coarse_verdict = to_string(coarse.status);

  // The adaptive checker catches it, at or before the first colliding dense sample.
  for (bool octree : {false, true}) {
    PathCheckOptions o = adaptive_options();
    o.use_octree = octree;
    const PathCheckResult& r = checker.check(path, {}, obstacles, o);
    EXPECT_EQ(r.status, PathStatus::kCollision) << what << " octree " << octree;
    EXPECT_LE(r.collision_s, truth.first_s + 1e-9) << what;
    EXPECT_GT(r.collision_s, truth.first_s - 0.05) << what << ": reported far before the contact";
    EXPECT_EQ(r.collision.segment, 0);
    EXPECT_NEAR(r.collision.t * (path[1] - path[0]).norm(), r.collision_s, 1e-9);
    EXPECT_GE(r.link, 0);
    std::printf(
        "%s: dense first contact at s=%.4f (%d samples); adaptive (octree %d) at s=%.4f after %d checks "
        "(%s); fixed 0.4 rad: %d checks, %s\n",
        what, truth.first_s, truth.samples, octree, r.collision_s, r.checks, to_string(r.source), coarse_checks,
        coarse_verdict);
  }
}

TEST(PathChecker, ThinPlateFixedCoarseStepsMissAdaptiveCatches) {
  const Scene scene;
  const auto path = sweep();
  // Halfway between the coarse samples at s = 0.4 and 0.8 rad of the 1.2 rad sweep.
  expect_thin_obstacle_caught(scene, across_sweep(scene, path, 0.5, 0.01, 0.2, 0.2), "1 cm plate");
}

TEST(PathChecker, ThinRodFixedCoarseStepsMissAdaptiveCatches) {
  const Scene scene;
  const auto path = sweep();
  expect_thin_obstacle_caught(scene, across_sweep(scene, path, 0.5, 0.02, 0.02, 0.6), "2 cm rod");
}

// Random paths of Baxter's arm and random boxes near them; the adaptive verdict equals the dense
// ground truth: never a missed collision, and a reported collision is at or before the first
// colliding dense sample, at a configuration whose clearance is within one minimum step's motion.
TEST(PathChecker, RandomPathsAgreeWithDenseGroundTruth) {
  const Scene scene;
  const auto& chain = scene.robot.chain;
  const int cases = 200;
  int colliding = 0;
  int near_misses = 0;
  PathChecker checker(chain, scene.robot.collision);
  for (int c = 0; c < cases; ++c) {
    const unsigned seed = 1000 + c;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto random_q = [&] {
      VectorXd q(7);
      for (int j = 0; j < 7; ++j) {
        const double lo = chain.lower_limits()[j], hi = chain.upper_limits()[j];
        q[j] = lo + (0.2 + 0.6 * unit(rng)) * (hi - lo);
      }
      return q;
    };
    std::vector<VectorXd> path = {random_q()};
    const int waypoints = 2 + static_cast<int>(unit(rng) * 2);
    for (int w = 1; w < waypoints; ++w) {
      VectorXd step = random_q() - path.back();
      step *= 0.6 / std::max(0.6, step.norm());  // segments of at most 0.6 rad
      path.push_back(path.back() + step);
    }
    // Boxes of 2 to 15 cm (a third of them 1 cm plates) around points of the swept region.
    std::vector<VoxelBox> boxes;
    std::vector<geometry::PlacedShape> shapes;
    const int count = 1 + static_cast<int>(unit(rng) * 3);
    for (int b = 0; b < count; ++b) {
      const int seg = static_cast<int>(unit(rng) * (path.size() - 1));
      const VectorXd q = path[seg] + unit(rng) * (path[seg + 1] - path[seg]);
      robot::LinkPoses poses(chain);
      robot::forward_kinematics(chain, std::span<const double>(q.data(), 7), poses);
      const auto& shape = scene.robot.collision.shapes[static_cast<int>(unit(rng) * 9.99)];
      const Vector3d p = (poses.X_WL[shape.link] * shape.X_LS).translation() +
                         Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5) * 0.6;
      Vector3d half(0.01 + 0.065 * unit(rng), 0.01 + 0.065 * unit(rng), 0.01 + 0.065 * unit(rng));
      if (unit(rng) < 1.0 / 3.0) half[static_cast<int>(unit(rng) * 2.99)] = 0.005;  // a 1 cm plate
      boxes.push_back(test::voxel_box(p - half, p + half, kResolution));
      shapes.push_back(boxes.back().shape(kResolution));
    }
    const auto obstacles = test::make_obstacles(boxes, kResolution);
    const test::DenseTruth truth =
        test::dense_truth(chain, scene.robot.collision, scene.bound, path, shapes, 0.0, 2e-3);
    PathCheckOptions o = adaptive_options();
    o.use_octree = c % 5 == 0;  // the octree agrees with these hulls exactly; check it on a fifth
    const PathCheckResult& r = checker.check(path, {}, obstacles, o);
    ASSERT_TRUE(r.status == PathStatus::kFree || r.status == PathStatus::kCollision) << "seed " << seed;
    if (truth.collides) {
      ++colliding;
      EXPECT_EQ(r.status, PathStatus::kCollision) << "missed collision, seed " << seed;
      EXPECT_LE(r.collision_s, truth.first_s + 1e-9) << "seed " << seed;
    } else if (r.status == PathStatus::kCollision) {
      // The dense samples may step over a graze shallower than their own spacing; the adaptive
      // checker may not be wrong by more than its tolerances then.
      ++near_misses;
      EXPECT_LE(truth.min_clearance, 2e-3) << "false alarm, seed " << seed;
    }
    if (r.status == PathStatus::kCollision) {
      // At the reported configuration the arm is in contact, or one minimum step from it.
      const VectorXd q =
          path[r.collision.segment] + r.collision.t * (path[r.collision.segment + 1] - path[r.collision.segment]);
      robot::LinkPoses poses(chain);
      robot::forward_kinematics(chain, std::span<const double>(q.data(), 7), poses);
      const double d = test::brute_force_distance(scene.robot.collision, poses, shapes, 0.0);
      const VectorXd dir = (path[r.collision.segment + 1] - path[r.collision.segment]).normalized();
      const VectorXd q_next = q + o.min_step * dir;
      const double min_step_motion =
          scene.bound.bound(poses, std::span<const double>(q.data(), 7), std::span<const double>(q_next.data(), 7));
      EXPECT_LE(d, min_step_motion + o.epsilon_m + 1e-9) << "seed " << seed;
    }
  }
  // The random set is representative: a fair share of both verdicts.
  EXPECT_GT(colliding, cases / 5);
  EXPECT_LT(colliding, cases * 4 / 5);
  EXPECT_LE(near_misses, cases / 20);
  std::printf("%d cases: %d colliding, %d near misses\n", cases, colliding, near_misses);
}

TEST(PathChecker, PathsOfManyShortSegmentsClearOfTheObstaclesAreFree) {
  // Re-planned paths have many waypoints, some only millimetres apart. A sample at a waypoint serves the next
  // segment too, so the clearances it measured must be good for that segment's motion: a path that dense ground
  // truth finds clear by more than 2 cm is free, whatever its waypoints.
  const Scene scene;
  const auto& chain = scene.robot.chain;
  PathChecker checker(chain, scene.robot.collision);
  int clear_paths = 0;
  for (int c = 0; c < 150; ++c) {
    const unsigned seed = 5000 + c;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    VectorXd q(7);
    for (int j = 0; j < 7; ++j) {
      const double lo = chain.lower_limits()[j], hi = chain.upper_limits()[j];
      q[j] = lo + (0.3 + 0.4 * unit(rng)) * (hi - lo);
    }
    std::vector<VectorXd> path = {q};
    const int waypoints = 4 + static_cast<int>(unit(rng) * 12);
    for (int w = 1; w < waypoints; ++w) {
      VectorXd step = VectorXd::NullaryExpr(7, [&](Eigen::Index) { return unit(rng) - 0.5; });
      // Segments from 1 mm to 0.3 rad long.
      step *= (unit(rng) < 0.4 ? 1e-3 + 4e-3 * unit(rng) : 0.3 * unit(rng)) / step.norm();
      path.push_back(path.back() + step);
    }
    // One rod 60 cm long along a random direction, 5-35 cm from a random point of the swept region: its voxels'
    // bounding box is far larger than the rod, a loose early bound where the checker does not run GJK.
    const int seg = static_cast<int>(unit(rng) * (path.size() - 1));
    const VectorXd at = path[seg] + unit(rng) * (path[seg + 1] - path[seg]);
    const Vector3d centre =
        scene.hand_at(at) +
        Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized() * (0.05 + 0.3 * unit(rng));
    const Vector3d axis = Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5).normalized();
    std::vector<perception::VoxelKey> keys;
    for (double t = -0.3; t <= 0.3; t += 0.25 * kResolution) {
      const Vector3d p = centre + t * axis;
      const auto key = [&](int i) {
        return static_cast<std::uint16_t>(static_cast<int>(std::floor(p[i] / kResolution)) +
                                          perception::kVoxelKeyOffset);
      };
      const perception::VoxelKey k{key(0), key(1), key(2)};
      if (keys.empty() || !(keys.back() == k)) keys.push_back(k);
    }
    perception::ObstacleSet obstacles;
    obstacles.resolution_m = kResolution;
    obstacles.status = perception::FrameStatus::kOk;
    perception::add_voxel_obstacle(keys, obstacles);
    // Ground truth against a capsule that holds every voxel cube (each within a voxel diagonal of the axis).
    geometry::PlacedShape shape{geometry::Capsule{std::sqrt(3.0) * kResolution, 0.6}};
    shape.X_WS.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis).toRotationMatrix();
    shape.X_WS.translation() = centre;
    const test::DenseTruth truth = test::dense_truth(chain, scene.robot.collision, scene.bound, path,
                                                     std::span<const geometry::PlacedShape>(&shape, 1), 0.0, 2e-3);
    if (truth.collides || truth.min_clearance < 0.02) continue;
    ++clear_paths;
    const PathCheckResult& r = checker.check(path, {}, obstacles, adaptive_options());
    EXPECT_EQ(r.status, PathStatus::kFree)
        << "seed " << seed << ": " << to_string(r.source) << " at segment " << r.collision.segment << " of "
        << path.size() - 1 << ", truth clearance " << truth.min_clearance;
  }
  EXPECT_GT(clear_paths, 40);  // enough clear paths to mean something (64 of 150 with these seeds)
}

TEST(PathChecker, SegmentsShorterThanTheMinimumStepAreCheckedNotRefused) {
  // A step that reaches the end of its segment needs only the rest of that segment, not a whole minimum step: a
  // path cut into segments shorter than min_step, clear of a box, is free; the box at the hand collides.
  const Scene scene;
  const auto ends = sweep();
  std::vector<VectorXd> path;
  const int pieces = 120;  // 0.01 rad each, a fifth of the minimum step below
  for (int i = 0; i <= pieces; ++i) path.push_back(ends[0] + (static_cast<double>(i) / pieces) * (ends[1] - ends[0]));
  PathCheckOptions o = adaptive_options();
  o.min_step = 0.05;
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  const Vector3d hand = scene.hand_at(path[60]);
  const double half = 0.04;
  const double gap = 0.09;  // the box's top 9 cm below the hand's centre: about 4 cm of true clearance
  const VoxelBox below =
      test::voxel_box(hand - Vector3d(half, half, gap + 2 * half), hand + Vector3d(half, half, -gap), kResolution);
  const auto below_set = test::make_obstacles(std::span<const VoxelBox>(&below, 1), kResolution);
  const geometry::PlacedShape shape = below.shape(kResolution);
  const test::DenseTruth truth = test::dense_truth(scene.robot.chain, scene.robot.collision, scene.bound, path,
                                                   std::span<const geometry::PlacedShape>(&shape, 1), 0.0, 2e-3);
  ASSERT_FALSE(truth.collides);
  ASSERT_GT(truth.min_clearance, 0.02);
  const PathCheckResult& free = checker.check(path, {}, below_set, o);
  EXPECT_EQ(free.status, PathStatus::kFree) << to_string(free.source) << " at segment " << free.collision.segment
                                            << ", truth clearance " << truth.min_clearance;
  const VoxelBox at_hand =
      test::voxel_box(hand - Vector3d(half, half, half), hand + Vector3d(half, half, half), kResolution);
  const auto at_hand_set = test::make_obstacles(std::span<const VoxelBox>(&at_hand, 1), kResolution);
  EXPECT_EQ(checker.check(path, {}, at_hand_set, o).status, PathStatus::kCollision);
}

TEST(PathChecker, StepsGrowInFreeSpaceAndShrinkNearObstacles) {
  const Scene scene;
  const auto path = sweep();
  const VoxelBox box = across_sweep(scene, path, 0.5, 0.1, 0.1, 0.1);
  // Far from the path (1 m above the sweep): few, long steps.
  VoxelBox far = box;
  far.lo.z() += 100;
  far.hi.z() += 100;
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  const auto far_set = test::make_obstacles(std::span<const VoxelBox>(&far, 1), kResolution);
  const PathCheckResult& free = checker.check(path, {}, far_set, adaptive_options());
  EXPECT_EQ(free.status, PathStatus::kFree);
  const int free_checks = free.checks;
  EXPECT_NEAR(free.checked_s, (path[1] - path[0]).norm(), 1e-12);
  // Near the obstacle: steps shorten as the clearance drops.
  VoxelBox near = box;
  near.lo.z() += 20;  // 20 cm above the hand's path
  near.hi.z() += 20;
  const auto near_set = test::make_obstacles(std::span<const VoxelBox>(&near, 1), kResolution);
  const PathCheckResult& r = checker.check(path, {}, near_set, adaptive_options());
  EXPECT_EQ(r.status, PathStatus::kFree);
  EXPECT_GT(r.checks, free_checks);
  ASSERT_EQ(static_cast<int>(r.profile.size()), r.checks);
  // Step lengths follow the clearance: the shortest step is taken where the clearance is smallest.
  double min_c = 1e9, min_step_at_min_c = 0.0, max_step = 0.0;
  for (std::size_t i = 0; i + 1 < r.profile.size(); ++i) {
    const double step = r.profile[i + 1].s - r.profile[i].s;
    max_step = std::max(max_step, step);
    if (r.profile[i].clearance_m < min_c) {
      min_c = r.profile[i].clearance_m;
      min_step_at_min_c = step;
    }
  }
  EXPECT_LT(min_step_at_min_c, 0.5 * max_step);
  EXPECT_NEAR(r.min_clearance_m, min_c, 1e-12);
}

TEST(PathChecker, StartsWhereTheArmIsNow) {
  const Scene scene;
  const auto path = sweep();
  const VoxelBox box = across_sweep(scene, path, 0.25, 0.05, 0.3, 0.3);
  const auto set = test::make_obstacles(std::span<const VoxelBox>(&box, 1), kResolution);
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  EXPECT_EQ(checker.check(path, {0, 0.0}, set, adaptive_options()).status, PathStatus::kCollision);
  // Already past the obstacle: the rest of the path is free.
  const PathCheckResult& r = checker.check(path, {0, 0.6}, set, adaptive_options());
  EXPECT_EQ(r.status, PathStatus::kFree);
  EXPECT_NEAR(r.checked_s, 0.4 * (path[1] - path[0]).norm(), 1e-12);
}

TEST(PathChecker, MultiSegmentPathReportsSegmentAndParameter) {
  const Scene scene;
  const auto sweep_path = sweep();
  const VectorXd mid = 0.5 * (sweep_path[0] + sweep_path[1]);
  const std::vector<VectorXd> path = {sweep_path[0], mid, mid, sweep_path[1]};  // with a zero-length segment
  const VoxelBox box = across_sweep(scene, sweep_path, 0.75, 0.05, 0.3, 0.3);
  const auto set = test::make_obstacles(std::span<const VoxelBox>(&box, 1), kResolution);
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  const PathCheckResult& r = checker.check(path, {}, set, adaptive_options());
  ASSERT_EQ(r.status, PathStatus::kCollision);
  EXPECT_EQ(r.collision.segment, 2);
  EXPECT_GT(r.collision.t, 0.05);
  EXPECT_LT(r.collision.t, 0.5);
}

TEST(PathChecker, RequiredClearanceGrowsTheObstacles) {
  const Scene scene;
  const auto path = sweep();
  VoxelBox box = across_sweep(scene, path, 0.5, 0.1, 0.1, 0.1);
  box.lo.z() += 30;
  box.hi.z() += 30;
  const auto set = test::make_obstacles(std::span<const VoxelBox>(&box, 1), kResolution);
  const geometry::PlacedShape shape = box.shape(kResolution);
  const test::DenseTruth truth = test::dense_truth(scene.robot.chain, scene.robot.collision, scene.bound, path,
                                                   std::span<const geometry::PlacedShape>(&shape, 1), 0.0, 1e-3, false);
  ASSERT_GT(truth.min_clearance, 0.01);
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  PathCheckOptions o = adaptive_options();
  o.required_clearance_m = truth.min_clearance - 0.005;
  EXPECT_EQ(checker.check(path, {}, set, o).status, PathStatus::kFree);
  o.required_clearance_m = truth.min_clearance + 0.005;
  EXPECT_EQ(checker.check(path, {}, set, o).status, PathStatus::kCollision);
  o.use_octree = false;
  EXPECT_EQ(checker.check(path, {}, set, o).status, PathStatus::kCollision);
}

// The obstacle crosses the path while the arm moves: where it is now the path is free, where it
// will be when the arm gets there it is not (ground truth in space-time by dense sampling).
TEST(PathChecker, TimeAwareChecksWhereTheObstacleWillBe) {
  const Scene scene;
  const auto path = sweep();
  const double length = (path[1] - path[0]).norm();
  const double speed = 0.5;  // rad/s along the path: the sweep takes 2.4 s
  const VoxelBox box = across_sweep(scene, path, 0.5, 0.1, 0.1, 0.1);
  const Vector3d velocity(0.0, 0.0, -0.25);  // falls 0.3 m in the 1.2 s the arm needs to get there
  VoxelBox start = box;
  start.lo.z() += 30;
  start.hi.z() += 30;
  const auto set = test::make_obstacles(std::span<const VoxelBox>(&start, 1), kResolution);
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  EXPECT_EQ(checker.check(path, {}, set, adaptive_options()).status, PathStatus::kFree);

  TimeAware ta;
  ta.arrival_time = [&](const PathPosition& p) { return p.t * length / speed; };
  ta.velocity_W = std::span<const Vector3d>(&velocity, 1);
  const PathCheckResult& r = checker.check(path, {}, set, adaptive_options(), &ta);
  ASSERT_EQ(r.status, PathStatus::kCollision);

  // Space-time ground truth: the box at its position at the arrival time of each dense sample.
  robot::LinkPoses poses(scene.robot.chain);
  double first = -1.0;
  for (int i = 0; i <= 4000; ++i) {
    const double f = i / 4000.0;
    const VectorXd q = path[0] + f * (path[1] - path[0]);
    robot::forward_kinematics(scene.robot.chain, std::span<const double>(q.data(), 7), poses);
    geometry::PlacedShape moved = start.shape(kResolution);
    moved.X_WS.translation() += velocity * (f * length / speed);
    if (test::brute_force_distance(scene.robot.collision, poses, std::span<const geometry::PlacedShape>(&moved, 1),
                                   0.0) < 0.0) {
      first = f * length;
      break;
    }
  }
  ASSERT_GE(first, 0.0);
  EXPECT_LE(r.collision_s, first + 1e-9);
  EXPECT_GT(r.collision_s, first - 0.1);

  // Moving away instead: free, and position uncertainty that grows enough brings the alarm back.
  const Vector3d up(0.0, 0.0, 0.25);
  ta.velocity_W = std::span<const Vector3d>(&up, 1);
  EXPECT_EQ(checker.check(path, {}, set, adaptive_options(), &ta).status, PathStatus::kFree);
  ta.uncertainty_growth_mps = 1.0;
  EXPECT_EQ(checker.check(path, {}, set, adaptive_options(), &ta).status, PathStatus::kCollision);
}

TEST(PathChecker, BadInputAndUnusableFramesFailSafe) {
  const Scene scene;
  const auto path = sweep();
  const VoxelBox box = across_sweep(scene, path, 0.5, 0.1, 0.1, 0.1);
  auto set = test::make_obstacles(std::span<const VoxelBox>(&box, 1), kResolution);
  PathChecker checker(scene.robot.chain, scene.robot.collision);
  std::vector<VectorXd> short_q = {VectorXd::Zero(6), VectorXd::Zero(6)};
  EXPECT_EQ(checker.check(short_q, {}, set, adaptive_options()).status, PathStatus::kInvalidInput);
  std::vector<VectorXd> nan_path = path;
  nan_path[1][3] = std::nan("");
  EXPECT_EQ(checker.check(nan_path, {}, set, adaptive_options()).status, PathStatus::kInvalidInput);
  EXPECT_EQ(checker.check(path, {1, 0.0}, set, adaptive_options()).status, PathStatus::kInvalidInput);
  EXPECT_EQ(checker.check(path, {0, 1.5}, set, adaptive_options()).status, PathStatus::kInvalidInput);
  PathCheckOptions o = adaptive_options();
  o.min_step = 0.0;
  EXPECT_EQ(checker.check(path, {}, set, o).status, PathStatus::kInvalidInput);
  o = adaptive_options();
  o.max_checks = 3;
  EXPECT_EQ(checker.check(path, {}, set, o).status, PathStatus::kCheckLimit);
  set.status = perception::FrameStatus::kNoValidPoints;
  EXPECT_EQ(checker.check(path, {}, set, adaptive_options()).status, PathStatus::kNoObstacleData);
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  empty.resolution_m = kResolution;
  const PathCheckResult& r = checker.check(path, {}, empty, adaptive_options());
  EXPECT_EQ(r.status, PathStatus::kFree);
  EXPECT_LE(r.checks, 3);
}

}  // namespace
}  // namespace veer::collision
