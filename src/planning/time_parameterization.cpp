#include "veer/planning/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "veer/error.hpp"

namespace veer::planning {
namespace {

// Two segments continue one straight run when their unit directions agree to this (max-norm):
// then the velocity need not drop to zero at the waypoint between them.
constexpr double kCollinear = 1e-9;
// Relative slack when checking a start speed against the stop-in-time bound, for states that come
// from evaluating a profile (rounding puts them a few ulps above the bound).
constexpr double kSpeedSlack = 1e-9;

void check_limits(const JointMotionLimits& limits, int dimension) {
  const auto check = [&](const Eigen::VectorXd& v, const char* field) {
    if (v.size() != dimension) {
      throw InputError(std::string("time parameterisation: ") + field + " has " + std::to_string(v.size()) +
                       " values, path has " + std::to_string(dimension) + " joints");
    }
    for (int j = 0; j < dimension; ++j) {
      if (!std::isfinite(v(j)) || v(j) <= 0.0) {
        throw InputError(std::string("time parameterisation: ") + field + " of joint " + std::to_string(j) +
                         " must be positive and finite, got " + std::to_string(v(j)));
      }
    }
  };
  check(limits.max_velocity, "max_velocity");
  check(limits.max_acceleration, "max_acceleration");
}

void check_scale(double scale) {
  if (!(scale >= 0.0 && scale <= 1.0)) {
    throw InputError("time parameterisation: speed scale " + std::to_string(scale) + " outside [0, 1]");
  }
}

// Largest rate along unit direction u such that every joint stays within its limit:
// |u_j| * rate <= limit_j for all j.
double path_limit(const Eigen::VectorXd& u, const Eigen::VectorXd& joint_limit) {
  double rate = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    if (u(j) != 0.0) rate = std::min(rate, joint_limit(j) / std::abs(u(j)));
  }
  return rate;
}

}  // namespace

std::vector<TimeParameterization::Run> TimeParameterization::make_runs(const JointPath& path,
                                                                       const JointMotionLimits& limits) {
  check_limits(limits, path.dimension());
  std::vector<Run> runs;
  for (int k = 0; k < path.segment_count(); ++k) {
    const double length = path.segment_length(k);
    if (length == 0.0) continue;
    const double s0 = path.arc_length_at_waypoint(k);
    const double s1 = path.arc_length_at_waypoint(k + 1);
    Eigen::VectorXd u = (path.waypoint(k + 1) - path.waypoint(k)) / length;
    if (!runs.empty() && (u - runs.back().u).cwiseAbs().maxCoeff() <= kCollinear) {
      runs.back().s1 = s1;
      continue;
    }
    Run run;
    run.s0 = s0;
    run.s1 = s1;
    run.v_max = path_limit(u, limits.max_velocity);
    run.a_max = path_limit(u, limits.max_acceleration);
    run.u = std::move(u);
    runs.push_back(std::move(run));
  }
  if (!runs.empty()) runs.back().s1 = path.length();
  return runs;
}

// The run a state belongs to. A moving state at a corner belongs to the run arriving there (it can
// only come to rest); a state at rest on a corner starts the next run.
int TimeParameterization::run_of(const std::vector<Run>& runs, double s, double sdot) {
  const int last = static_cast<int>(runs.size()) - 1;
  for (int r = 0; r <= last; ++r) {
    if (s < runs[r].s1) return r;
    if (s == runs[r].s1 && (sdot > 0.0 || r == last)) return r;
  }
  return last;
}

double TimeParameterization::max_start_speed(const JointPath& path, const JointMotionLimits& limits, double s) {
  const std::vector<Run> runs = make_runs(path, limits);
  if (runs.empty() || !std::isfinite(s)) return 0.0;
  // Incoming convention: at a corner the state belongs to the run that ends there.
  int r = 0;
  while (r + 1 < static_cast<int>(runs.size()) && s > runs[r].s1) ++r;
  const Run& run = runs[r];
  const double remaining = std::max(run.s1 - s, 0.0);
  return std::min(run.v_max, std::sqrt(2.0 * run.a_max * remaining));
}

TimeParameterization::TimeParameterization(JointPath path, JointMotionLimits limits, double speed_scale, double t0,
                                           PathState start) {
  check_scale(speed_scale);
  if (!std::isfinite(t0)) throw InputError("time parameterisation: start time is not finite");
  if (!std::isfinite(start.s) || start.s < 0.0 || start.s > path.length()) {
    throw InputError("time parameterisation: start arc length " + std::to_string(start.s) + " outside [0, " +
                     std::to_string(path.length()) + "]");
  }
  if (!std::isfinite(start.sdot) || start.sdot < 0.0) {
    throw InputError("time parameterisation: start speed " + std::to_string(start.sdot) + " must be finite and >= 0");
  }
  auto runs = std::make_shared<const std::vector<Run>>(make_runs(path, limits));
  const double bound = max_start_speed(path, limits, start.s);
  if (start.sdot > bound * (1.0 + kSpeedSlack)) {
    throw InputError("time parameterisation: start speed " + std::to_string(start.sdot) +
                     " rad/s exceeds the velocity limit or cannot stop before the next corner (max " +
                     std::to_string(bound) + " rad/s at s = " + std::to_string(start.s) + ")");
  }
  path_ = std::make_shared<const JointPath>(std::move(path));
  limits_ = std::make_shared<const JointMotionLimits>(std::move(limits));
  runs_ = std::move(runs);
  scale_ = speed_scale;
  t0_ = t0;
  build(start);
}

TimeParameterization::TimeParameterization(std::shared_ptr<const JointPath> path,
                                           std::shared_ptr<const JointMotionLimits> limits,
                                           std::shared_ptr<const std::vector<Run>> runs, double speed_scale, double t0,
                                           PathState start)
    : path_(std::move(path)), limits_(std::move(limits)), runs_(std::move(runs)), scale_(speed_scale), t0_(t0) {
  build(start);
}

void TimeParameterization::build(PathState start) {
  phases_.clear();
  const std::vector<Run>& runs = *runs_;
  double t = t0_;
  double s_end = start.s;
  if (!runs.empty()) {
    const int first = run_of(runs, start.s, start.sdot);
    add_run_profile(first, start.s, start.sdot, t);
    if (scale_ > 0.0) {
      for (int r = first + 1; r < static_cast<int>(runs.size()); ++r) add_run_profile(r, runs[r].s0, 0.0, t);
    }
    if (!phases_.empty()) s_end = phases_.back().s1;
  }
  // The last phase of a moving profile ends exactly at the path's length (see add_run_profile).
  reaches_goal_ = s_end >= path_->length();
  initial_s_ = start.s;
}

// Appends the phases that take run `r` from (s_begin, v_begin) to rest at its end (or, with scale 0,
// to rest as soon as possible). Phase boundaries are computed in arc length and the final braking
// phase ends exactly at run.s1, so waypoints are reached bit for bit.
void TimeParameterization::add_run_profile(int r, double s_begin, double v_begin, double& t) {
  const Run& run = (*runs_)[r];
  const double a = run.a_max;
  const double v_cap = scale_ * run.v_max;
  const double length = std::max(run.s1 - s_begin, 0.0);
  const auto push = [&](double s0, double s1, double v0, double v1, double acc, double duration) {
    if (duration <= 0.0) return;
    phases_.push_back({t, t + duration, s0, s1, v0, v1, acc, r});
    t += duration;
  };
  // Braking from v_begin to rest takes v^2 / (2a) of arc length. When that is the whole remaining
  // run (a start at the stop-in-time bound), brake over exactly `length` instead: the deceleration
  // v^2 / (2 length) then exceeds a only by the rounding the start check tolerates.
  const double braking = v_begin * v_begin / (2.0 * a);
  if (v_cap == 0.0 || braking >= length) {
    if (v_begin == 0.0) return;
    const double stop = std::min(braking, length);
    const double dec = braking >= length && length > 0.0 ? v_begin * v_begin / (2.0 * length) : a;
    push(s_begin, s_begin + stop, v_begin, 0.0, -dec, v_begin / dec);
    if (stop == length) phases_.back().s1 = run.s1;
    return;
  }
  const double d_stop = v_cap * v_cap / (2.0 * a);  // braking from the cruise speed
  if (v_begin >= v_cap) {
    // Slow down to the new cap first (a lower speed scale), cruise, brake.
    const double d_slow = (v_begin * v_begin - v_cap * v_cap) / (2.0 * a);
    const double s_cruise = s_begin + d_slow;
    const double s_brake = std::max(run.s1 - d_stop, s_cruise);
    push(s_begin, s_cruise, v_begin, v_cap, -a, (v_begin - v_cap) / a);
    push(s_cruise, s_brake, v_cap, v_cap, 0.0, (s_brake - s_cruise) / v_cap);
    push(s_brake, run.s1, v_cap, 0.0, -a, v_cap / a);
    return;
  }
  const double d_accel = (v_cap * v_cap - v_begin * v_begin) / (2.0 * a);
  if (d_accel + d_stop <= length) {
    // Trapezoid: accelerate to the cap, cruise, brake.
    const double s_cruise = s_begin + d_accel;
    const double s_brake = std::max(run.s1 - d_stop, s_cruise);
    push(s_begin, s_cruise, v_begin, v_cap, a, (v_cap - v_begin) / a);
    push(s_cruise, s_brake, v_cap, v_cap, 0.0, (s_brake - s_cruise) / v_cap);
    push(s_brake, run.s1, v_cap, 0.0, -a, v_cap / a);
    return;
  }
  // Triangle: the cap is not reached. Peak speed from (v_p^2 - v0^2) / 2a + v_p^2 / 2a = length.
  const double v_peak = std::sqrt(a * length + 0.5 * v_begin * v_begin);
  const double s_peak = std::min(s_begin + (v_peak * v_peak - v_begin * v_begin) / (2.0 * a), run.s1);
  push(s_begin, s_peak, v_begin, v_peak, a, (v_peak - v_begin) / a);
  push(s_peak, run.s1, v_peak, 0.0, -a, v_peak / a);
}

int TimeParameterization::phase_of(double t) const {
  const auto it =
      std::lower_bound(phases_.begin(), phases_.end(), t, [](const Phase& p, double x) { return p.t1 < x; });
  return it == phases_.end() ? static_cast<int>(phases_.size()) - 1 : static_cast<int>(it - phases_.begin());
}

PathState TimeParameterization::path_state_at(double t) const {
  if (phases_.empty()) return {initial_s_, 0.0};
  t = std::clamp(t, t0_, end_time());
  const Phase& p = phases_[phase_of(t)];
  double s = 0.0;
  double v = 0.0;
  if (p.v1 == 0.0 && p.a < 0.0) {
    // Braking to rest: evaluate from the end so that the rest position is exact.
    const double remaining = p.t1 - t;
    s = p.s1 - 0.5 * -p.a * remaining * remaining;
    v = -p.a * remaining;
  } else {
    const double tau = t - p.t0;
    s = p.s0 + p.v0 * tau + 0.5 * p.a * tau * tau;
    v = p.v0 + p.a * tau;
  }
  return {std::clamp(s, p.s0, p.s1), std::max(v, 0.0)};
}

TrajectoryPoint TimeParameterization::state_at(double t) const {
  TrajectoryPoint out;
  out.t = phases_.empty() ? t0_ : std::clamp(t, t0_, end_time());
  out.path = path_state_at(out.t);
  out.position = path_->position_at(out.path.s);
  out.q = path_->at(out.position);
  out.qdot = Eigen::VectorXd::Zero(path_->dimension());
  out.qddot = Eigen::VectorXd::Zero(path_->dimension());
  // After the end the arm rests where it ended: no velocity, no acceleration.
  if (phases_.empty() || t > end_time()) return out;
  const Phase& p = phases_[phase_of(out.t)];
  const Eigen::VectorXd& u = (*runs_)[p.run].u;
  out.sddot = p.a;
  out.qdot = u * out.path.sdot;
  out.qddot = u * p.a;
  return out;
}

TimeParameterization TimeParameterization::retimed(double t, double speed_scale) const {
  check_scale(speed_scale);
  const double at = phases_.empty() ? t0_ : std::clamp(t, t0_, end_time());
  // From t itself: after the end (at rest, stopped or at the goal) the new motion starts from that rest at t, not
  // back at the end time (which would put its command ahead of the arm by the time spent at rest).
  return TimeParameterization(path_, limits_, runs_, speed_scale, std::max(t, t0_), path_state_at(at));
}

StopEstimate TimeParameterization::stop_estimate(double t) const {
  StopEstimate out;
  const TrajectoryPoint now = state_at(t);
  out.s_stop = now.path.s;
  if (!phases_.empty() && now.path.sdot > 0.0) {
    const Phase& p = phases_[phase_of(now.t)];
    const Run& run = (*runs_)[p.run];
    // Same rule as add_run_profile with scale 0: brake at a_max, or over exactly the rest of the
    // run when the state sits on the stop-in-time bound.
    const double v = now.path.sdot;
    const double braking = v * v / (2.0 * run.a_max);
    const double length = std::max(run.s1 - now.path.s, 0.0);
    out.deceleration = braking >= length && length > 0.0 ? v * v / (2.0 * length) : run.a_max;
    out.time_s = v / out.deceleration;
    out.distance = std::min(braking, length);
    out.s_stop = out.distance == length ? run.s1 : now.path.s + out.distance;
  }
  out.q_stop = path_->at(out.s_stop);
  out.joint_travel = (out.q_stop - now.q).cwiseAbs();
  return out;
}

}  // namespace veer::planning
