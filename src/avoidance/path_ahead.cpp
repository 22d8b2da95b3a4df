// Stages 2 and 3 of a step: the path ahead is checked with the adaptive, tunnelling-free DCD; a predicted
// collision leads to the local goal beyond it on the path and a local re-plan to it, spliced into the path.
#include <algorithm>
#include <utility>
#include <vector>

#include "controller_state.hpp"
#include "veer/assert.hpp"
#include "veer/planning/local_goal.hpp"

namespace veer::avoidance::detail {
namespace {

// The local goal's search settings (from the validated controller settings, so the search cannot throw).
planning::LocalGoalOptions local_goal_options(const ControllerContext& c, const ReplanScope& scope) {
  const ControllerConfig& config = c.config;
  planning::LocalGoalOptions o;
  o.safe_distance_m = c.followable_clearance();
  o.margin_m = scope.goal_margin_m;
  o.resolution = config.local_goal_resolution;
  o.max_samples = 4096;
  return o;
}

}  // namespace

ReplanScope ReplanScope::local(const ControllerConfig& config) {
  return {config.plan_region_rad, config.local_goal_margin_m, 1.0, false};
}

ReplanScope ReplanScope::widened_by(const ControllerConfig& config) {
  const double w = config.escalation.widen;
  // The farther local goal keeps no more than the check distance: the path check looks for clearance up to there.
  const double margin =
      std::min(w * config.local_goal_margin_m,
               std::max(config.local_goal_margin_m, config.check_distance_m - config.safe_distance_m));
  return {w * config.plan_region_rad, margin, w, true};
}

double required_clearance(const ControllerContext& c, double distance) {
  // Inside what speed and separation monitoring lets the arm close in to, any approach stops it: a new path there
  // must not close in (beyond a sub-millimetre slack for the clearance's own noise), or it is one the arm cannot
  // follow and the stop it ends in lasts.
  const double slack = c.config.ssm && distance < c.followable_clearance() ? kHoldSlack : kClearanceSlack;
  return std::clamp(distance - slack, c.config.stop_distance_m, c.path_clearance());
}

collision::PathCheckOptions path_check_options(const ControllerContext& c, const ControllerMemory& m, double required) {
  const ControllerConfig& config = c.config;
  collision::PathCheckOptions options;
  options.required_clearance_m =
      std::max(config.stop_distance_m, required - kCheckHysteresis) + config.obstacle_margin_m;
  options.use_octree = config.use_octree && m.ahead == m.seen && !m.seen->voxels.empty();
  options.max_checks = config.max_path_checks;
  options.record_profile = false;
  return options;
}

Decision replan(ControllerContext& c, ControllerMemory& m, const ControllerInput& in,
                const planning::PathPosition& collision, double required, const ReplanScope& scope, Decision d) {
  const planning::JointPath& path = *in.path;
  const Eigen::VectorXd& q = c.q;
  // Stage 3a: the local goal, the first configuration beyond the collision with the safe distance plus a margin.
  const double t_goal = c.clock();
  const ObstacleQuery around = c.query(m.ahead, required, 0.0);
  const planning::ClearanceFunction clearance = [&around](const Eigen::VectorXd& qq) {
    return around.dynamic_clearance(qq);
  };
  const double arc_per_metre = c.arc_per_metre;
  const planning::SafeStepFunction safe_step = [arc_per_metre](const Eigen::VectorXd&, double metres) {
    return metres * arc_per_metre;
  };
  VEER_ASSERT(path.contains(collision), "the path check reports positions on its path");
  const planning::LocalGoal goal =
      planning::find_local_goal(path, collision, clearance, local_goal_options(c, scope), safe_step);
  d.times.local_goal_s += c.elapsed_since(t_goal);
  if (goal.status != planning::LocalGoalStatus::kFound && goal.status != planning::LocalGoalStatus::kGoal) {
    return stop(std::move(d), Reason::kLocalGoalBlocked);
  }
  if (!scope.widened && m.plan_failed && m.failed_path == in.path->id()) {
    return stop(std::move(d), Reason::kNoLocalPath);
  }

  // Stage 3b: a local path from here to the local goal, every edge proven by the DCD, spliced into the path.
  const double t_plan = c.clock();
  d.replan_attempted = true;
  ReplanProblem& problem = d.replan.emplace();
  problem.start = q;
  problem.local_goal = goal.q;
  // The path's goal as the local goal may be closer than the path clearance (it needs no room to move on): the
  // local path keeps what the goal has.
  problem.clearance_m =
      goal.status == planning::LocalGoalStatus::kGoal ? c.clearance_to_goal(goal.clearance_m, required) : required;
  problem.obstacle_margin_m = c.config.obstacle_margin_m;
  problem.static_clearance_m =
      c.static_requirement(std::min(c.checker.static_clearance(q), c.checker.static_clearance(goal.q)));
  // The region the local path may use: the box of here and the local goal, grown, within the joint limits.
  problem.region.lower = (q.cwiseMin(goal.q).array() - scope.region_rad).matrix().cwiseMax(c.limits.lower);
  problem.region.upper = (q.cwiseMax(goal.q).array() + scope.region_rad).matrix().cwiseMin(c.limits.upper);
  const ObstacleQuery local = c.query(m.ahead, problem.clearance_m, problem.static_clearance_m);
  planning::PlannerOptions options = c.planner;
  options.max_iterations = static_cast<std::size_t>(scope.work * static_cast<double>(options.max_iterations));
  options.time_budget_s *= scope.work;
  planning::LocalPlanner planner(problem.region, options);
  const planning::PlanResult plan = planner.plan(q, goal.q, local, local, c.config.seed);
  const bool spliced = plan.status == planning::PlanStatus::kSolved && plan.path;
  if (spliced) {
    // Finite waypoints of the chain's dimension (the planner samples within the region) and a local goal on the
    // path: the splice cannot fail.
    VEER_ASSERT(plan.path->dimension() == path.dimension() && path.contains(goal.position), "a splice that fits");
    std::vector<Eigen::VectorXd> waypoints = plan.path->waypoints();
    const planning::JointPath rest = path.sub_path(goal.position);
    waypoints.insert(waypoints.end(), rest.waypoints().begin() + 1, rest.waypoints().end());
    waypoints.front() = q;  // exactly the arm's configuration
    d = issue(c, in, m, std::move(d), std::move(waypoints), Reason::kReplanned, &local);
  }
  d.times.replan_s += c.elapsed_since(t_plan);
  if (scope.widened) return spliced ? d : stop(std::move(d), Reason::kNoLocalPath);
  m.plan_failed = !spliced;
  if (!spliced) {
    m.failed_path = in.path->id();
    return stop(std::move(d), Reason::kNoLocalPath);
  }
  return d;
}

Decision check_path_ahead(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance,
                          Decision d) {
  const planning::JointPath& path = *in.path;
  const ControllerConfig& config = c.config;
  const std::optional<planning::PathPosition> position = c.arm_position(in);
  if (!position) return stop(std::move(d), Reason::kInvalidState);
  const planning::PathPosition here = *position;
  // Stage 2: the rest of the path, at the path clearance, or at what the arm has now when it is closer.
  const double required = required_clearance(c, distance);
  const collision::PathCheckOptions options = path_check_options(c, m, required);
  const double t_check = c.clock();
  const collision::PathCheckResult* hit = &c.paths.check(path.waypoints(), here, *m.ahead, options);
  if (hit->status == collision::PathStatus::kCollision) {
    // The path's goal may be closer than the path clearance (the arm stops there: it needs no room to move on);
    // a re-plan to it keeps only what the goal has (replan()), and so may the path that ends there, or the arm
    // would re-plan that path on every step.
    const double goal_clearance = c.query(m.ahead, 0.0, 0.0).dynamic_clearance(path.waypoints().back());
    const double at_goal = c.clearance_to_goal(goal_clearance, required);
    if (goal_clearance >= c.followable_clearance() && at_goal < required) {
      hit = &c.paths.check(path.waypoints(), here, *m.ahead, path_check_options(c, m, at_goal));
    }
  }
  d.times.path_check_s = c.elapsed_since(t_check);
  d.path_checked = true;

  switch (hit->status) {
    case collision::PathStatus::kFree:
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
      return d;
    case collision::PathStatus::kInvalidInput:
      return stop(std::move(d), Reason::kInvalidState);
    case collision::PathStatus::kNoObstacleData:
      return stop(std::move(d), Reason::kUnusableFrame);
    case collision::PathStatus::kCollision:
    case collision::PathStatus::kCheckLimit:
      break;  // a collision, or a check that could not prove the path: both are a collision ahead
  }
  const double s_here = path.arc_length(here);
  d.predicted =
      PredictedCollision{hit->collision, s_here + hit->collision_s, hit->collision_s, hit->link, hit->obstacle};
  return replan(c, m, in, hit->collision, required, ReplanScope::local(config), std::move(d));
}

}  // namespace veer::avoidance::detail
