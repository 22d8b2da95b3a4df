#pragma once

#include <Eigen/Core>

namespace veer::sim {

/// Per-joint limits of the simulated arm, in the chain's joint order (SI: rad, s).
struct PlantLimits {
  Eigen::VectorXd max_velocity;      ///< rad/s, each > 0
  Eigen::VectorXd max_acceleration;  ///< rad/s^2, each > 0
  Eigen::VectorXd max_jerk;          ///< rad/s^3, each > 0
  /// Time constant of the joint servos' first-order lag behind their command (s, >= 0; 0 = none).
  double tracking_time_constant_s{0.0};
};

}  // namespace veer::sim
