// The industry's baselines in the closed loop, asserted by ground truth on short runs at a reduced camera
// resolution: speed and separation monitoring stops for a tote slid into the path and resumes once it is gone;
// the global re-plan goes around a hand resting on the path and reaches the goal; both give the same run twice.
#include <gtest/gtest.h>

#include <string>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"

namespace veer::sim {
namespace {

// A quarter of the Kinect's resolution (the global re-plan needs 192 x 159 to see the resting hand's edge well
// enough: at 128 x 106 its re-planned path ends too close to the hand to plan again).
RunOptions quick(int width = 128, int height = 106) {
  RunOptions o;
  o.camera_width = width;
  o.camera_height = height;
  return o;
}

Scenario scenario(const std::string& file, double duration) {
  Scenario s = io::read_scenario_file(test::source_file("data/scenarios/" + file));
  s.duration_s = duration;
  return s;
}

void expect_same_run(const Scenario& s, const PolicyInfo& policy, const RunOptions& options, const Report& first) {
  const ReportJsonOptions no_timing{.timing = false};
  EXPECT_EQ(report_json(run_closed_loop(s, policy, options).report, no_timing), report_json(first, no_timing));
}

TEST(BaselinePolicies, SpeedAndSeparationMonitoringStopsForABlockedPathAndResumesWhenItClears) {
  // clears_later.yaml: the tote is in the path from 1.4 s to 5.0 s and gone by 6.2 s.
  const Scenario s = scenario("clears_later.yaml", 8.0);
  const PolicyInfo& ssm = *find_policy("ssm_stop");
  const RunResult r = run_closed_loop(s, ssm, quick());
  EXPECT_EQ(r.report.policy, "ssm_stop");
  EXPECT_FALSE(r.report.collided) << "min clearance " << r.report.min_clearance;
  EXPECT_GT(r.report.min_clearance, 0.0);
  EXPECT_GE(r.report.stops, 1);
  EXPECT_EQ(r.report.replans, 0) << "it never leaves its path";
  // It waited while the tote was in the way, then went on along its path to the goal.
  EXPECT_GT(r.report.time_stopped_s, 2.0);
  ASSERT_TRUE(r.report.reached_goal);
  EXPECT_GT(r.report.time_to_goal, 5.0);
  EXPECT_NEAR(r.report.joint_path_length_ratio, 1.0, 0.05);
  expect_same_run(s, ssm, quick(), r.report);
}

TEST(BaselinePolicies, TheGlobalReplanGoesAroundAHandRestingOnThePathAndReachesTheGoal) {
  // resting_hand.yaml: the hand rests on the straight path from 1.3 s on (following the path collides there, which
  // ScenarioSuite.TheBaselineCollidesWhereAvoidanceIsNeeded checks).
  const Scenario s = scenario("resting_hand.yaml", 7.0);
  ASSERT_TRUE(s.expect.baseline_collides);
  const RunOptions options = quick(192, 159);
  const PolicyInfo& replan = *find_policy("replan_global");
  const RunResult r = run_closed_loop(s, replan, options);
  EXPECT_EQ(r.report.policy, "replan_global");
  EXPECT_FALSE(r.report.collided) << "min clearance " << r.report.min_clearance;
  EXPECT_GE(r.report.predicted_collisions, 1);
  EXPECT_GE(r.report.stops, 1);
  EXPECT_GE(r.report.replans, 1);
  ASSERT_TRUE(r.report.reached_goal);
  EXPECT_EQ(r.report.rejected_decisions, 0);
  // Around the hand: a longer path than the straight one.
  EXPECT_GT(r.report.joint_path_length_ratio, 1.05);
  expect_same_run(s, replan, options, r.report);
}

}  // namespace
}  // namespace veer::sim
