// The position and velocity streams of veer_node (~output position, velocity, baxter): one setpoint per control
// period, following the commanded motion from the arm's configuration at the speed the stream already has, and
// braking to rest at the acceleration limits for a stop. Velocities change by at most the acceleration limits per
// period (all joints scaled alike, so the arm stays on its line), and each position setpoint is where holding the
// velocity for one period takes the arm: integrating the velocity stream follows the position stream. C++20,
// internal to ros/src.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "veer/planning/time_parameterization.hpp"

namespace veer::rosnode {

/// One period's setpoint: where the arm should be at its end and the velocity that takes it there.
struct StreamSetpoint {
  Eigen::VectorXd position;  ///< rad, the period's start configuration + velocity * period
  Eigen::VectorXd velocity;  ///< rad/s, held for the period
};

/// The stream's state between periods (the velocity it commands, the period it is in).
class CommandStream {
 public:
  /// Limits of the arm (velocities and accelerations, chain order) and the control period (s, > 0).
  CommandStream(planning::JointMotionLimits limits, double period_s);

  /// The setpoint of period `period` for the arm at `q`: along `waypoints` (from q) at `speed_scale` of the velocity
  /// limits, or to rest when `waypoints` is null. A second call for the same period (the step on a frame after the
  /// step on the joint state of its time) replaces the first one's setpoint; `continue_from_last` starts the
  /// period from the last setpoint instead of `q` (no new joint state: the watchdog).
  StreamSetpoint next(std::uint64_t period, const Eigen::VectorXd& q, const std::vector<Eigen::VectorXd>* waypoints,
                      double speed_scale, bool continue_from_last = false);

 private:
  // The velocity the motion along `waypoints` from `start_` has at the end of one period (the speed the stream
  // has kept along the path's first direction, then the time-optimal profile).
  Eigen::VectorXd target_velocity(const std::vector<Eigen::VectorXd>& waypoints, double speed_scale) const;

  planning::JointMotionLimits limits_;
  double period_s_;
  bool started_{false};
  std::uint64_t period_{0};
  Eigen::VectorXd start_;           // configuration at the start of the current period
  Eigen::VectorXd start_velocity_;  // the velocity commanded in the period before
  StreamSetpoint last_;
};

}  // namespace veer::rosnode
