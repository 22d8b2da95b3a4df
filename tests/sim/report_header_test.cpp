#include "report_header.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"

namespace veer::sim {
namespace {

TEST(ReportHeader, NamesEachProcessingDelay) {
  EXPECT_EQ(delay_name({DelayMode::kNone, 0.0}), "none");
  EXPECT_EQ(delay_name({DelayMode::kMeasured, 0.0}), "measured");
  EXPECT_EQ(delay_name({DelayMode::kFixed, 0.05}), "fixed 0.05 s");
}

TEST(ReportHeader, DescribesTheRunBeforeItsFirstStep) {
  Scenario s = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  s.delay = {DelayMode::kFixed, 0.1};
  ScenarioCamera camera = s.camera;
  camera.width = 128;
  camera.height = 106;
  const planning::JointMotionLimits limits{
      Eigen::Map<const Eigen::VectorXd>(s.robot.chain.velocity_limits().data(), s.robot.chain.dof()),
      plant_limits(s).max_acceleration};
  const planning::TimeParameterization planned(planning::JointPath(s.waypoints), limits, s.speed_scale);
  const PolicyInfo policy{"scripted", "a test policy", false, nullptr};
  const Report r = report_header(s, policy, camera, planned);
  EXPECT_EQ(r.scenario, s.name);
  EXPECT_EQ(r.description, s.description);
  EXPECT_EQ(r.source, s.source);
  EXPECT_EQ(r.robot, s.robot_source.describe());
  EXPECT_EQ(r.policy, "scripted");
  EXPECT_EQ(r.policy_summary, "a test policy");
  EXPECT_FALSE(r.avoidance);
  EXPECT_EQ(r.seed, s.seed);
  EXPECT_EQ(r.duration_s, s.duration_s);
  EXPECT_EQ(r.control_rate_hz, s.control_rate_hz);
  EXPECT_EQ(r.camera_rate_hz, s.camera.rate_hz);
  EXPECT_EQ(r.camera_width, 128);  // as rendered, not as the scenario's camera
  EXPECT_EQ(r.camera_height, 106);
  EXPECT_EQ(r.delay, "fixed 0.1 s");
  EXPECT_EQ(r.safe_distance, s.safe_distance);
  EXPECT_EQ(r.expect_feasible, s.expect.feasible);
  EXPECT_EQ(r.expect_baseline_collides, s.expect.baseline_collides);
  ASSERT_TRUE(planned.reaches_goal());
  EXPECT_EQ(r.planned_time_to_goal, planned.duration());
  // Outcomes start empty.
  EXPECT_FALSE(r.collided);
  EXPECT_TRUE(std::isnan(r.min_clearance));
  EXPECT_EQ(r.frames, 0);
  EXPECT_TRUE(r.stages.empty());
}

}  // namespace
}  // namespace veer::sim
