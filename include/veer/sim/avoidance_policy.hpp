#pragma once

#include <memory>

#include "veer/avoidance/controller_config.hpp"
#include "veer/sim/policy.hpp"

namespace veer::sim {

/// The controller's defaults for a scenario: avoidance::ControllerConfig's scaled to the scenario's safe distance
/// (stop and resume distances in proportion, the check distance 0.2 m beyond it), and its seed. A scenario file's
/// `controller:` block is read over these.
[[nodiscard]] avoidance::ControllerConfig scenario_controller_defaults(const Scenario& scenario);

/// The controller's settings for a scenario: its `controller:` block (Scenario::controller), or else
/// scenario_controller_defaults(), with ControllerConfig::real_time off unless the scenario's delay is measured:
/// the work budgets, not the wall clock, bound each step, so that the same scenario and seed give the same run.
/// Throws veer::InputError naming the scenario's controller block when the settings do not allow that.
[[nodiscard]] avoidance::ControllerConfig scenario_controller_config(const Scenario& scenario);

/// veer's avoidance controller (avoidance::Controller) driven by the closed loop: each control step hands it the
/// newest obstacle set and the arm's state on the path being executed, and returns its decision as it is.
/// Registered as "avoid", the default policy.
class AvoidancePolicy final : public Policy {
 public:
  /// Builds the controller for the scenario's robot, static scene and settings (scenario_controller_config).
  explicit AvoidancePolicy(const Scenario& scenario);
  ~AvoidancePolicy() override;
  AvoidancePolicy(const AvoidancePolicy&) = delete;
  AvoidancePolicy& operator=(const AvoidancePolicy&) = delete;

  /// The controller's decision for this step.
  Decision step(const PolicyInput& input) override;
  /// True: the controller times its stages (monitor, path check, local goal, re-plan).
  [[nodiscard]] bool reports_stage_times() const override;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace veer::sim
