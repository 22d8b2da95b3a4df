// Planning a scenario's global path is a step of its own after reading it: reading never plans, and the step
// gives the path that planning the file's request directly gives (same planner, clearance and seed).
#include "veer/sim/prepare_scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "veer/avoidance/global_path.hpp"
#include "veer/error.hpp"
#include "veer/io/scenario_file.hpp"

namespace veer {
namespace {

// A post across the straight path from start to goal, and a `plan` block.
std::string scenario(const std::string& plan) {
  return R"(name: planned
robot: baxter_left
start: [-0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0]
goal:  [0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0]
camera: {position: [1.8, 0.3, 0.6], look_at: [0.6, 0.3, 0.0]}
static:
  - box: {size: [0.08, 0.08, 0.25], position: [1.05, 0.25, 0.3]}
obstacles: []
duration: 2.0
)" + plan;
}

TEST(PrepareScenario, ReadingKeepsThePlanRequestAndTheStraightLine) {
  const sim::Scenario s =
      io::parse_scenario(scenario("plan: {planner: RRT, clearance: 0.01, budget: 2, seed: 3}\n"), "s.yaml", ".");
  ASSERT_EQ(s.waypoints.size(), 2u);
  ASSERT_TRUE(s.plan.has_value());
  EXPECT_EQ(s.plan->options.planner, "RRT");
  EXPECT_EQ(s.plan->clearance_m, 0.01);
  EXPECT_EQ(s.plan->options.time_budget_s, 2.0);
  EXPECT_EQ(s.plan->seed, 3u);
  const sim::Scenario defaults = io::parse_scenario(scenario("plan: {}\n"), "s.yaml", ".");
  ASSERT_TRUE(defaults.plan.has_value());
  EXPECT_EQ(defaults.plan->options.planner, planning::global_planner_options().planner);
  EXPECT_EQ(defaults.plan->clearance_m, 0.02);
  EXPECT_EQ(defaults.plan->seed, 1u);
}

// The reference is the call the scenario parser made before planning moved out of it.
TEST(PrepareScenario, GivesThePathOfPlanningTheRequestDirectly) {
  const sim::Scenario read = io::parse_scenario(scenario("plan: {clearance: 0.01, seed: 3}\n"), "s.yaml", ".");
  const sim::Scenario prepared = sim::prepare_scenario(read);
  EXPECT_FALSE(prepared.plan.has_value());
  std::vector<geometry::PlacedShape> statics;
  read.scene.static_shapes(statics);
  const planning::PlanResult direct = avoidance::plan_global_path(
      read.robot, statics, read.waypoints.front(), read.waypoints.back(), 0.01, planning::global_planner_options(), 3);
  ASSERT_EQ(direct.status, planning::PlanStatus::kSolved);
  ASSERT_TRUE(direct.path);
  const auto& expected = direct.path->waypoints();
  ASSERT_EQ(prepared.waypoints.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(prepared.waypoints[i], expected[i]) << i;
  // Same seed, same path.
  EXPECT_EQ(sim::prepare_scenario(read).waypoints, prepared.waypoints);
}

TEST(PrepareScenario, ReturnsAScenarioWithoutARequestAsItIs) {
  const sim::Scenario read = io::parse_scenario(scenario(""), "s.yaml", ".");
  const sim::Scenario prepared = sim::prepare_scenario(read);
  EXPECT_EQ(prepared.waypoints, read.waypoints);
}

TEST(PrepareScenario, AnUnusableRequestNamesTheFileAndThePlan) {
  const sim::Scenario read = io::parse_scenario(scenario("plan: {planner: Teleport}\n"), "s.yaml", ".");
  try {
    (void)sim::prepare_scenario(read);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("s.yaml: plan: ", 0), 0u) << e.what();
  }
}

TEST(PrepareScenario, ScenarioFilesPlanTheirPathWhenAsked) {
  const sim::Scenario straight = io::parse_scenario(scenario(""), "s.yaml", ".");
  EXPECT_EQ(straight.waypoints.size(), 2u);
  const sim::Scenario planned =
      sim::prepare_scenario(io::parse_scenario(scenario("plan: {clearance: 0.01, seed: 3}\n"), "s.yaml", "."));
  EXPECT_EQ(planned.waypoints.front(), straight.waypoints.front());
  EXPECT_EQ(planned.waypoints.back(), straight.waypoints.back());
  const auto error_of = [](const std::string& yaml) -> std::string {
    try {
      (void)sim::prepare_scenario(io::parse_scenario(yaml, "s.yaml", "."));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of(scenario("plan: {planer: RRT}\n")).find("s.yaml: plan.planer: unknown field"), std::string::npos)
      << error_of(scenario("plan: {planer: RRT}\n"));
  EXPECT_NE(error_of(scenario("plan: {clearance: -1}\n")).find("plan.clearance: must be >= 0"), std::string::npos);
  EXPECT_NE(error_of(scenario("plan: {planner: Teleport}\n")).find("plan"), std::string::npos);
}

}  // namespace
}  // namespace veer
