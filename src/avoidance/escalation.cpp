// Escalation past a dead end. When the local re-plan fails while every obstacle is still, or the arm has been
// stopped by an obstacle for ControllerConfig::escalation.after_s, the controller tries, one stage after the other:
// the local re-plan in a widened region to a farther local goal; a global re-plan from the arm to the goal, in a
// worker thread (the steps go on monitoring and holding the stop meanwhile); a retreat to more clearance, after
// which the arm tries again. A goal that is itself blocked stays stopped. Every new path passes the path check of
// the newest frame at the path clearance before it is issued.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "controller_state.hpp"

namespace veer::avoidance::detail {
namespace {

// A global re-plan's start may lie this far (rad, every joint) from the arm at take-up: it was made for the arm at
// rest where it stopped (the path starts exactly at the arm all the same).
constexpr double kStartTolerance = 0.01;
// A retreat's target must have this much more clearance (m) than the arm has.
constexpr double kRetreatGain = 0.02;
// Retreats in a row without a new way found; then the arm holds (and widens and re-plans again).
constexpr int kMaxRetreats = 3;
// Random shortcut attempts on a global re-plan.
constexpr int kGlobalShortcuts = 256;

bool stopped_by_obstacle(const Decision& d) {
  return d.action == Action::kStop && (d.reason == Reason::kNoLocalPath || d.reason == Reason::kLocalGoalBlocked ||
                                       d.reason == Reason::kTooClose || d.reason == Reason::kSeparation);
}

// The goal cannot be reached with the clearance monitoring lets the arm keep: waiting is right.
bool goal_blocked(ControllerContext& c, const ControllerMemory& m, const Eigen::VectorXd& goal) {
  return !(c.query(m.ahead, 0.0, 0.0).dynamic_clearance(goal) >= c.followable_clearance());
}

// Steps from a global re-plan's request to its take-up when the run is reproducible.
std::uint64_t take_up_steps(const ControllerConfig& config) {
  return static_cast<std::uint64_t>(
      std::max(1.0, std::ceil(config.escalation.global_budget_s / config.control_period_s - 1e-9)));
}

// `waypoints` (starting at the arm) keep `required` from the newest frame: the path check the next step makes.
bool path_free(ControllerContext& c, const ControllerMemory& m, const std::vector<Eigen::VectorXd>& waypoints,
               double required) {
  const collision::PathCheckResult& r =
      c.paths.check(waypoints, planning::PathPosition{0, 0.0}, *m.ahead, path_check_options(c, m, required));
  return r.status == collision::PathStatus::kFree;
}

// Stage 2: a global re-plan from the arm to the goal against a copy of the obstacles, in a worker.
void request_global(ControllerContext& c, ControllerMemory& m, const Eigen::VectorXd& goal, double required) {
  EscalationMemory& e = m.escalation;
  const ControllerConfig& config = c.config;
  GlobalReplanRequest r;
  r.start = c.q;
  r.goal = goal;
  // The goal may have less than the path clearance, though no less than monitoring lets the arm keep (goal_blocked).
  r.clearance_m = c.clearance_to_goal(c.query(m.ahead, 0.0, 0.0).dynamic_clearance(goal), required);
  r.obstacle_margin_m = config.obstacle_margin_m;
  r.static_clearance_m =
      c.static_requirement(std::min(c.checker.static_clearance(r.start), c.checker.static_clearance(r.goal)));
  r.use_octree = config.use_octree;
  r.max_checks = config.max_path_checks;
  r.seed = config.seed + e.global_plans++;
  planning::PlannerOptions o;
  o.planner = config.planner;
  o.max_iterations = static_cast<std::size_t>(config.escalation.global_iterations);
  o.time_budget_s = config.escalation.global_budget_s;
  o.wall_clock_budget = config.real_time;
  o.shortcut_attempts = kGlobalShortcuts;
  e.job = std::make_unique<GlobalReplan>(c.description, c.static_set, *m.ahead, c.limits, o, std::move(r));
  e.job_step = e.steps;
}

// Stage 3: back along the path or one joint at a time, to the configuration with the most clearance from where the
// obstacles may be, by a straight motion on which the clearance only grows; then on along the path, re-planned
// from there.
Decision retreat(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d) {
  EscalationMemory& e = m.escalation;
  if (e.retreats >= kMaxRetreats) return d;
  const std::optional<planning::PathPosition> position = c.arm_position(in);
  if (!position) return d;
  const planning::JointPath& path = *in.path;
  const Eigen::VectorXd& q = c.q;
  const double reach = c.config.escalation.retreat_rad;
  const double s_here = path.arc_length(*position);
  std::vector<Eigen::VectorXd> candidates;
  for (double f : {1.0, 2.0 / 3.0, 1.0 / 3.0}) {
    if (s_here - f * reach > 0.0) candidates.push_back(path.at(s_here - f * reach));
  }
  for (int j = 0; j < q.size(); ++j) {
    for (double delta : {reach, -reach, 0.5 * reach, -0.5 * reach}) {
      Eigen::VectorXd candidate = q;
      candidate[j] += delta;
      const std::span<const double> values(candidate.data(), static_cast<std::size_t>(candidate.size()));
      if (c.robot.chain.within_limits(values)) candidates.push_back(std::move(candidate));
    }
  }
  const ObstacleQuery where_they_are = c.query(m.seen, 0.0, 0.0);
  const ObstacleQuery where_they_may_be = c.query(m.ahead, 0.0, 0.0);
  const double static_required = c.static_requirement(c.checker.static_clearance(q));
  int best = -1;
  double best_clearance = distance + kRetreatGain;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    candidates[i] = up_to_clearance_peak(where_they_are, q, candidates[i]);
    if (c.checker.static_clearance(candidates[i]) < static_required) continue;
    const double clearance = where_they_may_be.dynamic_clearance(candidates[i]);
    if (clearance > best_clearance) {
      best_clearance = clearance;
      best = static_cast<int>(i);
    }
  }
  if (best < 0) return d;
  const Eigen::VectorXd target = candidates[static_cast<std::size_t>(best)];
  // Never closer than now to where the obstacles are, and off the static scene, all the way.
  if (!c.query(m.seen, distance - kClearanceSlack, static_required).is_motion_valid(q, target)) return d;
  // The retreat ends at its target; from there, at rest, a global re-plan takes the arm on (after_retreat()).
  e.retreat_goal = path.waypoint(path.waypoint_count() - 1);
  e.retreat_target = target;
  std::vector<Eigen::VectorXd> waypoints = {q, target};
  ++e.retreats;
  d = issue(c, in, m, std::move(d), std::move(waypoints), Reason::kReplanned, nullptr);
  d.escalated = true;
  return d;
}

// What taking up a global re-plan gave.
enum class TakeUp { kNotDue, kIssued, kNoWay, kStale };

// A global re-plan under way: taken up when due (a fixed number of steps after the request out of real time, as
// soon as it is ready in real time), checked against the newest frame and issued into `d`. Stale when the arm is no
// longer where it started.
TakeUp take_up(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision& d) {
  EscalationMemory& e = m.escalation;
  const bool due = c.config.real_time ? e.job->ready() : e.steps - e.job_step >= take_up_steps(c.config);
  if (!due) return TakeUp::kNotDue;
  const std::unique_ptr<GlobalReplan> job = std::move(e.job);  // taken once, even if the worker threw
  const Eigen::VectorXd start = job->request().start;
  const planning::PlanResult plan = job->take();
  if ((c.q - start).cwiseAbs().maxCoeff() > kStartTolerance) return TakeUp::kStale;
  if (plan.status != planning::PlanStatus::kSolved || !plan.path) return TakeUp::kNoWay;
  std::vector<Eigen::VectorXd> waypoints = plan.path->waypoints();
  waypoints.front() = c.q;
  if (!path_free(c, m, waypoints, required_clearance(c, distance))) return TakeUp::kNoWay;
  d = issue(c, in, m, std::move(d), std::move(waypoints), Reason::kReplanned, nullptr);
  if (d.action != Action::kNewPath) return TakeUp::kNoWay;  // one monitoring would stop the arm on
  e.retreats = 0;
  return TakeUp::kIssued;
}

}  // namespace

Decision escalate(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d) {
  EscalationMemory& e = m.escalation;
  const EscalationConfig& config = c.config.escalation;
  if (!config.enabled || !stopped_by_obstacle(d)) return d;
  if (std::isnan(e.stopped_since_s)) e.stopped_since_s = in.t_s;
  if (e.job) {
    const TakeUp taken = take_up(c, m, in, distance, d);
    if (taken == TakeUp::kNotDue || taken == TakeUp::kIssued) return d;
    if (taken == TakeUp::kNoWay) {
      // The global re-plan found no way: retreat, and the next round of stages after `after`.
      e.next_attempt_s = in.t_s + config.after_s;
      return retreat(c, m, in, distance, std::move(d));
    }
  }
  // One round of stages per frame at most, one per `after` after a round that found no way.
  if (e.tried_frame == m.seen_frame || in.t_s < e.next_attempt_s) return d;
  const bool still = !(m.obstacle_speed > c.config.min_tracked_speed_mps);
  const bool failed = d.reason == Reason::kNoLocalPath || d.reason == Reason::kLocalGoalBlocked;
  if (!((failed && still) || in.t_s - e.stopped_since_s >= config.after_s)) return d;
  const Eigen::VectorXd& goal = in.path->waypoint(in.path->waypoint_count() - 1);
  if (goal_blocked(c, m, goal)) return d;
  e.tried_frame = m.seen_frame;
  const double required = required_clearance(c, distance);
  d.escalated = true;
  // Stage 1: the local re-plan again, in a wider region to a farther local goal.
  if (d.predicted) {
    Decision wide = replan(c, m, in, d.predicted->position, required, ReplanScope::widened_by(c.config), d);
    if (wide.action == Action::kNewPath) {
      e.retreats = 0;
      return wide;
    }
    d = std::move(wide);
  }
  // Stage 2, taken up on a later step.
  // Stage 2 only from rest: the plan starts where the arm stands when it is taken up.
  if (at_rest(in)) request_global(c, m, goal, required);
  return d;
}

Decision after_retreat(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance,
                       Decision d) {
  EscalationMemory& e = m.escalation;
  const planning::JointPath& path = *in.path;
  if (d.action != Action::kFollow || e.retreat_goal.size() != c.q.size() ||
      path.waypoint(path.waypoint_count() - 1) != e.retreat_target)
    return d;
  if ((c.q - e.retreat_target).cwiseAbs().maxCoeff() > kStartTolerance || !at_rest(in)) return d;
  // At rest at the retreat's end: hold, and re-plan globally to the goal from here.
  d = stop(std::move(d), Reason::kNoLocalPath);
  if (e.job) {
    const TakeUp taken = take_up(c, m, in, distance, d);
    if (taken == TakeUp::kIssued) e.retreat_goal.resize(0);
    if (taken != TakeUp::kNoWay) return d;
    e.next_attempt_s = in.t_s + c.config.escalation.after_s;
  }
  if (in.t_s < e.next_attempt_s || goal_blocked(c, m, e.retreat_goal)) return d;
  d.escalated = true;
  request_global(c, m, e.retreat_goal, required_clearance(c, distance));
  return d;
}

void settle_escalation(ControllerMemory& m, const Decision& d) {
  EscalationMemory& e = m.escalation;
  ++e.steps;
  if (d.action == Action::kStop) return;
  e.stopped_since_s = std::numeric_limits<double>::quiet_NaN();
  e.next_attempt_s = -std::numeric_limits<double>::infinity();
  // A global re-plan under way is kept: taken up at the next dead end, it is dropped if the arm has moved.
}

}  // namespace veer::avoidance::detail
