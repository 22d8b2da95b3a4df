// The step aside (Reason::kEvading). Stopping is safe only where no obstacle is coming. When the arm's own
// configuration is within the safe distance of where the obstacles may be (the swept volumes of moving ones, the
// hulls of still ones), it steps aside: to the nearby configuration (EvasionSettings) whose forecast clearance
// (motion_forecast.cpp: the plant's profile against the obstacles moving on) beats braking where the arm is, by a
// straight motion proven never to close in on the obstacles where they are inside the safe distance; then back
// to here at the task's speed and on along the path, judged again on every frame.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "controller_state.hpp"

namespace veer::avoidance::detail {
namespace {

// The arm's configuration q moved along `path` and joint by joint, as the settings list them (within limits).
std::vector<Eigen::VectorXd> candidates_near(const ControllerContext& c, const planning::JointPath& path,
                                             double s_here) {
  const Eigen::VectorXd& q = c.q;
  std::vector<Eigen::VectorXd> candidates;
  for (double ds : c.evasion.path_offsets_rad) {
    if (s_here + ds > 0.0 && s_here + ds < path.length()) candidates.push_back(path.at(s_here + ds));
  }
  for (int j = 0; j < q.size(); ++j) {
    for (double delta : c.evasion.joint_offsets_rad) {
      Eigen::VectorXd candidate = q;
      candidate[j] += delta;
      const std::span<const double> values(candidate.data(), static_cast<std::size_t>(candidate.size()));
      if (c.robot.chain.within_limits(values)) candidates.push_back(std::move(candidate));
    }
  }
  return candidates;
}

// How far ahead (s) a step aside is forecast, and by how much (m) its forecast must beat braking where the arm is.
constexpr double kEvasionHorizon = 1.0;
constexpr double kMinForecastGain = 0.005;
// A step aside shorter than this (rad, every joint) is no step.
constexpr double kMinStepRad = 0.02;
// Points of a step aside at which its clearance must still be growing.
constexpr int kPeakSamples = 8;

// Tolerance (m) of "never closer": the adaptive path check proves a motion in steps that shrink with the margin
// over the required clearance, so it needs some; the clearance peak cut (up_to_clearance_peak) keeps the motion
// from closing in by more than its sampling.
constexpr double kKeptTolerance = 0.002;

// The clearance a step aside keeps from the obstacles where they are: inside the safe distance all of what the arm
// has (it never closes in there), outside it the safe distance less the slack.
double kept_clearance(const ControllerContext& c, double distance) {
  return std::min(distance - kKeptTolerance, c.config.safe_distance_m - kClearanceSlack);
}

// How far past a step aside's target (as a multiple of the step) a stop called on the way ends at worst. Until the
// stop takes effect the arm follows the step, whose own deceleration would end at the target; the brakes then
// have to turn the step's acceleration into the full deceleration at the jerk limit (2a/j), during which the arm
// travels on at about its peak velocity for half that time, and the decision may come a control period late.
double stop_overshoot(const ControllerContext& c, const Eigen::VectorXd& step, double speed_scale) {
  double scale = std::numeric_limits<double>::infinity();  // joint velocity per unit of `step` at the peak
  for (int j = 0; j < step.size(); ++j) {
    if (std::abs(step[j]) > 0.0) {
      scale = std::min(scale, speed_scale * c.motion_limits.max_velocity[j] / std::abs(step[j]));
    }
  }
  if (!std::isfinite(scale)) return 0.0;
  const ControllerConfig& k = c.config;
  return scale * (k.braking_deceleration / k.braking_jerk + k.control_period_s);
}

// The step aside from q towards `candidate`, proven together with the stops that may cut it (stop_overshoot):
// the candidate itself, else the longest part of it whose overshoot stays proven; none when that part is no step.
std::optional<Eigen::VectorXd> proven_with_its_stop(const ControllerContext& c, const ObstacleQuery& where_they_are,
                                                    const Eigen::VectorXd& q, const Eigen::VectorXd& candidate) {
  const Eigen::VectorXd step = candidate - q;
  const double overshoot = stop_overshoot(c, step, c.config.evade_speed_scale);
  const double proven = where_they_are.valid_fraction(q, q + (1.0 + overshoot) * step) * (1.0 + overshoot);
  if (proven >= 1.0 + overshoot) return candidate;
  const double part = proven - overshoot;
  if (!(part > 0.0) || part * step.cwiseAbs().maxCoeff() < kMinStepRad) return std::nullopt;
  return Eigen::VectorXd(q + part * step);
}

}  // namespace

Eigen::VectorXd up_to_clearance_peak(const ObstacleQuery& where_they_are, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& candidate) {
  double previous = where_they_are.dynamic_clearance(q);
  for (int k = 1; k <= kPeakSamples; ++k) {
    const double f = static_cast<double>(k) / kPeakSamples;
    const double clearance = where_they_are.dynamic_clearance(q + f * (candidate - q));
    if (clearance < previous) {
      return k == 1 ? q : Eigen::VectorXd(q + (static_cast<double>(k - 1) / kPeakSamples) * (candidate - q));
    }
    previous = clearance;
  }
  return candidate;
}

Evasion evade(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d) {
  if (!c.config.evade) return {false, std::move(d)};
  const Eigen::VectorXd& q = c.q;
  const planning::JointPath& path = *in.path;
  const int target_index = evasion_target_index(m, path);
  const bool under_way =
      target_index > 0 && (std::isnan(in.path_s) || in.path_s < path.arc_length_at_waypoint(target_index));
  const double kept = kept_clearance(c, distance);
  const auto keep_going = [&d, &m]() {
    m.evasion_dropped = false;
    d.action = Action::kFollow;
    d.reason = Reason::kEvading;
    d.speed_factor = 1.0;
    d.path.reset();
    return Evasion{true, std::move(d)};
  };
  // Between frames nothing new is known: a step aside under way goes on while its way stays clear of where the
  // obstacles are (re-deciding every step would restart the arm from rest each time and get it nowhere).
  if (!in.new_frame) {
    if (under_way && !m.evasion_dropped && c.query(m.seen, kept, 0.0).is_motion_valid(q, m.evasion_target)) {
      return keep_going();
    }
    return {false, std::move(d)};
  }
  m.evasion_dropped = true;  // until this frame's decision takes a step
  const double threat = c.query(m.ahead, 0.0, 0.0).dynamic_clearance(q);
  if (!(threat < c.config.safe_distance_m)) {
    if (under_way && c.query(m.seen, kept, 0.0).is_motion_valid(q, m.evasion_target)) return keep_going();
    return {false, std::move(d)};
  }
  const std::optional<planning::PathPosition> position = c.arm_position(in);
  if (!position) return {false, std::move(d)};
  const planning::PathPosition here = *position;
  const double t_evade = c.clock();
  std::vector<Eigen::VectorXd> candidates = candidates_near(c, path, path.arc_length(here));
  const ObstacleQuery where_they_are_now = c.query(m.seen, 0.0, 0.0);
  // Each step ends before its clearance peak by as much as a stop on the way would overshoot it: braking past
  // the peak would close in again.
  for (Eigen::VectorXd& candidate : candidates) {
    const double overshoot = stop_overshoot(c, candidate - q, c.config.evade_speed_scale);
    const Eigen::VectorXd peak = up_to_clearance_peak(where_they_are_now, q, q + (1.0 + overshoot) * (candidate - q));
    candidate = q + (peak - q) / (1.0 + overshoot);
  }
  if (under_way) candidates.insert(candidates.begin(), m.evasion_target);
  // Every candidate is judged by the clearance it is forecast to keep while the obstacles move on, against
  // braking where the arm is: a step aside must do better than the stop it replaces, at its worst or in the end
  // (where the obstacles stand still, both start from the clearance the arm has now), and never worse at its worst.
  const double horizon = kEvasionHorizon;
  const Forecast stop_forecast = forecast_clearance(c, m, in, q, 1.0, horizon);
  struct Ranked {
    double bucket;  // the lowest clearance, to kMinForecastGain
    double last;
    int index;
  };
  std::vector<Ranked> ranked;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if ((candidates[i] - q).cwiseAbs().maxCoeff() < kMinStepRad) continue;
    if (c.checker.static_clearance(candidates[i]) < 0.0) continue;
    Forecast f = forecast_clearance(c, m, in, candidates[i], c.config.evade_speed_scale, horizon);
    if (!std::isinf(f.closes_in_at)) {
      // The step would close in on where the obstacles will be by then: it ends before that, by as much as a stop
      // on the way would overshoot it, or it is no step.
      const Eigen::VectorXd step = candidates[i] - q;
      const double keep = f.closes_in_at / (1.0 + stop_overshoot(c, step, c.config.evade_speed_scale));
      if (!(keep * step.cwiseAbs().maxCoeff() >= kMinStepRad)) continue;
      candidates[i] = q + keep * step;
      f = forecast_clearance(c, m, in, candidates[i], c.config.evade_speed_scale, horizon);
      if (!std::isinf(f.closes_in_at)) continue;
    }
    if (under_way && i == 0) {  // hysteresis: keep the step under way
      f.lowest += c.evasion.min_gain_m;
      f.last += c.evasion.min_gain_m;
    }
    const bool no_worse = f.lowest >= stop_forecast.lowest - kKeptTolerance;
    const bool better =
        f.lowest > stop_forecast.lowest + kMinForecastGain || f.last > stop_forecast.last + kMinForecastGain;
    if (no_worse && better) {
      ranked.push_back({std::floor(f.lowest / kMinForecastGain), f.last, static_cast<int>(i)});
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    return a.bucket != b.bucket ? a.bucket > b.bucket : a.last > b.last;
  });
  // The motion itself never closes in on where the obstacles are inside the safe distance, and keeps off the
  // static scene; so does a stop called on the way, up to where it ends at worst.
  const ObstacleQuery where_they_are = c.query(m.seen, kept, c.static_requirement(c.checker.static_clearance(q)));
  int chosen = -1;
  for (const Ranked& r : ranked) {
    Eigen::VectorXd& candidate = candidates[static_cast<std::size_t>(r.index)];
    if (std::optional<Eigen::VectorXd> proven = proven_with_its_stop(c, where_they_are, q, candidate)) {
      candidate = std::move(*proven);
      chosen = r.index;
      break;
    }
  }
  d.times.replan_s += c.elapsed_since(t_evade);
  if (chosen < 0) return {false, std::move(d)};
  if (under_way && chosen == 0 && candidates[0] == m.evasion_target) return keep_going();
  const Eigen::VectorXd& target = candidates[static_cast<std::size_t>(chosen)];
  std::vector<Eigen::VectorXd> waypoints = {q, target, q};
  // Then the rest of the path after the arm's position; at the path's end, the end itself: the arm may be short
  // of it (it lags its command), and the way back must still arrive there.
  const planning::JointPath rest = path.sub_path(here);
  if (rest.waypoint_count() == 1) {
    waypoints.push_back(rest.waypoint(0));
  } else {
    waypoints.insert(waypoints.end(), rest.waypoints().begin() + 1, rest.waypoints().end());
  }
  m.evasion_target = target;
  m.evasion_dropped = false;
  d = issue_as_planned(m, std::move(d), std::move(waypoints), Reason::kEvading);
  d.path_speed_scale = c.config.evade_speed_scale;
  return {true, std::move(d)};
}

}  // namespace veer::avoidance::detail
