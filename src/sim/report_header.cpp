#include "report_header.hpp"

#include <sstream>

namespace veer::sim {

std::string delay_name(const ProcessingDelay& delay) {
  switch (delay.mode) {
    case DelayMode::kNone:
      return "none";
    case DelayMode::kMeasured:
      return "measured";
    case DelayMode::kFixed: {
      std::ostringstream s;
      s << "fixed " << delay.fixed_s << " s";
      return s.str();
    }
  }
  return "none";
}

Report report_header(const Scenario& scenario, const PolicyInfo& policy, const ScenarioCamera& camera,
                     const planning::TimeParameterization& planned) {
  Report r;
  r.scenario = scenario.name;
  r.description = scenario.description;
  r.source = scenario.source;
  r.robot = scenario.robot_source.describe();
  r.policy = policy.name;
  r.policy_summary = policy.summary;
  r.avoidance = policy.avoids;
  r.seed = scenario.seed;
  r.duration_s = scenario.duration_s;
  r.control_rate_hz = scenario.control_rate_hz;
  r.camera_rate_hz = camera.rate_hz;
  r.camera_width = camera.width;
  r.camera_height = camera.height;
  r.delay = delay_name(scenario.delay);
  r.safe_distance = scenario.safe_distance;
  r.expect_feasible = scenario.expect.feasible;
  r.expect_baseline_collides = scenario.expect.baseline_collides;
  r.planned_time_to_goal = planned.reaches_goal() ? planned.duration() : Report::kNaN;
  return r;
}

}  // namespace veer::sim
