// The `ssm_stop` baseline: speed and separation monitoring on the unchanged path (slow, stop, resume when clear).
#include "ssm_stop_policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "veer/avoidance/controller.hpp"
#include "veer/avoidance/obstacle_motion.hpp"
#include "veer/avoidance/separation.hpp"
#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/safe_distance.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {
namespace {

using avoidance::Reason;

Decision stop(Decision d, Reason reason) {
  d.action = Action::kStop;
  d.reason = reason;
  d.speed_factor = 0.0;
  return d;
}

// Unit tangent (joint space) of the path's segment at arc length s.
Eigen::VectorXd tangent_at(const planning::JointPath& path, double s) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(path.dimension());
  if (path.segment_count() == 0) return u;
  const std::optional<planning::PathPosition> here = path.find_position_at(std::clamp(s, 0.0, path.length()));
  const int i = here ? std::clamp(here->segment, 0, path.segment_count() - 1) : 0;
  const Eigen::VectorXd d = path.waypoint(i + 1) - path.waypoint(i);
  const double n = d.norm();
  if (n > 0.0) u = d / n;
  return u;
}

}  // namespace

struct SsmStopPolicy::State {
  explicit State(const Scenario& s)
      : config(scenario_controller_config(s)),
        chain(s.robot.chain),
        monitor(s.robot.chain, s.robot.collision),
        q(s.robot.chain.dof()),
        qdot_nominal(s.robot.chain.dof()) {}

  avoidance::ControllerConfig config;
  const robot::KinematicChain& chain;
  collision::DistanceMonitor monitor;
  avoidance::ObstacleTracker tracker;
  const perception::ObstacleSet* seen{nullptr};
  std::uint64_t seen_frame{0};
  bool stopped_close{false};       // below the stop distance, until beyond the resume distance
  bool stopped_separation{false};  // stopped by the separation, until it allows min_speed_factor again
  Eigen::VectorXd q;               // the state predicted for the command's arrival
  Eigen::VectorXd qdot_nominal;    // the arm's joint velocity on the path at speed factor 1
};

SsmStopPolicy::SsmStopPolicy(const Scenario& scenario) : state_(std::make_unique<State>(scenario)) {}
SsmStopPolicy::~SsmStopPolicy() = default;

Decision SsmStopPolicy::step(const PolicyInput& in) {
  State& st = *state_;
  const avoidance::ControllerConfig& config = st.config;
  Decision d;
  const int dof = st.chain.dof();
  const auto finite = [](double v) { return std::isfinite(v); };
  if (static_cast<int>(in.q.size()) != dof || static_cast<int>(in.qdot.size()) != dof ||
      !std::all_of(in.q.begin(), in.q.end(), finite) || !std::all_of(in.qdot.begin(), in.qdot.end(), finite)) {
    return stop(std::move(d), Reason::kInvalidState);
  }
  // Decide for where the arm will be when the command acts (its velocity held, within the joint limits).
  const std::span<const double> lower = st.chain.lower_limits();
  const std::span<const double> upper = st.chain.upper_limits();
  for (int j = 0; j < dof; ++j) {
    const auto i = static_cast<std::size_t>(j);
    st.q[j] = std::clamp(in.q[i] + in.qdot[i] * config.command_latency_s, lower[i], upper[i]);
  }
  if (in.obstacles == nullptr) return stop(std::move(d), Reason::kNoObstacleData);
  if (in.new_frame || in.obstacles != st.seen || in.obstacles->frame_id() != st.seen_frame) {
    st.seen = in.obstacles;
    st.seen_frame = in.obstacles->frame_id();
    st.monitor.set_obstacles(*in.obstacles);
    if (perception::usable(in.obstacles->status)) (void)st.tracker.update(*in.obstacles);
  }
  const perception::ObstacleSet& set = *st.seen;
  if (!perception::usable(set.status)) return stop(std::move(d), Reason::kUnusableFrame);
  if (!(in.t_s - set.timestamp_s <= config.camera_latency_s + config.stale_timeout_s)) {
    return stop(std::move(d), Reason::kStaleData);
  }

  const double t_monitor = avoidance::steady_seconds();
  collision::MeasureRequest request;
  request.obstacle_margin_m = config.obstacle_margin_m;
  const collision::MonitorResult& closest =
      st.monitor.measure(std::span<const double>(st.q.data(), static_cast<std::size_t>(dof)), request);
  d.times.monitor_s = avoidance::steady_seconds() - t_monitor;
  d.times.total_s = d.times.monitor_s;
  if (closest.status == collision::MonitorStatus::kNoObstacles) {
    st.stopped_close = st.stopped_separation = false;
    return d;  // follow at full speed
  }
  if (closest.status != collision::MonitorStatus::kOk) return stop(std::move(d), Reason::kUnusableFrame);
  d.closest = avoidance::ClosestPair{closest.distance, closest.shape, closest.link,
                                     closest.obstacle, closest.p_WA,  closest.p_WB};

  // The protective stop below the stop distance, latched until the resume distance.
  if (closest.distance < config.stop_distance_m) st.stopped_close = true;
  if (st.stopped_close && closest.distance < config.resume_distance_m) return stop(std::move(d), Reason::kTooClose);
  st.stopped_close = false;

  // Speed and separation: the arm's closest point at speed factor 1 on the path, the obstacle's tracked speed (a
  // person's when it is new), the data's age plus the command latency and one control period.
  const planning::JointPath& path = in.trajectory->path();
  const Eigen::VectorXd u = tangent_at(path, in.trajectory->path_state_at(in.t_s).s);
  double nominal = in.nominal_path_speed;
  if (!(std::isfinite(nominal) && nominal >= 0.0)) {  // not known: the fastest the velocity limits allow
    nominal = std::numeric_limits<double>::infinity();
    const std::span<const double> limits = st.chain.velocity_limits();
    for (int j = 0; j < dof; ++j) {
      if (std::abs(u[j]) > 1e-12) nominal = std::min(nominal, limits[static_cast<std::size_t>(j)] / std::abs(u[j]));
    }
    if (!std::isfinite(nominal)) nominal = 0.0;
  }
  st.qdot_nominal = u * nominal;
  avoidance::SeparationInputs s;
  s.clearance_m = closest.distance;
  s.fastest_joint_speed = st.qdot_nominal.cwiseAbs().maxCoeff();
  const double v_robot =
      collision::robot_approach_speed(st.chain, st.monitor.link_poses(), closest,
                                      std::span<const double>(st.qdot_nominal.data(), static_cast<std::size_t>(dof)));
  s.robot_approach_mps = std::isfinite(v_robot) ? v_robot : s.fastest_joint_speed;
  const auto index = static_cast<std::size_t>(closest.obstacle);
  const auto tracked = st.tracker.tracked();
  const auto velocities = st.tracker.velocities();
  s.obstacle_approach_mps = index < tracked.size() && tracked[index] != 0 && index < velocities.size()
                                ? std::max(0.0, collision::obstacle_approach_speed(closest, velocities[index]))
                                : config.unknown_obstacle_speed_mps;
  s.reaction_time_s = std::max(0.0, in.t_s - set.timestamp_s) + config.command_latency_s + config.control_period_s;
  const double factor = avoidance::separation_speed_factor(config, s);
  d.separation = avoidance::separation_terms(config, factor, s);
  // Resume only with some speed to spare, so that noise at the limit does not start and stop the arm every frame.
  if (factor <= 0.0 || (st.stopped_separation && factor < config.min_speed_factor)) {
    st.stopped_separation = true;
    return stop(std::move(d), Reason::kSeparation);
  }
  st.stopped_separation = false;
  if (factor < 1.0) {
    d.action = Action::kScaleSpeed;
    d.reason = Reason::kSeparation;
    d.speed_factor = factor;
  } else {
    d.reason = Reason::kPathFree;
  }
  return d;
}

}  // namespace veer::sim
