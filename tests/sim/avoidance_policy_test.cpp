// The avoidance controller in the closed loop: what the baseline collides with, it avoids.
#include "veer/sim/avoidance_policy.hpp"

#include <gtest/gtest.h>

#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"

namespace veer::sim {
namespace {

TEST(AvoidancePolicy, IsTheDefaultPolicy) {
  const PolicyInfo* p = default_policy();
  ASSERT_NE(p, nullptr);
  EXPECT_STREQ(p->name, "avoid");
  EXPECT_TRUE(p->avoids);
}

// The default demo at the camera's full resolution (as `veer simulate` runs it): the forearm that the baseline
// hits (tests/sim/closed_loop_test.cpp) is avoided, with ground truth, and the arm still reaches its goal.
TEST(AvoidancePolicy, AvoidsTheForearmOfTheDefaultDemoAndReachesTheGoal) {
  const Scenario s = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  RunOptions o;
  o.record_replay = false;
  const RunResult r = run_closed_loop(s, *find_policy("avoid"), o);
  EXPECT_TRUE(r.report.avoidance);
  EXPECT_FALSE(r.report.collided) << "min clearance " << r.report.min_clearance << " m";
  EXPECT_GT(r.report.min_clearance, 0.0);
  EXPECT_TRUE(r.report.reached_goal);
  EXPECT_GT(r.report.stops + r.report.replans + r.report.slowdowns, 0) << "it must have reacted";
  EXPECT_EQ(r.report.rejected_decisions, 0);
}

TEST(AvoidancePolicy, ScenarioControllerBlocksAreReadOverScaledDefaults) {
  Scenario s = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  s.safe_distance = 0.2;
  s.controller_yaml = "{plan_budget: 0.05}";
  s.controller_where = "x.yaml: controller";
  const avoidance::ControllerConfig c = scenario_controller_config(s);
  EXPECT_EQ(c.safe_distance_m, 0.2);
  EXPECT_NEAR(c.stop_distance_m, 2.0 * avoidance::ControllerConfig{}.stop_distance_m, 1e-12);
  EXPECT_EQ(c.plan_budget_s, 0.05);
  s.controller_yaml = "{plan_budgit: 1}";
  try {
    (void)scenario_controller_config(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml: controller: plan_budgit: unknown field"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace veer::sim
