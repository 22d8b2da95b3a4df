#include "veer/io/controller_config_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "veer/error.hpp"

namespace veer::io {
namespace {

using avoidance::ControllerConfig;

using ::testing::HasSubstr;

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_controller_config(yaml, "cell.yaml: controller");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ControllerConfig, DefaultsAreValidAndEmptyTextKeepsThem) {
  const ControllerConfig defaults;
  EXPECT_NO_THROW(defaults.validate("defaults"));
  const ControllerConfig c = parse_controller_config("", "x");
  EXPECT_EQ(c.safe_distance_m, defaults.safe_distance_m);
  EXPECT_EQ(c.planner, defaults.planner);
  EXPECT_EQ(c.plan_budget_s, defaults.plan_budget_s);
  EXPECT_LT(c.stop_distance_m, c.safe_distance_m);
  EXPECT_LE(c.safe_distance_m, c.check_distance_m);
}

TEST(ControllerConfig, ReadsEveryField) {
  const ControllerConfig c = parse_controller_config(
      "{safe_distance: 0.2, stop_distance: 0.05, check_distance: 0.5, obstacle_margin: 0.02, static_clearance: 0,"
      " local_goal_margin: 0.1, local_goal_resolution: 0.05, resume_distance: 0.08, min_speed_factor: 0.5,"
      " planner: BiTRRT, plan_budget: 0.05, plan_max_iterations: 500, shortcut_attempts: 10, seed: 42,"
      " use_octree: false, evade: true, evade_speed: 0.6, prediction_horizon: 0.3, min_tracked_speed: 0.2,"
      " plan_region: 0.7, stale_timeout: 0.5, deadline: 0, max_path_checks: 100}",
      "x");
  EXPECT_EQ(c.safe_distance_m, 0.2);
  EXPECT_EQ(c.stop_distance_m, 0.05);
  EXPECT_EQ(c.check_distance_m, 0.5);
  EXPECT_EQ(c.obstacle_margin_m, 0.02);
  EXPECT_EQ(c.static_clearance_m, 0.0);
  EXPECT_EQ(c.local_goal_margin_m, 0.1);
  EXPECT_EQ(c.local_goal_resolution, 0.05);
  EXPECT_EQ(c.resume_distance_m, 0.08);
  EXPECT_EQ(c.min_speed_factor, 0.5);
  EXPECT_EQ(c.planner, "BiTRRT");
  EXPECT_EQ(c.plan_budget_s, 0.05);
  EXPECT_EQ(c.plan_max_iterations, 500);
  EXPECT_EQ(c.shortcut_attempts, 10);
  EXPECT_EQ(c.seed, 42u);
  EXPECT_FALSE(c.use_octree);
  EXPECT_TRUE(c.evade);
  EXPECT_EQ(c.evade_speed_scale, 0.6);
  EXPECT_EQ(c.prediction_horizon_s, 0.3);
  EXPECT_EQ(c.min_tracked_speed_mps, 0.2);
  EXPECT_EQ(c.plan_region_rad, 0.7);
  EXPECT_EQ(c.stale_timeout_s, 0.5);
  EXPECT_EQ(c.deadline_s, 0.0);
  EXPECT_EQ(c.max_path_checks, 100);
}

TEST(ControllerConfig, FieldsNotGivenKeepTheCallersDefaults) {
  ControllerConfig defaults;
  defaults.safe_distance_m = 0.3;
  defaults.check_distance_m = 0.6;
  defaults.resume_distance_m = 0.15;
  const ControllerConfig c = parse_controller_config("{stop_distance: 0.1}", "x", defaults);
  EXPECT_EQ(c.safe_distance_m, 0.3);
  EXPECT_EQ(c.check_distance_m, 0.6);
  EXPECT_EQ(c.stop_distance_m, 0.1);
}

TEST(ControllerConfig, ReadsTheEscalationBlock) {
  const ControllerConfig c = parse_controller_config(
      "{escalation: {enabled: false, after: 2.5, widen: 4, global_budget: 0.5, global_iterations: 800, retreat: 0.3}}",
      "x");
  EXPECT_FALSE(c.escalation.enabled);
  EXPECT_EQ(c.escalation.after_s, 2.5);
  EXPECT_EQ(c.escalation.widen, 4.0);
  EXPECT_EQ(c.escalation.global_budget_s, 0.5);
  EXPECT_EQ(c.escalation.global_iterations, 800);
  EXPECT_EQ(c.escalation.retreat_rad, 0.3);
  // Fields not given keep their defaults.
  const ControllerConfig d = parse_controller_config("{escalation: {after: 0}}", "x");
  EXPECT_EQ(d.escalation.after_s, 0.0);
  EXPECT_TRUE(d.escalation.enabled);
  EXPECT_EQ(d.escalation.widen, avoidance::EscalationConfig{}.widen);
}

TEST(ControllerConfig, BadEscalationBlocksNameTheField) {
  EXPECT_THAT(error_of("{escalation: 1}"), HasSubstr("cell.yaml: controller: escalation: must be a map"));
  EXPECT_THAT(error_of("{escalation: {aftr: 1}}"), HasSubstr("cell.yaml: controller: escalation.aftr: unknown field"));
  EXPECT_THAT(error_of("{escalation: {after: -1}}"), HasSubstr("escalation.after: must be >= 0"));
  EXPECT_THAT(error_of("{escalation: {after: .inf}}"), HasSubstr("escalation.after: must be finite"));
  EXPECT_THAT(error_of("{escalation: {widen: 0.5}}"), HasSubstr("escalation.widen: must be >= 1"));
  EXPECT_THAT(error_of("{escalation: {global_budget: 0}}"), HasSubstr("escalation.global_budget: must be > 0"));
  EXPECT_THAT(error_of("{escalation: {global_iterations: 0}}"), HasSubstr("escalation.global_iterations: must be > 0"));
  EXPECT_THAT(error_of("{escalation: {global_iterations: 2.5}}"),
              HasSubstr("escalation.global_iterations: must be an integer"));
  EXPECT_THAT(error_of("{escalation: {retreat: 0}}"), HasSubstr("escalation.retreat: must be > 0"));
  EXPECT_THAT(error_of("{escalation: {enabled: perhaps}}"), HasSubstr("escalation.enabled: must be true or false"));
}

TEST(ControllerConfig, BadBlocksNameTheFileAndTheField) {
  EXPECT_THAT(error_of("{safe_distanse: 0.1}"), HasSubstr("cell.yaml: controller: safe_distanse: unknown field"));
  EXPECT_THAT(error_of("{safe_distance: near}"), HasSubstr("safe_distance: must be a number, got 'near'"));
  EXPECT_THAT(error_of("{safe_distance: [1, 2]}"), HasSubstr("safe_distance: must be a number"));
  EXPECT_THAT(error_of("{safe_distance: .nan}"), HasSubstr("safe_distance: must be finite"));
  EXPECT_THAT(error_of("{safe_distance: -0.1}"), HasSubstr("safe_distance: must be > 0"));
  EXPECT_THAT(error_of("{stop_distance: 0.2}"), HasSubstr("stop_distance: must be below safe_distance"));
  EXPECT_THAT(error_of("{check_distance: 0.05}"), HasSubstr("check_distance: must be >= safe_distance"));
  EXPECT_THAT(error_of("{resume_distance: 0.01}"), HasSubstr("resume_distance: must be >= stop_distance"));
  EXPECT_THAT(error_of("{min_speed_factor: 0}"), HasSubstr("min_speed_factor: must be in (0, 1]"));
  EXPECT_THAT(error_of("{planner: Teleport}"), HasSubstr("planner: unknown planner 'Teleport'"));
  EXPECT_THAT(error_of("{plan_budget: 0}"), HasSubstr("plan_budget: must be > 0"));
  EXPECT_THAT(error_of("{plan_max_iterations: 1.5}"), HasSubstr("plan_max_iterations: must be an integer"));
  EXPECT_THAT(error_of("{seed: -1}"), HasSubstr("seed: must be in [0, 2^32)"));
  EXPECT_THAT(error_of("{use_octree: maybe}"), HasSubstr("use_octree: must be true or false"));
  EXPECT_THAT(error_of("{evade_speed: 1.5}"), HasSubstr("evade_speed: must be in (0, 1]"));
  EXPECT_THAT(error_of("{stale_timeout: 0}"), HasSubstr("stale_timeout: must be > 0"));
  EXPECT_THAT(error_of("{max_path_checks: 0}"), HasSubstr("max_path_checks: must be in (0, 2^31)"));
  EXPECT_THAT(error_of("[1, 2]"), HasSubstr("cell.yaml: controller: must be a map"));
  EXPECT_THAT(error_of("{safe_distance: 0.1"), HasSubstr("cell.yaml: controller: not valid YAML"));
}

}  // namespace
}  // namespace veer::io
