// The avoidance controller as a closed-loop policy (`veer simulate --policy avoid`, the default).
#include "veer/sim/avoidance_policy.hpp"

#include <vector>

#include "veer/avoidance/controller.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {
namespace {

std::vector<geometry::PlacedShape> static_shapes(const Scenario& s) {
  std::vector<geometry::PlacedShape> shapes;
  s.scene.static_shapes(shapes);
  return shapes;
}

}  // namespace

avoidance::ControllerConfig scenario_controller_defaults(const Scenario& s) {
  avoidance::ControllerConfig defaults;
  // The scenario's safe distance sets the scale; the other distances keep their default proportions to it.
  const double scale = s.safe_distance / defaults.safe_distance_m;
  defaults.safe_distance_m = s.safe_distance;
  defaults.stop_distance_m *= scale;
  defaults.resume_distance_m *= scale;
  defaults.check_distance_m = s.safe_distance + (defaults.check_distance_m - 0.10);
  defaults.seed = static_cast<std::uint32_t>(s.seed);
  // The controller is told the loop it runs in: its latencies, its period and the arm's braking limits.
  defaults.camera_latency_s = s.latency.camera_s;
  defaults.command_latency_s = s.latency.command_s;
  defaults.control_period_s = 1.0 / s.control_rate_hz;
  const PlantLimits limits = plant_limits(s);
  defaults.braking_deceleration = limits.max_acceleration.minCoeff();
  defaults.braking_jerk = limits.max_jerk.minCoeff();
  return defaults;
}

avoidance::ControllerConfig scenario_controller_config(const Scenario& s) {
  avoidance::ControllerConfig c = s.controller ? *s.controller : scenario_controller_defaults(s);
  // Same scenario and seed, same run: work budgets bound every step, unless the run measures its compute time
  // (its delays then differ from run to run anyway, and the real-time limits are part of what it shows).
  c.real_time = s.delay.mode == DelayMode::kMeasured;
  c.validate(s.source + ": controller");
  return c;
}

struct AvoidancePolicy::State {
  explicit State(const Scenario& s) : controller(s.robot, static_shapes(s), scenario_controller_config(s)) {}
  avoidance::Controller controller;
};

AvoidancePolicy::AvoidancePolicy(const Scenario& scenario) : state_(std::make_unique<State>(scenario)) {}
AvoidancePolicy::~AvoidancePolicy() = default;

Decision AvoidancePolicy::step(const PolicyInput& input) {
  avoidance::ControllerInput in;
  in.t_s = input.t_s;
  in.q = input.q;
  in.qdot = input.qdot;
  in.path = &input.trajectory->path();
  in.path_s = input.trajectory->path_state_at(input.t_s).s;
  in.obstacles = input.obstacles;
  in.new_frame = input.new_frame;
  in.nominal_path_speed = input.nominal_path_speed;
  return Decision(state_->controller.step(in));
}

bool AvoidancePolicy::reports_stage_times() const { return true; }

}  // namespace veer::sim
