// Speed and separation monitoring (ISO/TS 15066 5.5.4) in the controller's step: the protective separation
// distance from the arm's speed toward the closest obstacle, its braking under the plant limits, the latencies and
// the obstacle's tracked speed, and the largest speed factor that keeps it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "controller_state.hpp"
#include "veer/collision/safe_distance.hpp"

namespace veer::avoidance {

Separation separation_terms(const ControllerConfig& config, double factor, const SeparationInputs& in) {
  Separation t;
  const double v_robot = std::max(0.0, factor * in.robot_approach_mps);
  const double ramp_s = config.braking_deceleration / config.braking_jerk;  // deceleration builds up
  t.reaction_time_s = in.reaction_time_s;
  t.stopping_time_s = ramp_s + factor * in.fastest_joint_speed / config.braking_deceleration;
  t.obstacle_travel_m = in.obstacle_approach_mps * (t.reaction_time_s + t.stopping_time_s);
  t.reaction_travel_m = v_robot * t.reaction_time_s;
  // Braking: full speed through the ramp, then (at most) linear deceleration to rest.
  t.stopping_m = v_robot * (ramp_s + 0.5 * (t.stopping_time_s - ramp_s));
  t.intrusion_m = config.intrusion_distance_m;
  t.total_m = t.obstacle_travel_m + t.reaction_travel_m + t.stopping_m + t.intrusion_m;
  return t;
}

double separation_speed_factor(const ControllerConfig& config, const SeparationInputs& in) {
  const auto keeps = [&](double f) {
    return in.clearance_m - separation_terms(config, f, in).total_m >= config.safe_distance_m;
  };
  if (in.robot_approach_mps <= 0.0 || keeps(1.0)) return 1.0;  // not closing in, or safe at full speed
  if (!keeps(0.0)) return 0.0;
  double lo = 0.0;
  double hi = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (keeps(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace veer::avoidance

namespace veer::avoidance::detail {
namespace {

// Arc length (rad) before a corner from which the arm is taken to head along the next segment as well: it slows
// into the corner and leaves it along the next one within a few control periods.
constexpr double kCornerLookahead = 0.05;

// Unit tangent of the path's segment i (clamped to the path's segments), joint space.
Eigen::VectorXd tangent_of(const planning::JointPath& path, int segment) {
  const int i = std::clamp(segment, 0, std::max(0, path.segment_count() - 1));
  if (path.segment_count() == 0) return Eigen::VectorXd::Zero(path.dimension());
  const Eigen::VectorXd d = path.waypoint(i + 1) - path.waypoint(i);
  const double n = d.norm();
  return n > 0.0 ? Eigen::VectorXd(d / n) : Eigen::VectorXd::Zero(path.dimension());
}

// The fastest arc-length speed the velocity limits allow along unit direction u, rad/s.
double fastest_along(const robot::KinematicChain& chain, const Eigen::VectorXd& u) {
  double v = std::numeric_limits<double>::infinity();
  const std::span<const double> limits = chain.velocity_limits();
  for (Eigen::Index j = 0; j < u.size(); ++j) {
    if (std::abs(u[j]) > 1e-12) v = std::min(v, limits[static_cast<std::size_t>(j)] / std::abs(u[j]));
  }
  return std::isfinite(v) ? v : 0.0;
}

}  // namespace

SeparationLimit separation_limit(ControllerContext& c, const ControllerMemory& m, const ControllerInput& in,
                                 const collision::MonitorResult& closest) {
  SeparationLimit limit;
  const ControllerConfig& config = c.config;
  if (!config.ssm || closest.status != collision::MonitorStatus::kOk || closest.obstacle < 0) return limit;
  const std::optional<planning::PathPosition> position = c.arm_position(in);
  if (!position) return limit;
  SeparationInputs& s = limit.inputs;
  // The arm's motion at speed factor 1: along the path's tangent at the task's speed, and near a corner along
  // the next segment's too (the worse of the two counts: a step aside turns back there).
  const planning::JointPath& path = *in.path;
  const bool near_corner =
      position->segment + 1 < path.segment_count() &&
      path.arc_length_at_waypoint(position->segment + 1) - path.arc_length(*position) < kCornerLookahead;
  s.robot_approach_mps = -std::numeric_limits<double>::infinity();
  s.fastest_joint_speed = 0.0;
  for (int segment = position->segment; segment <= position->segment + (near_corner ? 1 : 0); ++segment) {
    const Eigen::VectorXd u = tangent_of(path, segment);
    const double nominal = std::isfinite(in.nominal_path_speed) && in.nominal_path_speed >= 0.0
                               ? in.nominal_path_speed
                               : fastest_along(c.robot.chain, u);
    c.qdot_nominal = u * nominal;
    const double fastest = c.qdot_nominal.cwiseAbs().maxCoeff();
    const double v_robot = collision::robot_approach_speed(
        c.robot.chain, c.monitor.link_poses(), closest,
        std::span<const double>(c.qdot_nominal.data(), static_cast<std::size_t>(c.qdot_nominal.size())));
    s.fastest_joint_speed = std::max(s.fastest_joint_speed, fastest);
    s.robot_approach_mps =
        std::max(s.robot_approach_mps, std::isfinite(v_robot) ? v_robot : fastest);  // unknown: worst
  }
  // The obstacle's speed toward the arm: tracked, or a person's when it is new.
  const auto index = static_cast<std::size_t>(closest.obstacle);
  const auto tracked = m.tracker.tracked();
  const auto velocities = m.tracker.velocities();
  if (index < tracked.size() && tracked[index] != 0 && index < velocities.size()) {
    s.obstacle_approach_mps = std::max(0.0, collision::obstacle_approach_speed(closest, velocities[index]));
  } else {
    s.obstacle_approach_mps = config.unknown_obstacle_speed_mps;
  }
  // From the exposure of the data this step sees to the arm's answer to the next decision.
  s.reaction_time_s = std::max(0.0, in.t_s - m.seen->timestamp_s) + config.command_latency_s + config.control_period_s;
  s.clearance_m = closest.distance;

  limit.factor = separation_speed_factor(config, s);
  limit.terms = separation_terms(config, limit.factor, s);
  return limit;
}

}  // namespace veer::avoidance::detail
