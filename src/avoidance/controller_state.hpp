// The controller's parts, shared by its stage files: what it is made of (ControllerContext) and what it
// remembers between steps (ControllerMemory), plus the stage functions each step runs.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "global_replan.hpp"
#include "veer/avoidance/controller.hpp"
#include "veer/avoidance/evasion.hpp"
#include "veer/avoidance/obstacle_checker.hpp"
#include "veer/avoidance/obstacle_motion.hpp"
#include "veer/avoidance/separation.hpp"
#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/path_checker.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/planning/time_parameterization.hpp"
#include "veer/robot/robot_description.hpp"

namespace veer::avoidance::detail {

// The path ahead must keep at least the clearance the arm has now minus this slack (m), so that the check
// does not flag the arm's own configuration when it is already inside the safe distance.
constexpr double kClearanceSlack = 0.005;
// The same slack (m) where speed and separation monitoring allows no approach at all.
constexpr double kHoldSlack = 0.0005;
// A path is abandoned only when it comes this much (m) closer than a re-plan must keep: hysteresis, so that a
// fresh local path that runs along its required clearance is not re-planned on the next frame's noise.
constexpr double kCheckHysteresis = 0.01;
// A motion that starts (or ends) closer to the static scene than static_clearance must keep only this much
// (m) less than its ends have, so that an arm already near a table can still move away from it.
constexpr double kStaticSlack = 1e-3;
// How much farther (m) than the check distance a path found blocked is still checked.
constexpr double kCheckDistanceHysteresis = 0.05;
// Joint speed (rad/s, every joint) below which the arm counts as at rest.
constexpr double kAtRest = 1e-3;
// Time step (s) at which a motion's clearance is forecast.
constexpr double kForecastStep = 0.05;

/// What the controller is made of: the shared robot description, the settings, the clock and the query
/// workspaces (sized once). Changes only in its workspaces; everything a later step depends on is in
/// ControllerMemory.
struct ControllerContext {
  ControllerContext(robot::RobotModel robot, std::span<const geometry::PlacedShape> static_scene,
                    ControllerConfig config, StepClock clock);

  [[nodiscard]] double elapsed_since(double t0) const { return clock() - t0; }
  /// Clearance from the static scene that motions must keep when the nearest of their ends has `nearest_end`.
  [[nodiscard]] double static_requirement(double nearest_end) const {
    return std::max(0.0, std::min(config.static_clearance_m, nearest_end - kStaticSlack));
  }
  /// The clearance (m) monitoring lets the arm close in to at any speed: the safe distance, plus, under speed and
  /// separation monitoring, its intrusion distance C (kept on top of the safe distance while the arm closes in).
  [[nodiscard]] double followable_clearance() const {
    return config.safe_distance_m + (config.ssm ? config.intrusion_distance_m : 0.0);
  }
  /// The clearance (m) the path ahead and a re-planned path must keep: followable_clearance() and, under
  /// monitoring, the check's hysteresis and slack, so that a path that passes the check is one monitoring lets the
  /// arm follow (a path planned at the safe distance alone would be one it refuses to follow: stuck).
  [[nodiscard]] double path_clearance() const {
    return followable_clearance() + (config.ssm ? kCheckHysteresis + kClearanceSlack : 0.0);
  }
  /// The clearance a path that ends at the goal keeps when the goal has `goal_clearance` (at least
  /// followable_clearance(), else the goal is blocked) and the path would keep `required`: the arm stops at the
  /// goal, which needs no room to move on, so no more than the goal has less the slack.
  [[nodiscard]] double clearance_to_goal(double goal_clearance, double required) const {
    return std::clamp(goal_clearance - kClearanceSlack, config.stop_distance_m, required);
  }
  /// The checker's questions against `obstacles` at these clearances (margin, octree and sample cap from the
  /// settings).
  [[nodiscard]] ObstacleQuery query(const perception::ObstacleSet* obstacles, double dynamic_clearance_m,
                                    double static_clearance_m);
  /// The arm's position on the path being executed (by arc length when given, else the point nearest to q);
  /// none when the path cannot place it.
  [[nodiscard]] std::optional<planning::PathPosition> arm_position(const ControllerInput& in) const;

  robot::RobotDescriptionPtr description;        ///< one description of the arm, shared by every query object below
  const robot::RobotModel& robot;                ///< description's
  ControllerConfig config;                       ///< validated settings
  EvasionSettings evasion;                       ///< candidates of a step aside
  StepClock clock;                               ///< times the stages and the deadline
  collision::DistanceMonitor monitor;            ///< stage 1, measures ControllerMemory::seen
  collision::PathChecker paths;                  ///< stage 2, checks the path ahead
  ObstacleChecker checker;                       ///< states and motions for the local goal, re-plans and steps aside
  planning::JointBounds limits;                  ///< the joint limits (the re-plan region stays within them)
  planning::PlannerOptions planner;              ///< the local planner's settings
  planning::JointMotionLimits motion_limits;     ///< the plant as the controller knows it: velocity and braking limits
  collision::DistanceMonitor forecaster;         ///< measures forecast motions against the newest frame
  std::vector<Eigen::Vector3d> forecast_shifts;  ///< per-obstacle displacements of one forecast step (workspace)
  double arc_per_metre;                          ///< arc length per metre of the arm's fastest point (motion bound)
  Eigen::VectorXd q;                             ///< the step's arm configuration (workspace)
  Eigen::VectorXd qdot_nominal;                  ///< the arm's joint velocity at speed factor 1 (workspace)
  perception::ObstacleSet static_set;            ///< the static scene as obstacles (what a global re-plan copies)
};

/// What escalation past a dead end remembers (escalation.cpp).
struct EscalationMemory {
  /// Time of the first step of the current stop by an obstacle (NaN: the arm is not stopped by one).
  double stopped_since_s{std::numeric_limits<double>::quiet_NaN()};
  int retreats{0};                 ///< retreats since a widened or global re-plan last found a way
  Eigen::VectorXd retreat_target;  ///< where the last retreat ends
  Eigen::VectorXd retreat_goal;    ///< the goal a global re-plan takes the arm on to from there (empty: none)
  /// No new round of stages before this time (after a round in which none found a way).
  double next_attempt_s{-std::numeric_limits<double>::infinity()};
  std::uint64_t tried_frame{0};       ///< frame_id() of the last frame a stage was tried on
  std::uint64_t steps{0};             ///< steps since the controller was made (the take-up clock)
  std::uint32_t global_plans{0};      ///< global re-plans requested (each gets its own seed)
  std::unique_ptr<GlobalReplan> job;  ///< the global re-plan under way
  std::uint64_t job_step{0};          ///< the step it was requested at
};

/// Everything the controller remembers from one step to the next: with the step's input, it determines the
/// step's decision (the controller is a deterministic state machine; the clock enters only through the
/// wall-clock limits of ControllerConfig::real_time).
struct ControllerMemory {
  // The newest frame.
  const perception::ObstacleSet* seen{nullptr};   ///< the newest set (measured by the monitor)
  std::uint64_t seen_frame{0};                    ///< its frame_id() when it was taken
  ObstacleTracker tracker;                        ///< obstacle velocities from frame to frame
  perception::ObstacleSet swept;                  ///< `seen` swept along the obstacles' motion
  const perception::ObstacleSet* ahead{nullptr};  ///< what the path ahead is checked against: seen or &swept
  double obstacle_speed{0.0};                     ///< fastest tracked obstacle of the newest frame, m/s
  // Latches.
  bool stopped_close{false};       ///< set below the stop distance, cleared beyond the resume distance
  Eigen::VectorXd evasion_target;  ///< where the last step aside goes (empty: none)
  /// The newest frame's decision did not keep the step aside under way (it stopped the arm): the steps until the
  /// next frame do not take it up again (a stop and a step on alternate steps would rock the arm to and fro).
  bool evasion_dropped{false};
  /// The last path check found the path blocked with no way past (a dead end): the check distance has its
  /// hysteresis (kCheckDistanceHysteresis).
  bool blocked_ahead{false};
  std::vector<Eigen::VectorXd> issued;  ///< waypoints of the last path this controller issued
  /// A failed re-plan is not retried until a new frame arrives or the arm is on another path.
  bool plan_failed{false};
  std::uint64_t failed_path{0};  ///< id() of the path whose re-plan failed
  std::size_t faults_caught{0};  ///< times the step's last-resort catch fired
  EscalationMemory escalation;   ///< escalation past a dead end
};

/// How far a local re-plan may reach (stage 3b): its region around the arm and the local goal, the local goal's
/// margin, and a factor on the planner's budgets.
struct ReplanScope {
  double region_rad{0.0};
  double goal_margin_m{0.0};
  double work{1.0};
  bool widened{false};  ///< an escalation's: retried after a failed re-plan, its failure not remembered
  static ReplanScope local(const ControllerConfig& config);
  static ReplanScope widened_by(const ControllerConfig& config);
};

/// The speed factor speed and separation monitoring allows (1: no limit, 0: stop) and its terms at that factor.
struct SeparationLimit {
  double factor{1.0};
  SeparationInputs inputs;
  Separation terms;
};

/// The largest speed factor at which the arm can still stop before the clearance falls below the safe distance
/// (1 when it is not closing in or the settings turn monitoring off).
SeparationLimit separation_limit(ControllerContext& c, const ControllerMemory& m, const ControllerInput& in,
                                 const collision::MonitorResult& closest);

/// The clearance a motion is forecast to keep (forecast_clearance()): its lowest over the horizon and the last.
struct Forecast {
  double lowest{0.0};  ///< m
  double last{0.0};    ///< m, at the end of the horizon
  /// Where the arm's own motion first closes in on the moving obstacles inside the safe distance, as a fraction of
  /// the way to the target (the arm one forecast step earlier against the obstacles where they are then is
  /// farther); +infinity when it never does.
  double closes_in_at{std::numeric_limits<double>::infinity()};
};
/// The clearance (m) the arm is forecast to keep from the newest frame's obstacles, each moving on with its
/// tracked velocity, over `horizon_s` from actuation: from its state (c.q, in.qdot) the arm moves straight to
/// `target` at `speed_scale` within the plant limits (the velocity it does not carry on braked) and stays there.
/// -infinity when the motion or the data cannot be judged (fail safe), +infinity without obstacles.
Forecast forecast_clearance(ControllerContext& c, const ControllerMemory& m, const ControllerInput& in,
                            const Eigen::VectorXd& target, double speed_scale, double horizon_s);

/// Every joint of the arm slower than kAtRest.
inline bool at_rest(const ControllerInput& in) {
  return std::all_of(in.qdot.begin(), in.qdot.end(), [](double v) { return std::abs(v) < kAtRest; });
}

/// Turns `d` into a protective stop for `reason` (what it measured stays).
Decision stop(Decision d, Reason reason);
/// `d` switching to the new path `waypoints` (from c.q) for `reason`, started from the arm's momentum
/// (start_from_momentum(), `join` checks its join); remembers the waypoints as issued. A path speed and separation
/// monitoring would not let the arm start on is not issued: a separation stop instead.
Decision issue(ControllerContext& c, const ControllerInput& in, ControllerMemory& memory, Decision d,
               std::vector<Eigen::VectorXd> waypoints, Reason reason, const ObstacleQuery* join);
/// `d` switching to the new path `waypoints` as they are: the arm drifts off them while it sheds the velocity
/// their first direction does not carry (a step aside, whose forecast models that drift).
Decision issue_as_planned(ControllerMemory& memory, Decision d, std::vector<Eigen::VectorXd> waypoints, Reason reason);
/// The arc-length speed (rad/s) the executor keeps when `path` is issued to an arm moving at `qdot`: its speed along
/// the path's first direction `u` (unit), never faster than it can stop at the next corner (momentum_start.cpp).
double carried_speed(const ControllerContext& c, const planning::JointPath& path, const Eigen::VectorXd& u,
                     const Eigen::VectorXd& qdot);
/// `waypoints` (from the arm's configuration) as the arm can follow them from its velocity: unchanged when the
/// velocity their first direction does not carry moves the arm less than a tolerance off them, else first along
/// the braking line, then on to waypoints[1] when `join` (may be null) proves that motion clear, else back along
/// the line to waypoints[0] and on.
std::vector<Eigen::VectorXd> start_from_momentum(const ControllerContext& c, const ControllerInput& in,
                                                 std::vector<Eigen::VectorXd> waypoints, const ObstacleQuery* join);
/// The index of the last step aside's target among the first waypoints of `path` (-1: not there).
int evasion_target_index(const ControllerMemory& m, const planning::JointPath& path);

/// Stage 2 and 3: checks the rest of the executed path and, when it predicts a collision, finds the local goal
/// and re-plans to it (path_ahead.cpp).
Decision check_path_ahead(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance,
                          Decision d);
/// The clearance (m) the path ahead and a re-plan keep when the arm has `distance`: the path clearance, or what the
/// arm has now (less a slack) when it is closer.
double required_clearance(const ControllerContext& c, double distance);
/// The path check of a path that must keep `required` (with the check's hysteresis) against ControllerMemory::ahead.
collision::PathCheckOptions path_check_options(const ControllerContext& c, const ControllerMemory& m, double required);
/// Stage 3: the local goal beyond `collision` on the executed path, then a local path to it within `scope`,
/// spliced into the path (path_ahead.cpp).
Decision replan(ControllerContext& c, ControllerMemory& m, const ControllerInput& in,
                const planning::PathPosition& collision, double required, const ReplanScope& scope, Decision d);
/// Escalation past a dead end (the stop `d` of a failed re-plan or a blocked local goal): a widened local re-plan,
/// a global re-plan in a worker, a retreat (escalation.cpp). `d` unchanged when nothing is due.
Decision escalate(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d);
/// On a path that ends where a retreat does, once the arm has come to rest there: the global re-plan on to the
/// goal (a hold while it runs; escalation.cpp). `d` unchanged elsewhere.
Decision after_retreat(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance,
                       Decision d);
/// At rest inside the static scene's model (kStaticSlack): a short joint motion off it, then on along the path
/// (static_step_off.cpp). `d` unchanged elsewhere, or when no such motion keeps the obstacles as far.
Decision step_off_static(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, Decision d);
/// After a step's decision: a decision that moves the arm ends the stop an escalation counts from.
void settle_escalation(ControllerMemory& m, const Decision& d);

/// On a path this controller made, once the way is free: the shortcut to a later waypoint, if any (rejoin.cpp).
Decision rejoin(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d);
/// What the step-aside stage made of a decision.
struct Evasion {
  bool taken{false};  ///< the arm steps aside (or keeps going to its step aside); else `decision` is as given
  Decision decision;  ///< with the time spent looking, either way
};
/// `candidate` cut back to where the clearance from `where_they_are` stops growing along the straight motion from
/// `q` to it: braking anywhere on the way then never closes in (the clearance of a straight joint motion can peak
/// half way; evasion.cpp).
Eigen::VectorXd up_to_clearance_peak(const ObstacleQuery& where_they_are, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& candidate);
/// A step aside when stopping would leave the arm where obstacles are coming (evasion.cpp).
Evasion evade(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d);

}  // namespace veer::avoidance::detail
