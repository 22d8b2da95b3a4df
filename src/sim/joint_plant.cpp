#include "joint_plant.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "veer/error.hpp"

namespace veer::sim {
namespace {

void require_positive(const Eigen::VectorXd& v, Eigen::Index n, const char* name) {
  if (v.size() != n) {
    throw InputError("joint plant: " + std::string(name) + " has " + std::to_string(v.size()) + " values for " +
                     std::to_string(n) + " joints");
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(std::isfinite(v[i]) && v[i] > 0.0)) {
      throw InputError("joint plant: " + std::string(name) + "[" + std::to_string(i) + "] must be positive and finite");
    }
  }
}

}  // namespace

JointPlant::JointPlant(PlantLimits limits, const Eigen::VectorXd& q0)
    : limits_(std::move(limits)),
      q_(q0),
      v_(Eigen::VectorXd::Zero(q0.size())),
      a_(Eigen::VectorXd::Zero(q0.size())),
      lagged_q_(q0),
      lagged_v_(Eigen::VectorXd::Zero(q0.size())) {
  require_positive(limits_.max_velocity, q0.size(), "max_velocity");
  require_positive(limits_.max_acceleration, q0.size(), "max_acceleration");
  require_positive(limits_.max_jerk, q0.size(), "max_jerk");
  if (!(std::isfinite(limits_.tracking_time_constant_s) && limits_.tracking_time_constant_s >= 0.0)) {
    throw InputError("joint plant: tracking_time_constant must be >= 0 and finite");
  }
  if (!q0.allFinite()) throw InputError("joint plant: the start configuration is not finite");
  const Eigen::Index n = q0.size();
  const bool none = limits_.lower_position.size() == 0 && limits_.upper_position.size() == 0;
  if (!none) {
    if (limits_.lower_position.size() != n || limits_.upper_position.size() != n || limits_.lower_position.hasNaN() ||
        limits_.upper_position.hasNaN() || (limits_.lower_position.array() > limits_.upper_position.array()).any()) {
      throw InputError("joint plant: position limits must be one lower <= upper pair per joint");
    }
    has_position_limits_ = true;
  }
}

void JointPlant::advance(const planning::TimeParameterization& reference, double t, double dt) {
  const double t_end = t + dt;
  while (t < t_end - 1e-12) {
    const double h = std::min(kSubstep, t_end - t);
    t += h;
    substep(reference.state_at(t), h);
  }
}

void JointPlant::substep(const planning::TrajectoryPoint& r, double h) {
  // The servo lag: the command the joints see trails the reference by the time constant.
  const double tau = limits_.tracking_time_constant_s;
  if (tau > 0.0) {
    const double k = 1.0 - std::exp(-h / tau);
    lagged_v_ = (k / h) * (r.q - lagged_q_);
    lagged_q_ += k * (r.q - lagged_q_);
  }
  const Eigen::VectorXd& q_ref = tau > 0.0 ? lagged_q_ : r.q;
  const Eigen::VectorXd& v_ref = tau > 0.0 ? lagged_v_ : r.qdot;
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    const double v_max = limits_.max_velocity[j];
    const double a_max = limits_.max_acceleration[j];
    const double j_max = limits_.max_jerk[j];
    // Bandwidth the jerk limit can follow: the acceleration may take a_max / j_max to build up, so the feedback
    // must be slower than that or it overshoots.
    const double omega = std::min(40.0, 0.5 * j_max / a_max);
    const double feed_forward = tau > 0.0 ? 0.0 : r.qddot[j];
    double a_wanted = braking_ ? -2.0 * omega * v_[j]
                               : feed_forward + 2.0 * omega * (v_ref[j] - v_[j]) + omega * omega * (q_ref[j] - q_[j]);
    // The speed from which the joint can still stop before its position limit, braking at the acceleration limit
    // once the jerk limit has turned a full acceleration into a full deceleration: the soft limit of the arm's own
    // controller.
    double v_up = v_max;
    double v_down = v_max;
    if (has_position_limits_) {
      const double ramp = 2.0 * a_max / j_max;
      const auto stoppable = [&](double room) {
        return std::max(0.0, std::sqrt(a_max * a_max * ramp * ramp + 2.0 * a_max * std::max(0.0, room)) - a_max * ramp);
      };
      v_up = std::min(v_up, stoppable(limits_.upper_position[j] - q_[j]));
      v_down = std::min(v_down, stoppable(q_[j] - limits_.lower_position[j]));
    }
    // Room left below the velocity limit for an acceleration that the jerk limit can still take back to 0.
    const double up = v_up - v_[j];
    const double down = v_down + v_[j];
    const double a_up = up > 0.0 ? std::sqrt(2.0 * j_max * up) : -std::sqrt(2.0 * j_max * -up);
    const double a_down = down > 0.0 ? -std::sqrt(2.0 * j_max * down) : std::sqrt(2.0 * j_max * -down);
    const double a_low = std::min(a_max, std::max(-a_max, a_down));
    a_wanted = std::clamp(a_wanted, a_low, std::max(a_low, std::min(a_max, a_up)));
    const double jerk = std::clamp((a_wanted - a_[j]) / h, -j_max, j_max);
    // Exact integration under constant jerk over the sub-step.
    q_[j] += v_[j] * h + 0.5 * a_[j] * h * h + jerk * h * h * h / 6.0;
    v_[j] += a_[j] * h + 0.5 * jerk * h * h;
    a_[j] += jerk * h;
    v_[j] = std::clamp(v_[j], -v_max, v_max);
    max_jerk_ = std::max(max_jerk_, std::abs(jerk));
    max_acceleration_ = std::max(max_acceleration_, std::abs(a_[j]));
    if (!braking_) max_tracking_error_ = std::max(max_tracking_error_, std::abs(r.q[j] - q_[j]));
  }
}

}  // namespace veer::sim
