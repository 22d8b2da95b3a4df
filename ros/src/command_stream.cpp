// The position and velocity streams (see command_stream.hpp).
#include "command_stream.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "veer/error.hpp"
#include "veer/planning/joint_path.hpp"

namespace veer::rosnode {

CommandStream::CommandStream(planning::JointMotionLimits limits, double period_s)
    : limits_(std::move(limits)), period_s_(period_s) {
  if (!(period_s_ > 0.0) || !std::isfinite(period_s_)) throw InputError("~control_rate: must be finite and > 0");
}

StreamSetpoint CommandStream::next(std::uint64_t period, const Eigen::VectorXd& q,
                                   const std::vector<Eigen::VectorXd>* waypoints, double speed_scale,
                                   bool continue_from_last) {
  if (!started_ || period != period_) {
    start_velocity_ = started_ ? last_.velocity : Eigen::VectorXd::Zero(q.size());
    start_ = continue_from_last && started_ ? last_.position : q;
    period_ = period;
    started_ = true;
  }
  const Eigen::VectorXd target =
      waypoints != nullptr ? target_velocity(*waypoints, speed_scale) : Eigen::VectorXd::Zero(q.size());
  // The change of velocity within the acceleration limits, the same fraction of it on every joint.
  const Eigen::VectorXd change = target - start_velocity_;
  double fraction = 1.0;
  for (Eigen::Index j = 0; j < change.size(); ++j) {
    const double allowed = limits_.max_acceleration[j] * period_s_;
    if (std::abs(change[j]) > allowed) fraction = std::min(fraction, allowed / std::abs(change[j]));
  }
  last_.velocity = start_velocity_ + fraction * change;
  last_.position = start_ + period_s_ * last_.velocity;
  return last_;
}

Eigen::VectorXd CommandStream::target_velocity(const std::vector<Eigen::VectorXd>& waypoints,
                                               double speed_scale) const {
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(start_.size());
  try {
    const planning::JointPath path(waypoints);
    int first = 0;  // the first segment that moves: its direction is the one the stream's speed is kept along
    while (first < path.segment_count() && !(path.segment_length(first) > 0.0)) ++first;
    if (first == path.segment_count()) return rest;
    const Eigen::VectorXd u = (path.waypoint(first + 1) - path.waypoint(first)) / path.segment_length(first);
    const double bound = planning::TimeParameterization::max_start_speed(path, limits_, 0.0);
    const double speed = std::clamp(start_velocity_.dot(u), 0.0, bound);
    const planning::TimeParameterization tp(path, limits_, std::clamp(speed_scale, 1e-3, 1.0), 0.0, {0.0, speed});
    if (tp.duration() > period_s_) return tp.state_at(period_s_).qdot;
    return (path.back() - start_) / period_s_;  // the rest of the path fits in this period
  } catch (const InputError&) {
    return rest;  // no motion to follow (e.g. a path of one point): brake
  }
}

}  // namespace veer::rosnode
