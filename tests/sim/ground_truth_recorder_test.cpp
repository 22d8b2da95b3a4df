#include "ground_truth_recorder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"

namespace veer::sim {
namespace {

constexpr double kRadius = 0.1;

geometry::PlacedShape ball_at(const Eigen::Vector3d& p) {
  return {geometry::Sphere{kRadius}, Eigen::Isometry3d(Eigen::Translation3d(p)), 0.0};
}

// The crossing scenario's robot with one ball obstacle named "ball" and no static shapes.
Scenario with_one_ball() {
  Scenario s = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  s.scene = Scene();
  s.scene.add_obstacle("ball", ball_at(Eigen::Vector3d::Zero()), Motion());
  return s;
}

// One ball per collision shape of the robot, far away, except shape `near` at the origin.
std::vector<geometry::PlacedShape> arm_with_one_near_shape(const Scenario& s, std::size_t near) {
  std::vector<geometry::PlacedShape> arm;
  for (std::size_t i = 0; i < s.robot.collision.shapes.size(); ++i) {
    arm.push_back(
        ball_at(i == near ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.0, 0.0, 10.0 + static_cast<double>(i))));
  }
  return arm;
}

TEST(GroundTruthRecorder, RecordsTheClosestPairCollisionsAndTimeBelowTheSafeDistance) {
  const Scenario s = with_one_ball();
  GroundTruthRecorder truth(s);
  Report r;
  const std::size_t near = s.robot.collision.shapes.size() - 1;
  const auto arm = arm_with_one_near_shape(s, near);
  const Eigen::VectorXd q = s.waypoints.front();
  const double dt = 0.01;
  // Centres 0.5 m apart: a gap of 0.5 - 2 r (closed form for two balls).
  const std::vector<geometry::PlacedShape> far{ball_at({0.5, 0.0, 0.0})};
  EXPECT_NEAR(truth.record(0.0, dt, q, arm, far, {}, r), 0.3, 1e-9);
  EXPECT_NEAR(r.min_clearance, 0.3, 1e-9);
  EXPECT_EQ(r.min_clearance_s, 0.0);
  const int link = s.robot.collision.shapes[near].link;
  EXPECT_EQ(r.min_clearance_link, s.robot.chain.link_names()[static_cast<std::size_t>(link)]);
  EXPECT_EQ(r.min_clearance_obstacle, "ball");
  EXPECT_FALSE(r.collided);
  EXPECT_TRUE(std::isnan(r.min_static_clearance));  // no static shapes
  // 0.05 m deep: a collision from t = 0.01 on, for two steps.
  const std::vector<geometry::PlacedShape> overlapping{ball_at({0.15, 0.0, 0.0})};
  EXPECT_NEAR(truth.record(0.01, dt, q, arm, overlapping, {}, r), -0.05, 1e-9);
  EXPECT_NEAR(truth.record(0.02, dt, q, arm, overlapping, {}, r), -0.05, 1e-9);
  (void)truth.record(0.03, dt, q, arm, far, {}, r);
  EXPECT_TRUE(r.collided);
  EXPECT_EQ(r.first_collision_s, 0.01);
  EXPECT_NEAR(r.collision_time_s, 2 * dt, 1e-15);
  EXPECT_NEAR(r.min_clearance, -0.05, 1e-9);
  EXPECT_EQ(r.min_clearance_s, 0.01);
  // Below the safe distance in every step where the clearance was: the overlapping ones, and the far ones too
  // when the safe distance exceeds 0.3 m.
  const int below = s.safe_distance > 0.3 ? 4 : 2;
  EXPECT_NEAR(r.time_below_safe_s, below * dt, 1e-15);
  EXPECT_FALSE(r.inexact_ground_truth);
}

TEST(GroundTruthRecorder, NotesTheFirstStepAtTheGoalAndTheStaticClearance) {
  const Scenario s = with_one_ball();
  GroundTruthRecorder truth(s);
  Report r;
  const auto arm = arm_with_one_near_shape(s, 0);
  const std::vector<geometry::PlacedShape> wall{ball_at({0.0, 0.7, 0.0})};
  const std::vector<geometry::PlacedShape> away{ball_at({0.0, -3.0, 0.0})};
  (void)truth.record(0.0, 0.01, s.waypoints.front(), arm, away, wall, r);
  EXPECT_NEAR(r.min_static_clearance, 0.5, 1e-9);
  EXPECT_NEAR(r.min_clearance, 2.8, 1e-9);
  EXPECT_FALSE(r.reached_goal);
  Eigen::VectorXd almost = s.goal();
  almost[0] += 0.9e-3;  // within the 1e-3 rad tolerance
  (void)truth.record(0.5, 0.01, almost, arm, away, wall, r);
  (void)truth.record(0.6, 0.01, s.goal(), arm, away, wall, r);
  EXPECT_TRUE(r.reached_goal);
  EXPECT_EQ(r.time_to_goal, 0.5);
}

TEST(GroundTruthRecorder, WritesAppearLatencyFromTruthAndPerception) {
  const Scenario s = with_one_ball();
  GroundTruthRecorder truth(s);
  Report r;
  const auto arm = arm_with_one_near_shape(s, 0);
  const Eigen::Vector3d inside = s.perception.crop_W.center();
  const Eigen::Vector3d outside = s.perception.crop_W.max() + Eigen::Vector3d::Constant(1.0);
  const std::vector<char> unseen{0}, seen{1};
  (void)truth.record(0.0, 0.01, s.waypoints.front(), arm, std::vector{ball_at(outside)}, {}, r);
  (void)truth.record(0.1, 0.01, s.waypoints.front(), arm, std::vector{ball_at(inside)}, {}, r);
  truth.observe_perception(0.15, unseen);
  truth.observe_perception(0.25, seen);
  truth.write_latencies(r);
  ASSERT_EQ(r.obstacles.size(), 1u);
  EXPECT_EQ(r.obstacles[0].name, "ball");
  ASSERT_EQ(r.obstacles[0].appear.size(), 1u);
  EXPECT_EQ(r.obstacles[0].appear[0].t_true_s, 0.1);
  EXPECT_NEAR(r.appear_latency_s, 0.15, 1e-12);
  EXPECT_EQ(r.appear_missed, 0);
  EXPECT_TRUE(std::isnan(r.clear_latency_s));
}

TEST(GroundTruthRecorder, AnUnusableSetRepresentsNothing) {
  const Scenario s = with_one_ball();
  const GroundTruthRecorder truth(s);
  perception::ObstacleSet set;  // status kBadInput
  std::vector<char> seen{1, 1, 1};
  truth.represented_in(set, std::vector{ball_at(Eigen::Vector3d::Zero())}, seen);
  EXPECT_EQ(seen, std::vector<char>{0});
}

}  // namespace
}  // namespace veer::sim
