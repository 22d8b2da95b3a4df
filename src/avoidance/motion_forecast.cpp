// The clearance a motion is predicted to keep, time step by time step: the arm along the profile the plant can
// execute from its state, the obstacles moving on with their tracked velocities. What a step aside is judged by:
// a motion that is clear of where the obstacles are now can still run into where they will be.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "controller_state.hpp"
#include "veer/error.hpp"

namespace veer::avoidance::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Metres per forecast step below which a closing in is the queries' noise, not the arm's motion.
constexpr double kClosingTolerance = 1e-5;

// Where a joint velocity the new motion does not carry on goes: braked at the deceleration limit.
double braked_displacement(double v0, double deceleration, double t) {
  const double t_stop = std::abs(v0) / deceleration;
  const double tau = std::min(t, t_stop);
  return v0 * tau - std::copysign(0.5 * deceleration * tau * tau, v0);
}

}  // namespace

Forecast forecast_clearance(ControllerContext& c, const ControllerMemory& m, const ControllerInput& in,
                            const Eigen::VectorXd& target, double speed_scale, double horizon_s) {
  constexpr Forecast kUnknown{-kInf, -kInf};
  if (m.seen == nullptr) return kUnknown;
  const Eigen::VectorXd& q = c.q;
  const int dof = static_cast<int>(q.size());
  Eigen::VectorXd qdot(dof);
  for (int j = 0; j < dof; ++j) qdot[j] = in.qdot[static_cast<std::size_t>(j)];

  // The arm's profile: the executor keeps its speed along the new direction (never faster than it can stop at
  // the target) and loses the rest by braking.
  const Eigen::VectorXd delta = target - q;
  const double length = delta.norm();
  std::optional<planning::TimeParameterization> profile;
  Eigen::VectorXd lost = qdot;
  if (length > 1e-9) {
    try {
      planning::JointPath path(std::vector<Eigen::VectorXd>{q, target});
      const Eigen::VectorXd u = delta / length;
      const double sdot = carried_speed(c, path, u, qdot);
      profile.emplace(std::move(path), c.motion_limits, std::clamp(speed_scale, 0.0, 1.0), 0.0,
                      planning::PathState{0.0, sdot});
      lost = qdot - sdot * u;
    } catch (const InputError&) {
      return kUnknown;  // a motion the plant cannot be given is no way out
    }
  }

  // From the frame's exposure to actuation, then on along the profile.
  const double lead_s = std::max(0.0, in.t_s - m.seen->timestamp_s) + c.config.command_latency_s;
  const std::span<const Eigen::Vector3d> velocities = m.tracker.velocities();
  const std::size_t obstacles = m.seen->obstacles.size();
  c.forecast_shifts.assign(obstacles, Eigen::Vector3d::Zero());
  collision::MeasureRequest request;
  request.obstacle_margin_m = c.config.obstacle_margin_m;
  request.cutoff_m = 2.0 * c.config.safe_distance_m;  // beyond it only "clear enough" matters
  Forecast forecast{kInf, kInf};
  const int steps = std::max(1, static_cast<int>(std::ceil(horizon_s / kForecastStep)));
  Eigen::VectorXd q_before = q;
  for (int k = 0; k <= steps; ++k) {
    const double t = std::min(horizon_s, k * kForecastStep);
    Eigen::VectorXd qk = profile ? profile->state_at(t).q : q;
    for (int j = 0; j < dof; ++j) {
      qk[j] = std::clamp(qk[j] + braked_displacement(lost[j], c.config.braking_deceleration, t), c.limits.lower[j],
                         c.limits.upper[j]);
    }
    for (std::size_t i = 0; i < obstacles && i < velocities.size(); ++i) {
      c.forecast_shifts[i] = velocities[i] * (lead_s + t);
    }
    request.obstacle_shifts_W = c.forecast_shifts;
    const collision::MonitorResult& r =
        c.forecaster.measure(std::span<const double>(qk.data(), static_cast<std::size_t>(dof)), request);
    if (r.status == collision::MonitorStatus::kNoObstacles) continue;
    if (r.status != collision::MonitorStatus::kOk) return kUnknown;
    forecast.lowest = std::min(forecast.lowest, r.distance);
    forecast.last = r.distance;
    // Inside the safe distance, did the arm's own step close in (the arm where it was against the obstacles where
    // they are now)? Checked only there: it costs a second query.
    if (k > 0 && std::isinf(forecast.closes_in_at) && r.distance < c.config.safe_distance_m && qk != q_before) {
      const double moved = r.distance;
      const collision::MonitorResult& before =
          c.forecaster.measure(std::span<const double>(q_before.data(), static_cast<std::size_t>(dof)), request);
      if (before.status == collision::MonitorStatus::kOk && before.distance > moved + kClosingTolerance) {
        forecast.closes_in_at = profile && length > 0.0 ? profile->path_state_at(t).s / length : 0.0;
      }
    }
    q_before = qk;
  }
  return forecast;
}

}  // namespace veer::avoidance::detail
