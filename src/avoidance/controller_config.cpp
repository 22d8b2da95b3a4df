#include "veer/avoidance/controller_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "common/yaml_fields.hpp"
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
  check(shortcut_attempts >= 0, where, "shortcut_attempts", "must be >= 0");
  check(std::isfinite(stale_timeout_s) && stale_timeout_s > 0.0, where, "stale_timeout", "must be > 0");
  check(std::isfinite(deadline_s) && deadline_s >= 0.0, where, "deadline", "must be >= 0");
  check(max_path_checks > 0, where, "max_path_checks", "must be > 0");
}

ControllerConfig parse_controller_config(const std::string& yaml_text, const std::string& where,
                                         const ControllerConfig& defaults) {
  ControllerConfig c = defaults;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) {
    c.validate(where);
    return c;
  }
  if (!root.IsMap()) throw InputError(where + ": must be a map of controller settings");

  const detail::YamlFields f(where);
  using Setter = std::function<void(const YAML::Node&, const std::string&)>;
  const auto real = [&](double& field) {
    return Setter([&field, &f](const YAML::Node& n, const std::string& name) { field = f.number(n, name); });
  };
  const std::map<std::string, Setter> setters = {
      {"safe_distance", real(c.safe_distance_m)},
      {"stop_distance", real(c.stop_distance_m)},
      {"check_distance", real(c.check_distance_m)},
      {"prediction_horizon", real(c.prediction_horizon_s)},
      {"min_tracked_speed", real(c.min_tracked_speed_mps)},
      {"obstacle_margin", real(c.obstacle_margin_m)},
      {"static_clearance", real(c.static_clearance_m)},
      {"local_goal_margin", real(c.local_goal_margin_m)},
      {"local_goal_resolution", real(c.local_goal_resolution)},
      {"resume_distance", real(c.resume_distance_m)},
      {"min_speed_factor", real(c.min_speed_factor)},
      {"plan_region", real(c.plan_region_rad)},
      {"evade_speed", real(c.evade_speed_scale)},
      {"plan_budget", real(c.plan_budget_s)},
      {"stale_timeout", real(c.stale_timeout_s)},
      {"deadline", real(c.deadline_s)},
      {"planner",
       [&](const YAML::Node& n, const std::string& name) {
         if (!n.IsScalar()) f.fail(name, "must be a planner name");
         c.planner = n.Scalar();
       }},
      {"plan_max_iterations",
       [&](const YAML::Node& n, const std::string& name) { c.plan_max_iterations = f.integer(n, name); }},
      {"shortcut_attempts",
       [&](const YAML::Node& n, const std::string& name) {
         const std::int64_t v = f.integer(n, name);
         check(v >= 0 && v <= std::numeric_limits<int>::max(), where, name, "must be in [0, 2^31)");
         c.shortcut_attempts = static_cast<int>(v);
       }},
      {"max_path_checks",
       [&](const YAML::Node& n, const std::string& name) {
         const std::int64_t v = f.integer(n, name);
         check(v > 0 && v <= std::numeric_limits<int>::max(), where, name, "must be in (0, 2^31)");
         c.max_path_checks = static_cast<int>(v);
       }},
      {"seed",
       [&](const YAML::Node& n, const std::string& name) {
         const std::int64_t v = f.integer(n, name);
         check(v >= 0 && v <= std::numeric_limits<std::uint32_t>::max(), where, name, "must be in [0, 2^32)");
         c.seed = static_cast<std::uint32_t>(v);
       }},
      {"evade", [&](const YAML::Node& n, const std::string& name) { c.evade = f.boolean(n, name); }},
      {"use_octree", [&](const YAML::Node& n, const std::string& name) { c.use_octree = f.boolean(n, name); }},
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const auto it = setters.find(key);
    if (it == setters.end()) f.fail(key, "unknown field");
    it->second(kv.second, key);
  }
  c.validate(where);
  return c;
}

}  // namespace veer::avoidance
