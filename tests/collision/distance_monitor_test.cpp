// DistanceMonitor against brute force over all pairs (cold GJK through the variant interface).
#include "veer/collision/distance_monitor.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/dense_truth.hpp"
#include "veer/perception/convex_hull.hpp"
#include "veer/robot/baxter.hpp"

namespace veer::collision {
namespace {

using Eigen::Vector3d;

// A random hull of `n` points in a ball of radius `radius` about `centre`.
geometry::ConvexPolytope random_hull(std::mt19937& rng, const Vector3d& centre, double radius, int n) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vector3d> points;
  for (int i = 0; i < n; ++i) points.push_back(centre + radius * Vector3d(g(rng), g(rng), g(rng)).normalized());
  return perception::convex_hull(points);
}

perception::ObstacleSet hull_set(std::vector<geometry::ConvexPolytope> hulls) {
  perception::ObstacleSet set;
  set.status = perception::FrameStatus::kOk;
  set.resolution_m = 0.02;
  for (auto& h : hulls) {
    Eigen::AlignedBox3d box;
    for (const auto& v : h.vertices()) box.extend(v);
    const Vector3d c = h.centroid();
    set.obstacles.push_back({std::move(h), c, box, 0, 0, 0});
  }
  return set;
}

std::vector<geometry::PlacedShape> placed(const perception::ObstacleSet& set) {
  std::vector<geometry::PlacedShape> out;
  for (const auto& o : set.obstacles) out.push_back({o.hull_W});
  return out;
}

std::vector<double> random_q(std::mt19937& rng, const robot::KinematicChain& chain) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> q(7);
  for (int j = 0; j < 7; ++j)
    q[j] = chain.lower_limits()[j] + u(rng) * (chain.upper_limits()[j] - chain.lower_limits()[j]);
  return q;
}

TEST(DistanceMonitor, MinimumAndPerLinkMatchBruteForceOverWarmFrames) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft, robot::BaxterCollision::kDetailed, 0.01);
  DistanceMonitor monitor(robot.chain, robot.collision);
  const unsigned seed = 7;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<geometry::ConvexPolytope> hulls;
  for (int k = 0; k < 3; ++k)
    hulls.push_back(random_hull(rng, Vector3d(0.6 + 0.3 * u(rng), 0.4 * u(rng), 0.3 * u(rng)), 0.12, 200));
  const auto set = hull_set(std::move(hulls));
  const auto shapes = placed(set);
  monitor.set_obstacles(set);
  robot::LinkPoses poses(robot.chain);
  std::vector<double> q = random_q(rng, robot.chain);
  int penetrating = 0;
  for (int frame = 0; frame < 300; ++frame) {
    // Small motions between frames (warm start), and a jump now and then.
    for (double& x : q) x += frame % 50 == 0 ? 0.5 * u(rng) : 0.02 * u(rng);
    robot::forward_kinematics(robot.chain, q, poses);
    int link = -1;
    const double expected = test::brute_force_distance(robot.collision, poses, shapes, 0.0, &link);
    const MonitorResult& r = monitor.measure(poses);
    ASSERT_EQ(r.status, MonitorStatus::kOk);
    EXPECT_NEAR(r.distance, expected, 1e-7) << "seed " << seed << " frame " << frame;
    EXPECT_TRUE(r.exact);
    if (expected > 1e-6) {
      // The witnesses realise the distance on the named pair.
      EXPECT_NEAR((r.p_WB - r.p_WA).norm(), r.distance, 1e-7);
      EXPECT_NEAR((r.p_WB - r.p_WA).dot(r.normal_W), r.distance, 1e-7);
      EXPECT_EQ(r.link, link);
    } else {
      ++penetrating;
    }
    EXPECT_TRUE(r.link_distance.empty());
    MeasureRequest per_link;
    per_link.per_link = true;
    const MonitorResult& p = monitor.measure(q, per_link);
    ASSERT_EQ(static_cast<int>(p.link_distance.size()), robot.chain.link_count());
    EXPECT_NEAR(p.distance, expected, 1e-7);
    for (int k = 0; k < robot.chain.link_count(); ++k) {
      robot::CollisionModel only;
      for (const auto& s : robot.collision.shapes) {
        if (s.link == k) only.shapes.push_back(s);
      }
      const double link_expected = test::brute_force_distance(only, poses, shapes, 0.0);
      if (std::isinf(link_expected)) {
        EXPECT_TRUE(std::isinf(p.link_distance[k]));
      } else {
        EXPECT_NEAR(p.link_distance[k], link_expected, 1e-7) << "seed " << seed << " frame " << frame << " link " << k;
      }
    }
  }
  EXPECT_LT(penetrating, 150) << "the random set should be mostly separated";
}

TEST(DistanceMonitor, BroadPhaseSkipsFarPairs) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  DistanceMonitor monitor(robot.chain, robot.collision);
  std::mt19937 rng(3);
  std::vector<geometry::ConvexPolytope> hulls;
  hulls.push_back(random_hull(rng, Vector3d(0.9, 0.5, 0.2), 0.1, 100));
  hulls.push_back(random_hull(rng, Vector3d(-3.0, 0.0, 0.0), 0.1, 100));
  hulls.push_back(random_hull(rng, Vector3d(0.0, -4.0, 0.0), 0.1, 100));
  const auto set = hull_set(std::move(hulls));
  monitor.set_obstacles(set);
  const std::vector<double> q(7, 0.0);
  const MonitorResult& r = monitor.measure(q);
  ASSERT_EQ(r.status, MonitorStatus::kOk);
  EXPECT_EQ(r.pairs, 30);
  EXPECT_LT(r.narrow_phase, 12);
  EXPECT_EQ(r.obstacle, 0);
  robot::LinkPoses poses(robot.chain);
  robot::forward_kinematics(robot.chain, q, poses);
  EXPECT_NEAR(r.distance, test::brute_force_distance(robot.collision, poses, placed(set), 0.0), 1e-7);
}

TEST(DistanceMonitor, NewHullsInvalidateTheWarmStart) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  DistanceMonitor monitor(robot.chain, robot.collision);
  std::mt19937 rng(5);
  const std::vector<double> q(7, 0.1);
  robot::LinkPoses poses(robot.chain);
  robot::forward_kinematics(robot.chain, q, poses);
  // The same slots get different hulls frame after frame (as the pipeline reuses its storage).
  perception::ObstacleSet set;
  for (int frame = 0; frame < 40; ++frame) {
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    std::vector<geometry::ConvexPolytope> hulls;
    for (int k = 0; k < 1 + frame % 3; ++k)
      hulls.push_back(random_hull(rng, Vector3d(0.8 + u(rng), 0.4 + u(rng), u(rng)), 0.1, 60));
    set = hull_set(std::move(hulls));
    monitor.set_obstacles(set);
    const MonitorResult& r = monitor.measure(poses);
    EXPECT_NEAR(r.distance, test::brute_force_distance(robot.collision, poses, placed(set), 0.0), 1e-7)
        << "seed 5 frame " << frame;
  }
}

TEST(DistanceMonitor, ShiftsMarginsAndCutoffs) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  DistanceMonitor monitor(robot.chain, robot.collision);
  std::mt19937 rng(9);
  std::vector<geometry::ConvexPolytope> hulls;
  hulls.push_back(random_hull(rng, Vector3d(0.9, 0.6, 0.3), 0.1, 80));
  const auto set = hull_set(std::move(hulls));
  monitor.set_obstacles(set);
  const std::vector<double> q(7, 0.0);
  const double d0 = monitor.measure(q).distance;
  ASSERT_GT(d0, 0.1);
  MeasureRequest grown;
  grown.obstacle_margin_m = 0.05;
  EXPECT_NEAR(monitor.measure(q, grown).distance, d0 - 0.05, 1e-7);
  // Shifting the obstacle equals moving its hull.
  const Vector3d shift(-0.1, 0.05, 0.02);
  MeasureRequest shifted;
  shifted.obstacle_shift_W = shift;
  std::vector<Vector3d> moved;
  for (const auto& v : set.obstacles[0].hull_W.vertices()) moved.push_back(v + shift);
  std::vector<geometry::PlacedShape> moved_shape = {{perception::convex_hull(moved)}};
  robot::LinkPoses poses(robot.chain);
  robot::forward_kinematics(robot.chain, q, poses);
  EXPECT_NEAR(monitor.measure(q, shifted).distance,
              test::brute_force_distance(robot.collision, poses, moved_shape, 0.0), 1e-7);
  // Above the cutoff only a proven lower bound is reported.
  MeasureRequest cut;
  cut.cutoff_m = 0.5 * d0;
  const MonitorResult& r = monitor.measure(q, cut);
  EXPECT_LE(r.distance, d0 + 1e-9);
  EXPECT_GT(r.distance, 0.5 * d0);
  EXPECT_FALSE(r.exact);
}

TEST(DistanceMonitor, StatusesFailSafe) {
  const auto robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  DistanceMonitor monitor(robot.chain, robot.collision);
  const std::vector<double> q(7, 0.0);
  EXPECT_EQ(monitor.measure(q).status, MonitorStatus::kNoObstacleData);
  EXPECT_EQ(monitor.measure(q).distance, -std::numeric_limits<double>::infinity());
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  monitor.set_obstacles(empty);
  EXPECT_EQ(monitor.measure(q).status, MonitorStatus::kNoObstacles);
  EXPECT_EQ(monitor.measure(q).distance, std::numeric_limits<double>::infinity());
  empty.status = perception::FrameStatus::kBadInput;
  monitor.set_obstacles(empty);
  EXPECT_EQ(monitor.measure(q).status, MonitorStatus::kNoObstacleData);
  empty.status = perception::FrameStatus::kOk;
  monitor.set_obstacles(empty);
  std::vector<double> bad(7, 0.0);
  bad[2] = std::nan("");
  EXPECT_EQ(monitor.measure(bad).status, MonitorStatus::kInvalidInput);
  EXPECT_EQ(monitor.measure(std::vector<double>(6, 0.0)).status, MonitorStatus::kInvalidInput);
  EXPECT_EQ(monitor.measure(bad).distance, -std::numeric_limits<double>::infinity());
  MeasureRequest negative;
  negative.obstacle_margin_m = -1.0;
  EXPECT_EQ(monitor.measure(q, negative).status, MonitorStatus::kInvalidInput);
  EXPECT_STREQ(to_string(MonitorStatus::kNoObstacleData), "no_obstacle_data");
}

}  // namespace
}  // namespace veer::collision
