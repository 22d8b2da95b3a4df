#pragma once

#include <Eigen/Core>

namespace veer::sim {

/// Per-joint limits of the simulated arm, in the chain's joint order (SI: rad, s).
struct PlantLimits {
  Eigen::VectorXd max_velocity;      ///< rad/s, each > 0
  Eigen::VectorXd max_acceleration;  ///< rad/s^2, each > 0
  Eigen::VectorXd max_jerk;          ///< rad/s^3, each > 0
  /// Joint position limits, rad (empty: none). The arm's controller never drives a joint past them: it brakes in
  /// time (a soft limit, as a real arm's does).
  Eigen::VectorXd lower_position;
  Eigen::VectorXd upper_position;  ///< see lower_position
  /// Time constant of the joint servos' first-order lag behind their command (s, >= 0; 0 = none).
  double tracking_time_constant_s{0.0};
};

}  // namespace veer::sim
