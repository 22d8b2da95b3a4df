#pragma once

#include <memory>

#include "veer/sim/policy.hpp"

namespace veer::sim {

/// The `ssm_stop` baseline, what industrial cobots do: speed and separation monitoring (ISO/TS 15066 5.5.4) on the
/// unchanged global path. Every step it measures the closest distance between the padded links and the perceived
/// hulls (grown by the controller's obstacle margin) at the arm's state predicted for the command's arrival, and
/// scales the speed so that the arm can always brake to rest before that clearance falls below the safe distance
/// plus the protective separation distance (avoidance::separation_speed_factor: the controller's formula, braking
/// limits and latencies); it stops when not even rest keeps it, and below the controller's stop distance (latched
/// until the resume distance). It resumes once the separation allows at least the controller's min_speed_factor
/// again. It never leaves the path: an obstacle that stays on it keeps the arm waiting. Missing, unusable or stale
/// data stops it, as it does the controller. Deterministic.
class SsmStopPolicy final : public Policy {
 public:
  /// The scenario's controller settings (sim::scenario_controller_config) give the distances, margins, latencies
  /// and braking limits. Throws veer::InputError when they are invalid.
  explicit SsmStopPolicy(const Scenario& scenario);
  ~SsmStopPolicy() override;
  SsmStopPolicy(const SsmStopPolicy&) = delete;
  SsmStopPolicy& operator=(const SsmStopPolicy&) = delete;

  Decision step(const PolicyInput& input) override;
  /// The monitor's time goes in the decisions' stage times.
  [[nodiscard]] bool reports_stage_times() const override { return true; }

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace veer::sim
