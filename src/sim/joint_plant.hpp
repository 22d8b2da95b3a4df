#pragma once

#include <Eigen/Core>

#include "veer/planning/time_parameterization.hpp"
#include "veer/sim/plant_limits.hpp"

namespace veer::sim {

/// The arm as a real one moves: a joint-space system whose velocity, acceleration and jerk never exceed their
/// limits, driven by a commanded reference trajectory (the executor's). Each joint tracks the reference with a
/// critically damped feedback plus the reference's acceleration as feed-forward, and the result is clipped, in
/// this order, to what keeps the velocity within its limit (a jerk-limited approach to it), to the acceleration
/// limit, and to the jerk limit. A feasible reference is tracked to within integration error; a jump in the
/// reference (a new path, a stop) is followed as fast as the limits allow, never faster. Integrated exactly for
/// piecewise-constant jerk over fixed sub-steps. With a tracking time constant the reference is first passed
/// through a first-order lag (servo lag, a tracking error that feedback cannot remove).
class JointPlant {
 public:
  /// At rest at `q0`. Throws veer::InputError when a limit is missing, not finite or not positive, or the time
  /// constant is negative or not finite.
  JointPlant(PlantLimits limits, const Eigen::VectorXd& q0);

  /// Advances the arm from time t to t + dt (s, dt >= 0) tracking `reference`.
  void advance(const planning::TimeParameterization& reference, double t, double dt);

  /// A protective stop: every joint brakes its own velocity to rest within the limits and holds where it comes
  /// to rest, whatever the reference does (false: track the reference again).
  void set_braking(bool braking) { braking_ = braking; }
  [[nodiscard]] bool braking() const { return braking_; }

  [[nodiscard]] const Eigen::VectorXd& q() const { return q_; }
  [[nodiscard]] const Eigen::VectorXd& qdot() const { return v_; }
  [[nodiscard]] const Eigen::VectorXd& qddot() const { return a_; }
  [[nodiscard]] const PlantLimits& limits() const { return limits_; }
  /// Largest |acceleration| and |jerk| of any joint so far (rad/s^2, rad/s^3).
  [[nodiscard]] double max_abs_acceleration() const { return max_acceleration_; }
  [[nodiscard]] double max_abs_jerk() const { return max_jerk_; }
  /// Largest |q - reference q| of any joint so far, rad (the tracking error).
  [[nodiscard]] double max_tracking_error() const { return max_tracking_error_; }

  /// Sub-step of the integration, s.
  static constexpr double kSubstep = 0.001;

 private:
  void substep(const planning::TrajectoryPoint& r, double h);

  PlantLimits limits_;
  Eigen::VectorXd q_, v_, a_;
  Eigen::VectorXd lagged_q_, lagged_v_;  // the reference after the servo lag
  bool braking_{false};
  bool has_position_limits_{false};
  bool lag_started_{false};
  double max_acceleration_{0.0};
  double max_jerk_{0.0};
  double max_tracking_error_{0.0};
};

}  // namespace veer::sim
