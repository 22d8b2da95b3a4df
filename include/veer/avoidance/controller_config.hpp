#pragma once

#include <cstdint>
#include <string>

namespace veer::avoidance {

/// Escalation past a dead end (`escalation: {...}`; docs/avoidance.md): when the local re-plan fails while every
/// obstacle is still, or the arm has been stopped by an obstacle for `after` seconds, the controller widens the local
/// region and re-plans, then re-plans globally to the goal (in a worker thread), then retreats to more clearance and
/// tries again. A goal that is itself blocked stays stopped.
struct EscalationConfig {
  bool enabled{true};  ///< `enabled`
  /// Stopped by an obstacle this long (`after`, s, >= 0) escalates even while obstacles move.
  double after_s{1.0};
  /// Factor (`widen`, >= 1) on the local planner's region, the local goal's margin and the re-plan's iterations.
  double widen{3.0};
  /// Budget of the global re-plan (`global_budget`, s, > 0): its wall-clock budget in real time; out of real time
  /// its result is taken up ceil(global_budget / control_period) steps after the request, whenever it finished.
  double global_budget_s{0.3};
  /// Planner iterations of the global re-plan (`global_iterations`, > 0): the work that bounds it out of real time.
  std::int64_t global_iterations{3000};
  /// Farthest a retreat goes back along the path (`retreat`, rad, > 0); also the largest single-joint retreat.
  double retreat_rad{0.4};
};

/// Settings of the avoidance controller, read from one YAML block (io::parse_controller_config). Distances in
/// metres are clearances between the arm's padded link shapes and the obstacle hulls grown by
/// obstacle_margin_m. The defaults are documented in docs/avoidance.md and are what `veer simulate` uses.
struct ControllerConfig {
  /// Clearance the method keeps (`safe_distance`, > 0): below it the arm slows down, and a re-planned path
  /// and its local goal keep at least this much wherever the arm is not already closer.
  double safe_distance_m{0.10};
  /// Protective stop (`stop_distance`, >= 0, < safe_distance): closer than this the arm stops at once.
  double stop_distance_m{0.04};
  /// The path ahead is checked (`check_distance`, >= safe_distance) whenever the arm is closer than this to
  /// an obstacle. The method as published checks only below the safe distance; looking earlier leaves
  /// time to re-plan before the arm has to slow down.
  double check_distance_m{0.30};
  /// Look-ahead of the obstacle motion (`prediction_horizon`, s, >= 0): the path ahead, the local goal and the
  /// re-plan are checked against where each moving obstacle may be within this time at its estimated velocity
  /// (the volume it sweeps), and the check distance grows by the fastest obstacle's speed times it. 0 = off.
  double prediction_horizon_s{0.5};
  /// Obstacles slower than this (`min_tracked_speed`, m/s, >= 0) count as still (centroid jitter).
  double min_tracked_speed_mps{0.1};
  /// Growth of every perceived obstacle (`obstacle_margin`, >= 0): position uncertainty of the hulls.
  double obstacle_margin_m{0.01};
  /// Clearance a re-planned path keeps from the known static scene (`static_clearance`, >= 0); lowered to what
  /// the arm and the local goal already have when they are closer (the global path was planned against it).
  double static_clearance_m{0.01};
  /// Extra clearance the local goal needs on top of the safe distance (`local_goal_margin`, >= 0).
  double local_goal_margin_m{0.05};
  /// Resolution of the local-goal search along the path (`local_goal_resolution`, rad, > 0).
  double local_goal_resolution{0.02};
  /// Clearance to resume after a protective stop (`resume_distance`, >= stop_distance): hysteresis so that
  /// noise around the stop distance does not start and stop the arm every frame.
  double resume_distance_m{0.06};
  /// Slowest speed factor while closer than the safe distance on a free path (`min_speed_factor`, (0, 1]):
  /// the factor falls linearly from 1 at the safe distance to this at the stop distance.
  double min_speed_factor{0.25};
  /// OMPL planner of the local re-plan (`planner`, e.g. RRTConnect).
  std::string planner{"RRTConnect"};
  /// The local re-plan samples only joint values within this much (`plan_region`, rad, > 0) of the box spanned
  /// by the arm's configuration and the local goal (clipped to the joint limits): local paths stay local,
  /// short and quick to find, instead of wandering through the whole joint space.
  double plan_region_rad{0.5};
  /// Wall-clock budget of one local re-plan (`plan_budget`, s, > 0); applies only in real time.
  double plan_budget_s{0.010};
  /// Work budget of one local re-plan: planner iterations (`plan_max_iterations`, >= 0, 0 = none; > 0 unless
  /// real_time). The default is about what plan_budget buys on the suite's re-plans (docs/avoidance.md); in real
  /// time the re-plan ends at whichever budget runs out first.
  std::int64_t plan_max_iterations{150};
  /// Random shortcut attempts on a local path (`shortcut_attempts`, >= 0).
  int shortcut_attempts{48};
  /// Seed of the re-planner (`seed`): same inputs and seed, same decisions.
  std::uint32_t seed{1};
  /// Step aside instead of holding a protective stop where an obstacle is coming or is already too close
  /// (`evade`; see Reason::kEvading). Off: the arm only stops there (the method as published).
  bool evade{true};
  /// Speed of a step aside (`evade_speed`, (0, 1]): the fraction of the joint velocity limits it asks for
  /// (Decision::path_speed_scale); the path after it returns to the task's speed once rejoined.
  double evade_speed_scale{1.0};
  /// Confirm hull contacts against the octree's voxels with FCL (`use_octree`).
  bool use_octree{true};
  /// No usable frame for longer than this (`stale_timeout`, s, > 0): the data is stale and the arm stops.
  double stale_timeout_s{0.20};
  /// A step whose computation took longer than this (`deadline`, s, >= 0, 0 = off) stops the arm: its
  /// answer is late. Measured with the clock given to the controller; applies only in real time.
  double deadline_s{0.050};
  // Speed and separation monitoring (ISO/TS 15066 5.5.4; docs/avoidance.md shows the formula with every term).
  /// Monitor the protective separation distance (`ssm`): slow down so the arm can always stop before the clearance
  /// falls below the safe distance, and stop when even that cannot be had while it closes in.
  bool ssm{true};
  /// Age of a frame when it reaches the controller (`camera_latency`, s, >= 0): frames are stale only this much
  /// later than stale_timeout says.
  double camera_latency_s{0.06};
  /// Time from a decision to its first effect on the arm (`command_latency`, s, >= 0): the controller decides for
  /// the arm's state predicted at that time.
  double command_latency_s{0.02};
  /// Period of the controller's steps (`control_period`, s, > 0): a decision holds until the next one.
  double control_period_s{0.01};
  /// Deceleration every joint can brake with (`braking_deceleration`, rad/s^2, > 0).
  double braking_deceleration{4.0};
  /// Jerk limit of that braking (`braking_jerk`, rad/s^3, > 0): the deceleration takes a / j to build up.
  double braking_jerk{100.0};
  /// Speed of an obstacle whose speed is not known yet (`obstacle_speed`, m/s, >= 0): ISO 13855's 1.6 m/s for a
  /// person walking.
  double unknown_obstacle_speed_mps{1.6};
  /// C of ISO/TS 15066 (`intrusion_distance`, m, >= 0): how far a body part may reach past its perceived hull.
  double intrusion_distance_m{0.02};

  /// Escalation past a dead end (`escalation`, a map of EscalationConfig's fields).
  EscalationConfig escalation;

  /// Samples a path check may spend (`max_path_checks`, > 0) before it counts as unproven (a collision).
  int max_path_checks{20000};
  /// Wall-clock limits apply (the default, for a real arm): plan_budget ends a re-plan and deadline stops a late
  /// step. Off, only the work budgets bound a step (plan_max_iterations, shortcut_attempts, max_path_checks), so
  /// that its decision depends on its inputs and the seed alone, on any machine. Not a YAML field: `veer simulate`
  /// turns it off unless the scenario measures its compute time (`simulate_delay: measured`).
  bool real_time{true};

  /// Throws veer::InputError naming `where` and the field when a value is out of range or the distances are
  /// not ordered stop < safe <= check and stop <= resume.
  void validate(const std::string& where) const;
};

}  // namespace veer::avoidance
