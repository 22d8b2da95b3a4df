#include "veer/io/controller_config_file.hpp"

#include <functional>
#include <limits>
#include <map>

#include "readers.hpp"
#include "veer/error.hpp"

namespace veer::io {
namespace detail {
namespace {

// The `escalation` map; out-of-range values reach validate(), which names the bound.
void read_escalation(const Fields& f, const YAML::Node& n, const std::string& name, avoidance::EscalationConfig& e) {
  if (!n.IsMap()) f.fail(name, "must be a map of escalation settings");
  f.only_keys(n, name, {"enabled", "after", "widen", "global_budget", "global_iterations", "retreat"});
  if (n["enabled"]) e.enabled = f.boolean(n["enabled"], Fields::join(name, "enabled"));
  if (n["after"]) e.after_s = f.number(n["after"], Fields::join(name, "after"));
  if (n["widen"]) e.widen = f.number(n["widen"], Fields::join(name, "widen"));
  if (n["global_budget"]) e.global_budget_s = f.number(n["global_budget"], Fields::join(name, "global_budget"));
  if (n["global_iterations"]) {
    e.global_iterations =
        f.integer(n["global_iterations"], Fields::join(name, "global_iterations"),
                  std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(), "an integer");
  }
  if (n["retreat"]) e.retreat_rad = f.number(n["retreat"], Fields::join(name, "retreat"));
}

}  // namespace

avoidance::ControllerConfig read_controller_config(const Fields& f, const YAML::Node& root,
                                                   const avoidance::ControllerConfig& defaults) {
  avoidance::ControllerConfig c = defaults;
  if (!root || root.IsNull()) {
    c.validate(f.where());
    return c;
  }
  if (!root.IsMap()) throw InputError(f.where() + ": must be a map of controller settings");
  using Setter = std::function<void(const YAML::Node&, const std::string&)>;
  const auto real = [&f](double& field) {
    return Setter([&field, &f](const YAML::Node& n, const std::string& name) { field = f.number(n, name); });
  };
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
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
      {"camera_latency", real(c.camera_latency_s)},
      {"command_latency", real(c.command_latency_s)},
      {"control_period", real(c.control_period_s)},
      {"braking_deceleration", real(c.braking_deceleration)},
      {"braking_jerk", real(c.braking_jerk)},
      {"obstacle_speed", real(c.unknown_obstacle_speed_mps)},
      {"intrusion_distance", real(c.intrusion_distance_m)},
      {"ssm", [&](const YAML::Node& n, const std::string& name) { c.ssm = n.IsDefined() && f.boolean(n, name); }},
      {"planner",
       [&](const YAML::Node& n, const std::string& name) {
         if (!n.IsScalar()) f.fail(name, "must be a planner name");
         c.planner = n.Scalar();
       }},
      {"plan_max_iterations",
       [&](const YAML::Node& n, const std::string& name) {
         // Negative values reach validate(), which names the bound.
         c.plan_max_iterations = f.integer(n, name, std::numeric_limits<std::int64_t>::min(),
                                           std::numeric_limits<std::int64_t>::max(), "an integer");
       }},
      {"shortcut_attempts",
       [&](const YAML::Node& n, const std::string& name) {
         c.shortcut_attempts = static_cast<int>(f.integer(n, name, 0, kIntMax, "in [0, 2^31)"));
       }},
      {"max_path_checks",
       [&](const YAML::Node& n, const std::string& name) {
         c.max_path_checks = static_cast<int>(f.integer(n, name, 1, kIntMax, "in (0, 2^31)"));
       }},
      {"seed",
       [&](const YAML::Node& n, const std::string& name) {
         c.seed = static_cast<std::uint32_t>(
             f.integer(n, name, 0, std::numeric_limits<std::uint32_t>::max(), "in [0, 2^32)"));
       }},
      {"evade", [&](const YAML::Node& n, const std::string& name) { c.evade = f.boolean(n, name); }},
      {"use_octree", [&](const YAML::Node& n, const std::string& name) { c.use_octree = f.boolean(n, name); }},
      {"escalation", [&](const YAML::Node& n, const std::string& name) { read_escalation(f, n, name, c.escalation); }},
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    const auto it = setters.find(key);
    if (it == setters.end()) f.fail(key, "unknown field");
    it->second(kv.second, key);
  }
  c.validate(f.where());
  return c;
}

}  // namespace detail

avoidance::ControllerConfig parse_controller_config(const std::string& yaml_text, const std::string& where,
                                                    const avoidance::ControllerConfig& defaults) {
  const detail::Fields f(where);
  return detail::read_controller_config(f, detail::load_document(yaml_text, where), defaults);
}

}  // namespace veer::io
