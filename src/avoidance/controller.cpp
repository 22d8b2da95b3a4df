// The controller's step: the orchestration of its stages (each in its own file, see controller_state.hpp) over
// the memory the step carries to the next one.
#include "veer/avoidance/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "controller_state.hpp"
#include "veer/avoidance/joint_bounds.hpp"
#include "veer/avoidance/static_obstacles.hpp"
#include "veer/error.hpp"

namespace veer::avoidance {
namespace detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Clock skew (s) tolerated between a frame's stamp and the robot state's time before the frame counts as stamped
// in the future.
constexpr double kFutureFrameTolerance = 0.005;

planning::PlannerOptions planner_options(const ControllerConfig& c) {
  planning::PlannerOptions o;
  o.planner = c.planner;
  o.time_budget_s = c.plan_budget_s;
  o.max_iterations = static_cast<std::size_t>(c.plan_max_iterations);
  o.shortcut_attempts = c.shortcut_attempts;
  o.wall_clock_budget = c.real_time;
  return o;
}

// The plant as the controller knows it: the chain's velocity limits, its braking deceleration for every joint.
planning::JointMotionLimits motion_limits_of(const robot::KinematicChain& chain, const ControllerConfig& c) {
  const std::span<const double> v = chain.velocity_limits();
  planning::JointMotionLimits limits;
  limits.max_velocity = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  limits.max_acceleration = Eigen::VectorXd::Constant(chain.dof(), c.braking_deceleration);
  return limits;
}

// Arc length per metre of the fastest point of the arm in any joint direction: no point of link k moves more
// than sum_j c_kj |dq_j| <= |c_k| |dq| (Cauchy-Schwarz), so |dq| <= d / max_k |c_k| moves no point more than d.
double metres_to_arc_length(const robot::MotionBound& bound) {
  double worst = 0.0;
  for (int k = 0; k < bound.link_count(); ++k) {
    double sq = 0.0;
    for (double c : bound.coefficients(k)) sq += c * c;
    worst = std::max(worst, std::sqrt(sq));
  }
  return worst > 0.0 ? 1.0 / worst : kInf;
}

// The robot state has the chain's size, is finite, and comes with a path of the chain's dimension.
bool state_fits(const ControllerInput& in, int dof) {
  const auto finite = [](double v) { return std::isfinite(v); };
  return static_cast<int>(in.q.size()) == dof && static_cast<int>(in.qdot.size()) == dof &&
         std::all_of(in.q.begin(), in.q.end(), finite) && std::all_of(in.qdot.begin(), in.qdot.end(), finite) &&
         std::isfinite(in.t_s) && in.path != nullptr && in.path->dimension() == dof;
}

// A new frame: the monitor measures it, the tracker estimates its obstacles' velocities, and the path ahead is
// checked against it or, when obstacles move, against where they may be within the prediction horizon.
void take_frame(ControllerContext& c, ControllerMemory& m, const perception::ObstacleSet& set, double t_s) {
  m.seen = &set;
  m.seen_frame = set.frame_id();
  c.monitor.set_obstacles(set);
  c.forecaster.set_obstacles(set);
  m.plan_failed = false;
  m.ahead = m.seen;
  m.obstacle_speed = 0.0;
  if (!perception::usable(set.status)) return;
  const auto velocities = m.tracker.update(set);
  m.obstacle_speed = m.tracker.max_speed();
  if (c.config.prediction_horizon_s > 0.0 && m.obstacle_speed > c.config.min_tracked_speed_mps) {
    // From the frame's exposure: the frame's age now, the command latency, then the horizon.
    const double age = std::max(0.0, t_s - set.timestamp_s);
    sweep_obstacles(set, velocities, c.config.prediction_horizon_s + age + c.config.command_latency_s,
                    c.config.min_tracked_speed_mps, m.swept);
    m.ahead = &m.swept;
  }
}

// Stage 1: the closest distance between the padded links and the grown hulls, every step (the arm moves between
// frames). Fills the closest pair; the result stays valid until the monitor's next query.
const collision::MonitorResult& measure_closest(ControllerContext& c, const ControllerInput& in, Decision& d) {
  const double t_monitor = c.clock();
  collision::MeasureRequest request;
  request.obstacle_margin_m = c.config.obstacle_margin_m;
  const collision::MonitorResult& r = c.monitor.measure(in.q, request);
  d.times.monitor_s = c.elapsed_since(t_monitor);
  if (r.status == collision::MonitorStatus::kOk)
    d.closest = ClosestPair{r.distance, r.shape, r.link, r.obstacle, r.p_WA, r.p_WB};
  return r;
}

// Speed and separation monitoring would let the arm start on `waypoints` (from c.q): the check the next step makes
// of the path, made before it is issued. Inside what monitoring lets the arm close in to, a path that starts by
// closing in (by however little) would only stop the arm again, and a stop that repeats is one that lasts.
bool monitoring_lets_it_start(ControllerContext& c, const ControllerMemory& m, const ControllerInput& in,
                              const std::vector<Eigen::VectorXd>& waypoints) {
  if (!c.config.ssm || m.seen == nullptr || waypoints.size() < 2) return true;
  collision::MeasureRequest request;
  request.obstacle_margin_m = c.config.obstacle_margin_m;
  const collision::MonitorResult& closest = c.monitor.measure(in.q, request);
  if (closest.status != collision::MonitorStatus::kOk)
    return true;  // nothing to keep apart from: the path's own checks
  const planning::JointPath path(waypoints);
  ControllerInput on_path = in;
  on_path.path = &path;
  on_path.path_s = 0.0;
  on_path.nominal_path_speed = std::numeric_limits<double>::quiet_NaN();  // the fastest it may go
  return separation_limit(c, m, on_path, closest).factor > 0.0;
}

// A follow or slow-down decision within what speed and separation monitoring allows on the path being executed.
Decision keep_separation(Decision d, const SeparationLimit& limit) {
  if (d.action == Action::kNewPath || d.action == Action::kStop || !(limit.factor < d.speed_factor)) return d;
  if (limit.factor <= 0.0) return stop(std::move(d), Reason::kSeparation);
  d.action = Action::kScaleSpeed;
  d.reason = Reason::kSeparation;
  d.speed_factor = limit.factor;
  return d;
}

// A stop that may last (`stopped`): off the static scene first if the arm rests inside it, else escalation when due.
Decision past_the_stop(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance,
                       Decision stopped) {
  Decision off = step_off_static(c, m, in, std::move(stopped));
  if (off.action == Action::kNewPath) return off;
  return escalate(c, m, in, distance, std::move(off));
}

// The decision for one step, before the deadline is applied.
Decision decide(ControllerContext& c, ControllerMemory& m, const ControllerInput& in) {
  Decision d;
  const ControllerConfig& config = c.config;
  const int dof = c.robot.chain.dof();
  if (!state_fits(in, dof)) return stop(std::move(d), Reason::kInvalidState);
  // The decision acts the command latency from now: decide for where the arm will be then (its velocity held;
  // within the joint limits).
  for (int j = 0; j < dof; ++j) {
    const auto i = static_cast<std::size_t>(j);
    c.q[j] = std::clamp(in.q[i] + in.qdot[i] * config.command_latency_s, c.limits.lower[j], c.limits.upper[j]);
  }

  if (in.obstacles == nullptr) {
    m.seen = nullptr;
    c.monitor.clear_obstacles();
    c.forecaster.clear_obstacles();
    return stop(std::move(d), Reason::kNoObstacleData);
  }
  // A frame is new when the caller says so, when it is another frame (its id) or lives elsewhere (re-taking a
  // frame only repeats work; missing one would keep measuring a stale set).
  if (in.new_frame || in.obstacles != m.seen || in.obstacles->frame_id() != m.seen_frame) {
    take_frame(c, m, *in.obstacles, in.t_s);
  }
  if (!perception::usable(m.seen->status)) return stop(std::move(d), Reason::kUnusableFrame);
  if (!(in.t_s - m.seen->timestamp_s <= config.camera_latency_s + config.stale_timeout_s)) {
    return stop(std::move(d), Reason::kStaleData);
  }
  // A frame stamped after the robot state's time comes from a clock that cannot be trusted (NaN included).
  if (!(m.seen->timestamp_s <= in.t_s + kFutureFrameTolerance)) return stop(std::move(d), Reason::kUnusableFrame);

  const collision::MonitorResult& closest = measure_closest(c, in, d);
  if (closest.status == collision::MonitorStatus::kInvalidInput) return stop(std::move(d), Reason::kInvalidState);
  if (closest.status != collision::MonitorStatus::kOk && closest.status != collision::MonitorStatus::kNoObstacles) {
    return stop(std::move(d), Reason::kUnusableFrame);
  }
  const double distance = closest.distance;
  const SeparationLimit separation = separation_limit(c, m, in, closest);
  d.separation = separation.terms;
  if (separation.factor <= 0.0 && !m.stopped_close && distance >= config.stop_distance_m) {
    // It cannot stop in time on this path: step aside if an obstacle is coming, else brake, and when that lasts
    // (a person holding still within the separation distance of the path ahead), escalate to another way.
    Evasion aside = evade(c, m, in, distance, std::move(d));
    if (aside.taken) return std::move(aside.decision);
    return past_the_stop(c, m, in, distance, stop(std::move(aside.decision), Reason::kSeparation));
  }

  // Too close: a protective stop (latched until the resume distance), unless stopping is what is unsafe.
  if (distance < config.stop_distance_m) m.stopped_close = true;
  if (m.stopped_close && distance < config.resume_distance_m) {
    Evasion aside = evade(c, m, in, distance, std::move(d));
    return aside.taken ? std::move(aside.decision) : stop(std::move(aside.decision), Reason::kTooClose);
  }
  m.stopped_close = false;

  // Moving obstacles are looked at earlier: as far as the fastest of them gets within the prediction horizon. A
  // path found blocked stays checked a little farther out: the distance and the tracked speeds jitter, and
  // "clear" on every other frame would reset the stop that escalation past a dead end waits for.
  const double check_distance = config.check_distance_m + m.obstacle_speed * config.prediction_horizon_s +
                                (m.blocked_ahead ? kCheckDistanceHysteresis : 0.0);
  m.blocked_ahead = false;
  if (!(distance < check_distance)) {
    d.action = Action::kFollow;
    d.reason = Reason::kClear;
    d.speed_factor = 1.0;
    return keep_separation(after_retreat(c, m, in, distance, rejoin(c, m, in, distance, std::move(d))), separation);
  }
  d = check_path_ahead(c, m, in, distance, std::move(d));
  if (d.action == Action::kFollow) {
    return keep_separation(after_retreat(c, m, in, distance, rejoin(c, m, in, distance, std::move(d))), separation);
  }
  if (d.action == Action::kScaleSpeed) return keep_separation(std::move(d), separation);
  if (d.action == Action::kStop && (d.reason == Reason::kLocalGoalBlocked || d.reason == Reason::kNoLocalPath)) {
    m.blocked_ahead = true;
    // A dead end: step aside if an obstacle is coming, else escalate (escalation.cpp) when it is due.
    Evasion aside = evade(c, m, in, distance, std::move(d));
    if (aside.taken) return std::move(aside.decision);
    return past_the_stop(c, m, in, distance, std::move(aside.decision));
  }
  return d;
}

}  // namespace

ControllerContext::ControllerContext(robot::RobotModel r, std::span<const geometry::PlacedShape> static_scene,
                                     ControllerConfig c, StepClock k)
    : description(robot::RobotDescription::make(std::move(r), "avoidance controller")),
      robot(description->model()),
      config(std::move(c)),
      clock(std::move(k)),
      monitor(description),
      paths(description),
      checker(description, static_obstacle_set(static_scene)),
      limits(joint_bounds(robot.chain, "avoidance controller")),
      planner(planner_options(config)),
      motion_limits(motion_limits_of(robot.chain, config)),
      forecaster(description),
      arc_per_metre(metres_to_arc_length(description->motion_bound())),
      q(robot.chain.dof()),
      qdot_nominal(robot.chain.dof()),
      static_set(static_obstacle_set(static_scene)) {
  if (!clock) throw InputError("avoidance controller: no clock given");
}

ObstacleQuery ControllerContext::query(const perception::ObstacleSet* obstacles, double dynamic_clearance_m,
                                       double static_clearance_m) {
  CheckRequest r;
  r.obstacles = obstacles;
  r.dynamic_clearance_m = dynamic_clearance_m;
  r.obstacle_margin_m = config.obstacle_margin_m;
  r.static_clearance_m = static_clearance_m;
  r.use_octree = config.use_octree;
  r.max_checks = config.max_path_checks;
  return checker.query(r);
}

int evasion_target_index(const ControllerMemory& m, const planning::JointPath& path) {
  if (m.evasion_target.size() == 0) return -1;
  for (int k = 1; k < std::min(4, path.waypoint_count()); ++k) {
    if (path.waypoint(k) == m.evasion_target) return k;
  }
  return -1;
}

std::optional<planning::PathPosition> ControllerContext::arm_position(const ControllerInput& in) const {
  return std::isnan(in.path_s) ? in.path->find_closest_position(q) : in.path->find_position_at(in.path_s);
}

Decision stop(Decision d, Reason reason) {
  d.action = Action::kStop;
  d.reason = reason;
  d.speed_factor = 0.0;
  d.path_speed_scale = 0.0;
  d.path.reset();
  return d;
}

Decision issue(ControllerContext& c, const ControllerInput& in, ControllerMemory& memory, Decision d,
               std::vector<Eigen::VectorXd> waypoints, Reason reason, const ObstacleQuery* join) {
  waypoints = start_from_momentum(c, in, std::move(waypoints), join);
  if (!monitoring_lets_it_start(c, memory, in, waypoints)) return stop(std::move(d), Reason::kSeparation);
  return issue_as_planned(memory, std::move(d), std::move(waypoints), reason);
}

Decision issue_as_planned(ControllerMemory& memory, Decision d, std::vector<Eigen::VectorXd> waypoints, Reason reason) {
  memory.issued = waypoints;
  d.path.emplace(std::move(waypoints));
  d.action = Action::kNewPath;
  d.reason = reason;
  d.speed_factor = 1.0;
  return d;
}

}  // namespace detail

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Controller::Impl {
  Impl(robot::RobotModel r, std::span<const geometry::PlacedShape> statics, ControllerConfig c, StepClock k)
      : context(std::move(r), statics, std::move(c), std::move(k)) {}
  detail::ControllerContext context;
  detail::ControllerMemory memory;
};

Controller::Controller(robot::RobotModel robot, std::span<const geometry::PlacedShape> static_scene,
                       ControllerConfig config, StepClock clock) {
  config.validate("avoidance controller");
  impl_ = std::make_unique<Impl>(std::move(robot), static_scene, std::move(config), std::move(clock));
}

Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

Decision Controller::step(const ControllerInput& input) {
  detail::ControllerContext& c = impl_->context;
  detail::ControllerMemory& m = impl_->memory;
  try {
    const double t0 = c.clock();
    Decision d = detail::decide(c, m, input);
    d.times.total_s = c.elapsed_since(t0);
    // Out of real time the clock only measures: nothing it reads changes the decision.
    if (c.config.real_time && c.config.deadline_s > 0.0 && d.times.total_s > c.config.deadline_s &&
        d.action != Action::kStop) {
      d = detail::stop(std::move(d), Reason::kDeadlineOverrun);
    }
    detail::settle_escalation(m, d);
    d.faults_caught = m.faults_caught;
    return d;
  } catch (const std::exception&) {
    // The last net: nothing on the step's path is meant to throw (its callees return statuses); if something
    // does (e.g. out of memory), the arm stops and the count in the decision says it happened.
    ++m.faults_caught;
    Decision d = detail::stop(Decision{}, Reason::kInvalidState);
    d.faults_caught = m.faults_caught;
    return d;
  }
}

const ControllerConfig& Controller::config() const { return impl_->context.config; }
const robot::RobotModel& Controller::robot() const { return impl_->context.robot; }

}  // namespace veer::avoidance
