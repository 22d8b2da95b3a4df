// The avoidance controller in the closed loop: what the baseline collides with, it avoids.
#include "veer/sim/avoidance_policy.hpp"

#include <gtest/gtest.h>

#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/default_scenario.hpp"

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

// The demo scenario with a safe distance of 0.2 m and `controller_block` (a file's text).
Scenario with_controller_block(const std::string& controller_block) {
  std::string yaml(default_scenario_yaml());
  const std::string safe = "safe_distance: 0.10";
  yaml.replace(yaml.find(safe), safe.size(), "safe_distance: 0.2");
  return io::parse_scenario(yaml + controller_block, "x.yaml", ".");
}

TEST(AvoidancePolicy, ScenarioControllerBlocksAreReadOverScaledDefaults) {
  const Scenario s = with_controller_block("controller: {plan_budget: 0.05}\n");
  const avoidance::ControllerConfig c = scenario_controller_config(s);
  EXPECT_EQ(c.safe_distance_m, 0.2);
  EXPECT_NEAR(c.stop_distance_m, 2.0 * avoidance::ControllerConfig{}.stop_distance_m, 1e-12);
  EXPECT_EQ(c.plan_budget_s, 0.05);
  try {
    (void)with_controller_block("controller: {plan_budgit: 1}\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml: controller: plan_budgit: unknown field"), std::string::npos)
        << e.what();
  }
}

// Without a block the controller gets the same scaled defaults.
TEST(AvoidancePolicy, ScenariosWithoutAControllerBlockGetTheScaledDefaults) {
  const Scenario s = with_controller_block("");
  EXPECT_FALSE(s.controller.has_value());
  const avoidance::ControllerConfig c = scenario_controller_config(s);
  const avoidance::ControllerConfig d = scenario_controller_defaults(s);
  EXPECT_EQ(c.safe_distance_m, 0.2);
  EXPECT_EQ(c.stop_distance_m, d.stop_distance_m);
  EXPECT_EQ(c.check_distance_m, d.check_distance_m);
  EXPECT_EQ(c.seed, d.seed);
}

}  // namespace
}  // namespace veer::sim
