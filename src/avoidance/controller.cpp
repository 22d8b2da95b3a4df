#include "veer/avoidance/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "veer/assert.hpp"
#include "veer/avoidance/joint_bounds.hpp"
#include "veer/avoidance/obstacle_checker.hpp"
#include "veer/avoidance/obstacle_motion.hpp"
#include "veer/avoidance/static_obstacles.hpp"
#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/path_checker.hpp"
#include "veer/error.hpp"
#include "veer/planning/local_goal.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/motion_bound.hpp"

namespace veer::avoidance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The path ahead must keep at least the clearance the arm has now minus this slack (m), so that the check
// does not flag the arm's own configuration when it is already inside the safe distance.
constexpr double kClearanceSlack = 0.005;
// A path is abandoned only when it comes this much (m) closer than a re-plan must keep: hysteresis, so that a
// fresh local path that runs along its required clearance is not re-planned on the next frame's noise.
constexpr double kCheckHysteresis = 0.01;
// A step aside that cannot reach the safe distance must at least gain this much clearance (m).
constexpr double kEvasionGain = 0.03;
// A motion that starts (or ends) closer to the static scene than static_clearance must keep only this much
// (m) less than its ends have, so that an arm already near a table can still move away from it.
constexpr double kStaticSlack = 1e-3;

planning::PlannerOptions planner_options(const ControllerConfig& c) {
  planning::PlannerOptions o;
  o.planner = c.planner;
  o.time_budget_s = c.plan_budget_s;
  o.max_iterations = static_cast<std::size_t>(c.plan_max_iterations);
  o.shortcut_attempts = c.shortcut_attempts;
  return o;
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

planning::PathPosition to_planning(const collision::PathPosition& p) { return {p.segment, p.t}; }
collision::PathPosition to_collision(const planning::PathPosition& p) { return {p.segment, p.t}; }

}  // namespace

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Controller::Impl {
  Impl(robot::RobotModel r, std::span<const geometry::PlacedShape> statics, ControllerConfig c, StepClock k)
      : robot(std::move(r)),
        config(std::move(c)),
        clock(std::move(k)),
        monitor(robot.chain, robot.collision),
        paths(robot.chain, robot.collision),
        checker(robot.chain, robot.collision, static_obstacle_set(statics)),
        limits(joint_bounds(robot.chain, "avoidance controller")),
        arc_per_metre(metres_to_arc_length(paths.motion_bound())),
        q(robot.chain.dof()) {
    if (!clock) throw InputError("avoidance controller: no clock given");
  }

  Decision step(const ControllerInput& in);
  void measure_closest(Decision& d);
  void check_and_avoid(const ControllerInput& in, double distance, Decision& d);
  void replan(const ControllerInput& in, const collision::PathCheckResult& hit, double required, Decision& d);
  bool evade(const ControllerInput& in, double distance, Decision& d);
  void rejoin(const ControllerInput& in, double distance, Decision& d);
  [[nodiscard]] bool on_issued_path(const planning::JointPath& path) const;
  void issue(Decision& d, std::vector<Eigen::VectorXd> waypoints, Reason reason);
  [[nodiscard]] double elapsed_since(double t0) const { return clock() - t0; }
  // The arm's position on the path being executed (by arc length when given, else the closest point);
  // none when the path cannot place it.
  [[nodiscard]] std::optional<planning::PathPosition> arm_position(const ControllerInput& in) const;
  // Clearance from the static scene that motions must keep when the nearest of their ends has `nearest_end`.
  [[nodiscard]] double static_requirement(double nearest_end) const {
    return std::max(0.0, std::min(config.static_clearance_m, nearest_end - kStaticSlack));
  }

  robot::RobotModel robot;
  ControllerConfig config;
  StepClock clock;
  collision::DistanceMonitor monitor;
  collision::PathChecker paths;
  ObstacleChecker checker;
  planning::JointBounds limits;
  double arc_per_metre;
  Eigen::VectorXd q;
  const perception::ObstacleSet* seen{nullptr};  // the newest set, which the monitor measures
  ObstacleTracker tracker;
  perception::ObstacleSet swept;                  // `seen` swept along the obstacles' motion
  const perception::ObstacleSet* ahead{nullptr};  // what the path ahead is checked against: seen or swept
  double obstacle_speed{0.0};                     // fastest tracked obstacle of the newest frame, m/s
  bool stopped_close{false};                      // latched by kTooClose until the resume distance
  Eigen::VectorXd evasion_target;                 // where the last step aside goes (empty: none)
  double evasion_clearance{0.0};                  // its clearance from where the obstacles may be, when chosen
  std::vector<Eigen::VectorXd> issued;            // waypoints of the last path this controller issued
  // A failed re-plan is not retried until a new frame arrives or the arm is on another path.
  bool plan_failed{false};
  const planning::JointPath* failed_path{nullptr};
  std::size_t faults_caught{0};  // times the step's last-resort catch fired
};

namespace {

// Turns `d` into a protective stop for `reason` (in place: what it measured stays).
Decision& stop(Decision& d, Reason reason) {
  d.action = Action::kStop;
  d.reason = reason;
  d.speed_factor = 0.0;
  d.path_speed_scale = 0.0;
  d.path.reset();
  return d;
}

}  // namespace

Decision Controller::Impl::step(const ControllerInput& in) {
  const double t0 = clock();
  Decision d;
  const int dof = robot.chain.dof();
  const auto finish = [&](Decision& out) -> Decision {
    out.times.total_s = elapsed_since(t0);
    if (config.deadline_s > 0.0 && out.times.total_s > config.deadline_s && out.action != Action::kStop) {
      stop(out, Reason::kDeadlineOverrun);
    }
    return std::move(out);
  };

  const bool state_ok = static_cast<int>(in.q.size()) == dof && static_cast<int>(in.qdot.size()) == dof &&
                        std::all_of(in.q.begin(), in.q.end(), [](double v) { return std::isfinite(v); }) &&
                        std::all_of(in.qdot.begin(), in.qdot.end(), [](double v) { return std::isfinite(v); }) &&
                        std::isfinite(in.t_s) && in.path != nullptr && in.path->dimension() == dof;
  if (!state_ok) return finish(stop(d, Reason::kInvalidState));
  for (int j = 0; j < dof; ++j) q[j] = in.q[static_cast<std::size_t>(j)];

  if (in.obstacles == nullptr) {
    seen = nullptr;
    monitor.clear_obstacles();
    checker.set_obstacles(nullptr);
    return finish(stop(d, Reason::kNoObstacleData));
  }
  const perception::FrameStatus status = in.obstacles->status;
  const bool usable = status == perception::FrameStatus::kOk || status == perception::FrameStatus::kHullFallback;
  if (in.new_frame || in.obstacles != seen) {
    seen = in.obstacles;
    monitor.set_obstacles(*seen);
    plan_failed = false;
    ahead = seen;
    obstacle_speed = 0.0;
    if (usable) {
      const auto velocities = tracker.update(*seen);
      obstacle_speed = tracker.max_speed();
      if (config.prediction_horizon_s > 0.0 && obstacle_speed > config.min_tracked_speed_mps) {
        sweep_obstacles(*seen, velocities, config.prediction_horizon_s, config.min_tracked_speed_mps, swept);
        ahead = &swept;
      }
    }
    checker.set_obstacles(ahead);
  }
  if (!usable) return finish(stop(d, Reason::kUnusableFrame));
  if (!(in.t_s - seen->timestamp_s <= config.stale_timeout_s)) return finish(stop(d, Reason::kStaleData));

  // Stage 1: the closest distance, every step (the arm moves between frames).
  const double t_monitor = clock();
  collision::MeasureRequest request;
  request.obstacle_margin_m = config.obstacle_margin_m;
  const collision::MonitorResult& m = monitor.measure(in.q, request);
  d.times.monitor_s = elapsed_since(t_monitor);
  if (m.status == collision::MonitorStatus::kInvalidInput) return finish(stop(d, Reason::kInvalidState));
  if (m.status != collision::MonitorStatus::kOk && m.status != collision::MonitorStatus::kNoObstacles) {
    return finish(stop(d, Reason::kUnusableFrame));
  }
  const double distance = m.distance;
  if (m.status == collision::MonitorStatus::kOk) {
    d.closest = ClosestPair{m.distance, m.shape, m.link, m.obstacle, m.p_WA, m.p_WB};
  }

  if (distance < config.stop_distance_m) stopped_close = true;
  if (stopped_close && distance < config.resume_distance_m) {
    if (!evade(in, distance, d)) stop(d, Reason::kTooClose);
    return finish(d);
  }
  stopped_close = false;

  // Moving obstacles are looked at earlier: as far as the fastest of them gets within the prediction horizon.
  const double check_distance = config.check_distance_m + obstacle_speed * config.prediction_horizon_s;
  if (!(distance < check_distance)) {
    d.action = Action::kFollow;
    d.reason = Reason::kClear;
    d.speed_factor = 1.0;
    rejoin(in, distance, d);
    return finish(d);
  }
  check_and_avoid(in, distance, d);
  if (d.action == Action::kFollow) rejoin(in, distance, d);
  if (d.action == Action::kStop && (d.reason == Reason::kLocalGoalBlocked || d.reason == Reason::kNoLocalPath)) {
    (void)evade(in, distance, d);
  }
  return finish(d);
}

// On a path this controller made (a local re-plan or a step aside), once the way is free: go straight to the
// farthest later waypoint (of the last few) that a proven-free motion reaches, instead of every detour the
// path still has. Tried once per frame; the global path itself is never shortcut (its waypoints are the user's).
void Controller::Impl::rejoin(const ControllerInput& in, double distance, Decision& d) {
  const planning::JointPath& path = *in.path;
  if (!in.new_frame || std::isnan(in.path_s) || !on_issued_path(path)) return;
  const std::optional<planning::PathPosition> here = arm_position(in);
  if (!here) return;
  const int next = here->segment + 1;  // the waypoint the arm is heading to
  if (path.waypoint_count() - next < 2) return;
  const double t_rejoin = clock();
  checker.set_requirements(std::clamp(distance - kClearanceSlack, config.stop_distance_m, config.safe_distance_m),
                           config.obstacle_margin_m, static_requirement(checker.static_clearance(q)));
  checker.set_use_octree(config.use_octree && ahead == seen);
  int target = -1;
  for (int k = path.waypoint_count() - 1; k > next && k >= path.waypoint_count() - 3; --k) {
    if (checker.is_motion_valid(q, path.waypoint(k))) {
      target = k;
      break;
    }
  }
  d.times.replan_s += elapsed_since(t_rejoin);
  if (target < 0) return;
  std::vector<Eigen::VectorXd> waypoints = {q};
  waypoints.insert(waypoints.end(), path.waypoints().begin() + target, path.waypoints().end());
  issue(d, std::move(waypoints), Reason::kReplanned);
  evasion_target.resize(0);
}

bool Controller::Impl::on_issued_path(const planning::JointPath& path) const {
  if (path.waypoint_count() != static_cast<int>(issued.size()) || issued.size() < 2) return false;
  for (int i = 1; i < path.waypoint_count(); ++i) {
    if (path.waypoint(i) != issued[static_cast<std::size_t>(i)]) return false;
  }
  return true;
}

void Controller::Impl::issue(Decision& d, std::vector<Eigen::VectorXd> waypoints, Reason reason) {
  issued = waypoints;
  d.path.emplace(std::move(waypoints));
  d.action = Action::kNewPath;
  d.reason = reason;
  d.speed_factor = 1.0;
}

// Stopping is safe only where no obstacle is coming. When the arm's own configuration is within the safe
// distance of where the obstacles may be (the swept volumes of moving ones, the hulls of still ones), it steps
// aside: to the candidate nearby configuration (each joint moved by +-0.25 or +-0.5 rad, or back along the
// path) with the most clearance from where the obstacles may be, at least the safe distance, reached by a
// straight motion proven to keep the clearance the arm has now (less the slack) from the obstacles where they
// are and the static clearance; then back to here and on along the path, re-checked every step.
bool Controller::Impl::evade(const ControllerInput& in, double distance, Decision& d) {
  if (!config.evade) return false;
  const planning::JointPath& executed = *in.path;
  // On the way to a step aside already: keep going while the motion there stays clear (re-deciding every frame
  // would restart the arm from rest each time and get it nowhere).
  if (evasion_target.size() == q.size() && executed.waypoint_count() >= 2 && executed.waypoint(1) == evasion_target &&
      (std::isnan(in.path_s) || in.path_s < executed.arc_length_at_waypoint(1))) {
    // The target must still be clear of where the obstacles may be, and the way there of where they are.
    checker.set_requirements(0.0, config.obstacle_margin_m, 0.0);
    bool clear = checker.dynamic_clearance(evasion_target) >= evasion_clearance - kEvasionGain;
    checker.set_obstacles(seen);
    checker.set_requirements(distance - kClearanceSlack, config.obstacle_margin_m, 0.0);
    clear = clear && checker.is_motion_valid(q, evasion_target);
    checker.set_obstacles(ahead);
    if (clear) {
      d.action = Action::kFollow;
      d.reason = Reason::kEvading;
      d.speed_factor = 1.0;
      d.path.reset();
      return true;
    }
  }
  if (!in.new_frame) return false;
  const double threat = checker.dynamic_clearance(q);
  if (!(threat < config.safe_distance_m)) return false;
  const planning::JointPath& path = *in.path;
  const std::optional<planning::PathPosition> position = arm_position(in);
  if (!position) return false;
  const planning::PathPosition here = *position;
  const double t_evade = clock();
  const double s_here = path.arc_length(here);
  std::vector<Eigen::VectorXd> candidates;
  for (double ds : {-0.15, -0.3, -0.5, 0.15, 0.3, 0.5}) {
    if (s_here + ds > 0.0 && s_here + ds < path.length()) candidates.push_back(path.at(s_here + ds));
  }
  for (int j = 0; j < q.size(); ++j) {
    for (double delta : {0.25, -0.25, 0.5, -0.5, 0.8, -0.8}) {
      Eigen::VectorXd c = q;
      c[j] += delta;
      if (robot.chain.within_limits(std::span<const double>(c.data(), static_cast<std::size_t>(c.size())))) {
        candidates.push_back(std::move(c));
      }
    }
  }
  checker.set_requirements(0.0, config.obstacle_margin_m, 0.0);
  std::vector<std::pair<double, int>> ranked;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    // The safe distance if it can be had; otherwise as far as possible from where the obstacles may be, on the
    // way there as well as at the end (a target beyond the obstacle's path is no way out).
    double c = checker.dynamic_clearance(candidates[i]);
    for (double f : {1.0 / 3.0, 2.0 / 3.0}) c = std::min(c, checker.dynamic_clearance(q + f * (candidates[i] - q)));
    if (c >= std::min(config.safe_distance_m, threat + kEvasionGain)) ranked.emplace_back(-c, static_cast<int>(i));
  }
  std::sort(ranked.begin(), ranked.end());
  // The motion itself is checked against the obstacles where they are now.
  checker.set_obstacles(seen);
  checker.set_requirements(distance - kClearanceSlack, config.obstacle_margin_m,
                           static_requirement(checker.static_clearance(q)));
  checker.set_use_octree(config.use_octree);
  int chosen = -1;
  double chosen_clearance = 0.0;
  for (const auto& [negative_clearance, i] : ranked) {
    if (checker.static_clearance(candidates[static_cast<std::size_t>(i)]) < 0.0) continue;
    if (checker.is_motion_valid(q, candidates[static_cast<std::size_t>(i)])) {
      chosen = i;
      chosen_clearance = -negative_clearance;
      break;
    }
  }
  checker.set_obstacles(ahead);
  d.times.replan_s += elapsed_since(t_evade);
  if (chosen < 0) return false;
  std::vector<Eigen::VectorXd> waypoints = {q, candidates[static_cast<std::size_t>(chosen)], q};
  const planning::JointPath rest = path.sub_path(here);
  waypoints.insert(waypoints.end(), rest.waypoints().begin() + 1, rest.waypoints().end());
  evasion_target = candidates[static_cast<std::size_t>(chosen)];
  evasion_clearance = std::min(config.safe_distance_m, chosen_clearance);
  issue(d, std::move(waypoints), Reason::kEvading);
  d.path_speed_scale = config.evade_speed_scale;
  return true;
}

std::optional<planning::PathPosition> Controller::Impl::arm_position(const ControllerInput& in) const {
  return std::isnan(in.path_s) ? in.path->find_closest_position(q) : in.path->find_position_at(in.path_s);
}

void Controller::Impl::check_and_avoid(const ControllerInput& in, double distance, Decision& d) {
  const planning::JointPath& path = *in.path;
  const std::optional<planning::PathPosition> position = arm_position(in);
  if (!position) {
    stop(d, Reason::kInvalidState);
    return;
  }
  const planning::PathPosition here = *position;
  // Stage 2: the rest of the path, at the safe distance, or at what the arm has now when it is closer.
  const double required = std::clamp(distance - kClearanceSlack, config.stop_distance_m, config.safe_distance_m);
  collision::PathCheckOptions options;
  options.required_clearance_m =
      std::max(config.stop_distance_m, required - kCheckHysteresis) + config.obstacle_margin_m;
  options.use_octree = config.use_octree && ahead == seen && !seen->voxels.empty();
  options.max_checks = config.max_path_checks;
  options.record_profile = false;
  const double t_check = clock();
  const collision::PathCheckResult& hit = paths.check(path.waypoints(), to_collision(here), *ahead, options);
  d.times.path_check_s = elapsed_since(t_check);
  d.path_checked = true;

  if (hit.status == collision::PathStatus::kFree) {
    if (distance < config.safe_distance_m) {
      const double f = (distance - config.stop_distance_m) / (config.safe_distance_m - config.stop_distance_m);
      d.action = Action::kScaleSpeed;
      d.reason = Reason::kApproaching;
      d.speed_factor =
          std::clamp(config.min_speed_factor + (1.0 - config.min_speed_factor) * f, config.min_speed_factor, 1.0);
    } else {
      d.action = Action::kFollow;
      d.reason = Reason::kPathFree;
      d.speed_factor = 1.0;
    }
    return;
  }
  if (hit.status == collision::PathStatus::kInvalidInput) {
    stop(d, Reason::kInvalidState);
    return;
  }
  if (hit.status == collision::PathStatus::kNoObstacleData) {
    stop(d, Reason::kUnusableFrame);
    return;
  }
  // A collision, or a check that could not prove the path: both are treated as a collision ahead.
  const double s_here = path.arc_length(here);
  d.predicted =
      PredictedCollision{to_planning(hit.collision), s_here + hit.collision_s, hit.collision_s, hit.link, hit.obstacle};
  replan(in, hit, required, d);
}

void Controller::Impl::replan(const ControllerInput& in, const collision::PathCheckResult& hit, double required,
                              Decision& d) {
  const planning::JointPath& path = *in.path;
  // Stage 3a: the local goal, the first configuration beyond the collision with the safe distance plus a margin.
  const double t_goal = clock();
  planning::LocalGoalOptions goal_options;
  goal_options.safe_distance_m = config.safe_distance_m;
  goal_options.margin_m = config.local_goal_margin_m;
  goal_options.resolution = config.local_goal_resolution;
  goal_options.max_samples = 4096;
  checker.set_requirements(required, config.obstacle_margin_m, 0.0);
  const planning::ClearanceFunction clearance = [this](const Eigen::VectorXd& qq) {
    return checker.dynamic_clearance(qq);
  };
  const double arc_per_metre_ = arc_per_metre;
  const planning::SafeStepFunction safe_step = [arc_per_metre_](const Eigen::VectorXd&, double metres) {
    return metres * arc_per_metre_;
  };
  // The options come from the validated settings and the position from a check of this path: neither can make
  // the search throw.
  VEER_ASSERT(path.contains(to_planning(hit.collision)), "the path check reports positions on its path");
  const planning::LocalGoal goal =
      planning::find_local_goal(path, to_planning(hit.collision), clearance, goal_options, safe_step);
  d.times.local_goal_s = elapsed_since(t_goal);
  if (goal.status != planning::LocalGoalStatus::kFound && goal.status != planning::LocalGoalStatus::kGoal) {
    stop(d, Reason::kLocalGoalBlocked);
    return;
  }
  if (plan_failed && failed_path == in.path) {
    stop(d, Reason::kNoLocalPath);
    return;
  }

  // Stage 3b: a local path from here to the local goal, every edge proven by the DCD, spliced into the path.
  const double t_plan = clock();
  d.replan_attempted = true;
  ReplanProblem& problem = d.replan.emplace();
  problem.start = q;
  problem.local_goal = goal.q;
  problem.clearance_m = required;
  problem.obstacle_margin_m = config.obstacle_margin_m;
  problem.static_clearance_m =
      static_requirement(std::min(checker.static_clearance(q), checker.static_clearance(goal.q)));
  // The region the local path may use: the box of here and the local goal, grown, within the joint limits.
  problem.region.lower = (q.cwiseMin(goal.q).array() - config.plan_region_rad).matrix().cwiseMax(limits.lower);
  problem.region.upper = (q.cwiseMax(goal.q).array() + config.plan_region_rad).matrix().cwiseMin(limits.upper);
  checker.set_requirements(problem.clearance_m, problem.obstacle_margin_m, problem.static_clearance_m);
  checker.set_use_octree(config.use_octree && ahead == seen);
  checker.set_max_checks(config.max_path_checks);
  planning::LocalPlanner planner(problem.region, planner_options(config));
  const planning::PlanResult plan = planner.plan(q, goal.q, checker, checker, config.seed);
  const bool spliced = plan.status == planning::PlanStatus::kSolved && plan.path;
  if (spliced) {
    // Finite waypoints of the chain's dimension (the planner samples within the region) and a local goal on the
    // path: the splice cannot fail.
    VEER_ASSERT(plan.path->dimension() == path.dimension() && path.contains(goal.position), "a splice that fits");
    std::vector<Eigen::VectorXd> waypoints = plan.path->waypoints();
    const planning::JointPath rest = path.sub_path(goal.position);
    waypoints.insert(waypoints.end(), rest.waypoints().begin() + 1, rest.waypoints().end());
    waypoints.front() = q;  // exactly the arm's configuration
    issue(d, std::move(waypoints), Reason::kReplanned);
  }
  d.times.replan_s = elapsed_since(t_plan);
  if (!spliced) {
    plan_failed = true;
    failed_path = in.path;
    stop(d, Reason::kNoLocalPath);
    return;
  }
  plan_failed = false;
}

Controller::Controller(robot::RobotModel robot, std::span<const geometry::PlacedShape> static_scene,
                       ControllerConfig config, StepClock clock) {
  config.validate("avoidance controller");
  impl_ = std::make_unique<Impl>(std::move(robot), static_scene, std::move(config), std::move(clock));
}

Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

Decision Controller::step(const ControllerInput& input) {
  try {
    Decision d = impl_->step(input);
    d.faults_caught = impl_->faults_caught;
    return d;
  } catch (const std::exception&) {
    // The last net: nothing on the step's path is meant to throw (its callees return statuses); if something
    // does (e.g. out of memory), the arm stops and the count in the decision says it happened.
    ++impl_->faults_caught;
    Decision d;
    d.faults_caught = impl_->faults_caught;
    return stop(d, Reason::kInvalidState);
  }
}

const ControllerConfig& Controller::config() const { return impl_->config; }
const robot::RobotModel& Controller::robot() const { return impl_->robot; }

const char* to_string(Action action) {
  switch (action) {
    case Action::kFollow:
      return "follow";
    case Action::kNewPath:
      return "new_path";
    case Action::kScaleSpeed:
      return "scale_speed";
    case Action::kStop:
      return "stop";
  }
  return "stop";
}

const char* to_string(Reason reason) {
  switch (reason) {
    case Reason::kClear:
      return "clear";
    case Reason::kPathFree:
      return "path_free";
    case Reason::kApproaching:
      return "approaching";
    case Reason::kReplanned:
      return "replanned";
    case Reason::kEvading:
      return "evading";
    case Reason::kTooClose:
      return "too_close";
    case Reason::kNoObstacleData:
      return "no_obstacle_data";
    case Reason::kUnusableFrame:
      return "unusable_frame";
    case Reason::kStaleData:
      return "stale_data";
    case Reason::kInvalidState:
      return "invalid_state";
    case Reason::kLocalGoalBlocked:
      return "local_goal_blocked";
    case Reason::kNoLocalPath:
      return "no_local_path";
    case Reason::kDeadlineOverrun:
      return "deadline_overrun";
  }
  return "invalid_state";
}

}  // namespace veer::avoidance
