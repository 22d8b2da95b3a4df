#include "veer/avoidance/controller_config.hpp"

#include <cmath>

#include "veer/error.hpp"
#include "veer/planning/local_planner.hpp"

namespace veer::avoidance {
namespace {

void check(bool ok, const std::string& where, const std::string& field, const std::string& problem) {
  if (!ok) throw InputError(where + ": " + field + ": " + problem);
}

}  // namespace

void ControllerConfig::validate(const std::string& where) const {
  check(std::isfinite(safe_distance_m) && safe_distance_m > 0.0, where, "safe_distance", "must be > 0");
  check(std::isfinite(stop_distance_m) && stop_distance_m >= 0.0, where, "stop_distance", "must be >= 0");
  check(stop_distance_m < safe_distance_m, where, "stop_distance", "must be below safe_distance");
  check(std::isfinite(check_distance_m) && check_distance_m >= safe_distance_m, where, "check_distance",
        "must be >= safe_distance");
  check(std::isfinite(prediction_horizon_s) && prediction_horizon_s >= 0.0, where, "prediction_horizon",
        "must be >= 0");
  check(std::isfinite(min_tracked_speed_mps) && min_tracked_speed_mps >= 0.0, where, "min_tracked_speed",
        "must be >= 0");
  check(std::isfinite(obstacle_margin_m) && obstacle_margin_m >= 0.0, where, "obstacle_margin", "must be >= 0");
  check(std::isfinite(static_clearance_m) && static_clearance_m >= 0.0, where, "static_clearance", "must be >= 0");
  check(std::isfinite(local_goal_margin_m) && local_goal_margin_m >= 0.0, where, "local_goal_margin", "must be >= 0");
  check(std::isfinite(local_goal_resolution) && local_goal_resolution > 0.0, where, "local_goal_resolution",
        "must be > 0");
  check(std::isfinite(resume_distance_m) && resume_distance_m >= stop_distance_m, where, "resume_distance",
        "must be >= stop_distance");
  check(std::isfinite(min_speed_factor) && min_speed_factor > 0.0 && min_speed_factor <= 1.0, where, "min_speed_factor",
        "must be in (0, 1]");
  bool known = false;
  for (const std::string& name : planning::available_planners()) known = known || name == planner;
  check(known, where, "planner", "unknown planner '" + planner + "'");
  check(std::isfinite(evade_speed_scale) && evade_speed_scale > 0.0 && evade_speed_scale <= 1.0, where, "evade_speed",
        "must be in (0, 1]");
  check(std::isfinite(plan_region_rad) && plan_region_rad > 0.0, where, "plan_region", "must be > 0");
  check(std::isfinite(plan_budget_s) && plan_budget_s > 0.0, where, "plan_budget", "must be > 0");
  check(plan_max_iterations >= 0, where, "plan_max_iterations", "must be >= 0");
  check(real_time || plan_max_iterations > 0, where, "plan_max_iterations",
        "must be > 0 without wall-clock limits (nothing else ends a re-plan)");
  check(shortcut_attempts >= 0, where, "shortcut_attempts", "must be >= 0");
  check(std::isfinite(stale_timeout_s) && stale_timeout_s > 0.0, where, "stale_timeout", "must be > 0");
  check(std::isfinite(deadline_s) && deadline_s >= 0.0, where, "deadline", "must be >= 0");
  check(max_path_checks > 0, where, "max_path_checks", "must be > 0");
  check(std::isfinite(camera_latency_s) && camera_latency_s >= 0.0, where, "camera_latency", "must be >= 0");
  check(std::isfinite(command_latency_s) && command_latency_s >= 0.0, where, "command_latency", "must be >= 0");
  check(std::isfinite(control_period_s) && control_period_s > 0.0, where, "control_period", "must be > 0");
  check(std::isfinite(braking_deceleration) && braking_deceleration > 0.0, where, "braking_deceleration",
        "must be > 0");
  check(std::isfinite(braking_jerk) && braking_jerk > 0.0, where, "braking_jerk", "must be > 0");
  check(std::isfinite(unknown_obstacle_speed_mps) && unknown_obstacle_speed_mps >= 0.0, where, "obstacle_speed",
        "must be >= 0");
  check(std::isfinite(intrusion_distance_m) && intrusion_distance_m >= 0.0, where, "intrusion_distance",
        "must be >= 0");
  const EscalationConfig& e = escalation;
  check(std::isfinite(e.after_s) && e.after_s >= 0.0, where, "escalation.after", "must be >= 0");
  check(std::isfinite(e.widen) && e.widen >= 1.0, where, "escalation.widen", "must be >= 1");
  check(std::isfinite(e.global_budget_s) && e.global_budget_s > 0.0, where, "escalation.global_budget", "must be > 0");
  check(e.global_iterations > 0, where, "escalation.global_iterations", "must be > 0");
  check(std::isfinite(e.retreat_rad) && e.retreat_rad > 0.0, where, "escalation.retreat", "must be > 0");
}

}  // namespace veer::avoidance
