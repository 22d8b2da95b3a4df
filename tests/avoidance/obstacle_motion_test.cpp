#include "veer/avoidance/obstacle_motion.hpp"

#include <gtest/gtest.h>

#include "support/voxel_boxes.hpp"
#include "veer/geometry/distance.hpp"

namespace veer::avoidance {
namespace {

using Eigen::Vector3d;

constexpr double kResolution = 0.01;

perception::ObstacleSet cubes_at(std::initializer_list<Vector3d> centres, double t) {
  std::vector<test::VoxelBox> boxes;
  for (const Vector3d& c : centres) {
    boxes.push_back(test::voxel_box(c - Vector3d::Constant(0.04), c + Vector3d::Constant(0.04), kResolution));
  }
  perception::ObstacleSet set = test::make_obstacles(boxes, kResolution);
  set.timestamp_s = t;
  return set;
}

double distance_to(const geometry::ConvexPolytope& hull, const Vector3d& p) {
  geometry::PlacedShape point{geometry::Sphere{1e-9}};
  point.X_WS.translation() = p;
  geometry::DistanceCache cache;
  return geometry::distance(point, geometry::PlacedShape{hull}, geometry::DistanceOptions{}, cache).distance;
}

TEST(ObstacleTracker, EstimatesVelocitiesFromFrameToFrame) {
  ObstacleTracker tracker(TrackerOptions{3.0, 0.1, 1.0});  // no smoothing: the raw displacement over time
  const double dt = 1.0 / 30.0;
  const perception::ObstacleSet first = cubes_at({Vector3d(0.5, 0.0, 0.2), Vector3d(0.0, 1.0, 0.2)}, 0.0);
  auto v = tracker.update(first);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0], Vector3d::Zero()) << "no velocity on the first frame";
  // The first cube moves 3 cm along x, the second stays; the order of the obstacles changes.
  const perception::ObstacleSet second = cubes_at({Vector3d(0.0, 1.0, 0.2), Vector3d(0.53, 0.0, 0.2)}, dt);
  v = tracker.update(second);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_LT(v[0].norm(), 1e-9);
  const Vector3d expected = (second.obstacles[1].centroid_W - first.obstacles[0].centroid_W) / dt;
  EXPECT_GT(expected.x(), 0.5);
  EXPECT_NEAR((v[1] - expected).norm(), 0.0, 1e-9);
  EXPECT_NEAR(tracker.max_speed(), expected.norm(), 1e-9);
  // An obstacle far from every previous one (beyond max speed * dt + margin) is new: velocity zero.
  v = tracker.update(cubes_at({Vector3d(0.0, 1.0, 0.2), Vector3d(-0.8, 0.0, 0.2)}, 2 * dt));
  EXPECT_EQ(v[1], Vector3d::Zero());
  tracker.reset();
  v = tracker.update(cubes_at({Vector3d(0.0, 1.0, 0.2)}, 3 * dt));
  EXPECT_EQ(v[0], Vector3d::Zero());
}

TEST(ObstacleTracker, SmoothsMeasurements) {
  ObstacleTracker tracker(TrackerOptions{3.0, 0.1, 0.5});
  const perception::ObstacleSet first = cubes_at({Vector3d(0.5, 0.0, 0.2)}, 0.0);
  const perception::ObstacleSet second = cubes_at({Vector3d(0.6, 0.0, 0.2)}, 0.1);
  (void)tracker.update(first);
  const auto v = tracker.update(second);
  const Vector3d measured = (second.obstacles[0].centroid_W - first.obstacles[0].centroid_W) / 0.1;
  EXPECT_NEAR((v[0] - 0.5 * measured).norm(), 0.0, 1e-9) << "half of the measurement after one frame";
}

TEST(SweepObstacles, SweptHullsContainTheObstacleAllAlongItsMotion) {
  const perception::ObstacleSet set = cubes_at({Vector3d(0.5, 0.0, 0.2), Vector3d(0.0, 1.0, 0.2)}, 1.0);
  const std::vector<Vector3d> velocities = {Vector3d(1.0, 0.5, 0.0), Vector3d(0.02, 0.0, 0.0)};
  perception::ObstacleSet swept;
  sweep_obstacles(set, velocities, 0.5, 0.1, swept);
  ASSERT_EQ(swept.obstacles.size(), 2u);
  EXPECT_TRUE(swept.voxels.empty());
  EXPECT_EQ(swept.timestamp_s, 1.0);
  EXPECT_EQ(swept.status, set.status);
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    for (const Vector3d& p : set.obstacles[0].hull_W.vertices()) {
      EXPECT_LE(distance_to(swept.obstacles[0].hull_W, p + f * 0.5 * velocities[0]), 1e-6) << "f " << f;
    }
  }
  // Beyond the horizon it is not claimed.
  EXPECT_GT(distance_to(swept.obstacles[0].hull_W, set.obstacles[0].centroid_W + 0.9 * velocities[0]), 0.05);
  // The slow one is copied as it is.
  EXPECT_EQ(swept.obstacles[1].hull_W.vertex_count(), set.obstacles[1].hull_W.vertex_count());
}

}  // namespace
}  // namespace veer::avoidance
