#pragma once

#include "veer/avoidance/controller_config.hpp"
#include "veer/avoidance/decision.hpp"

namespace veer::avoidance {

/// What speed and separation monitoring (ISO/TS 15066 5.5.4) measures at one step: the controller's, and that of
/// any policy that monitors the same way (the `ssm_stop` baseline of the simulator).
struct SeparationInputs {
  double clearance_m{0.0};            ///< closest distance, padded links to grown hulls, m
  double robot_approach_mps{0.0};     ///< the arm's closest point toward the obstacle at speed factor 1, m/s
  double obstacle_approach_mps{0.0};  ///< the obstacle toward the arm, m/s (tracked, or the unknown-speed default)
  double fastest_joint_speed{0.0};    ///< fastest joint at speed factor 1, rad/s
  double reaction_time_s{0.0};        ///< T_r: data age + command latency + control period, s
};

/// The protective separation distance S_p = S_h + S_r + S_s + C at speed factor `factor` under the braking limits,
/// latencies and intrusion distance of `config` (Z_d and Z_r are in the hulls' growth and the links' padding, so in
/// the measured clearance already).
[[nodiscard]] Separation separation_terms(const ControllerConfig& config, double factor, const SeparationInputs& in);

/// The largest speed factor in [0, 1] at which the arm can still stop before the clearance falls below
/// config.safe_distance_m: 1 when it is not closing in or keeps it at full speed, 0 when not even at rest.
[[nodiscard]] double separation_speed_factor(const ControllerConfig& config, const SeparationInputs& in);

}  // namespace veer::avoidance
