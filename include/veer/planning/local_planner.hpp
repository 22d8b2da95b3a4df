#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "veer/planning/joint_path.hpp"
#include "veer/planning/motion_checker.hpp"
#include "veer/planning/state_checker.hpp"

namespace veer::planning {

/// Joint position limits, the box the planners sample in (chain order, rad or m).
struct JointBounds {
  Eigen::VectorXd lower;  ///< lower limit of each joint
  Eigen::VectorXd upper;  ///< upper limit of each joint, > lower
};

/// How LocalPlanner plans. Defaults are tuned for a local re-plan inside one control frame.
struct PlannerOptions {
  /// OMPL geometric planner by name: RRTConnect (default), RRT, RRTstar, BiTRRT, LazyRRT, PRM,
  /// LazyPRM, KPIECE1, BKPIECE1, LBKPIECE1, EST, BiEST, SBL (see available_planners()).
  std::string planner{"RRTConnect"};
  /// Wall-clock budget of one plan() call (planning + shortcutting), s, > 0; used only while
  /// wall_clock_budget is on.
  double time_budget_s{0.020};
  /// Cap on planner iterations (termination-condition polls), 0 = none. A cap that binds before
  /// the time budget makes the outcome independent of the machine's speed.
  std::size_t max_iterations{0};
  /// The time budget applies. Off, only work ends a call: max_iterations (then > 0) ends the
  /// planner and shortcut_attempts the shortcutting, so that a call does the same work with the
  /// same outcome on any machine and under any load.
  bool wall_clock_budget{true};
  /// Planner step ("range"), rad; 0 lets OMPL choose (a fifth of the joint box's diagonal).
  double range{0.0};
  /// Random shortcut attempts after a solution is found, >= 0 (each costs one motion check).
  int shortcut_attempts{64};
};

/// Outcome of one plan() call.
enum class PlanStatus {
  kSolved,        ///< path holds a valid path from start to goal
  kTimeout,       ///< no path within the time budget or the iteration cap (or the problem has none)
  kInvalidStart,  ///< start has the wrong size, is not finite, outside the bounds, or invalid
  kInvalidGoal,   ///< same for the goal
};

/// Name of a status, e.g. "solved".
[[nodiscard]] const char* to_string(PlanStatus status);

/// Result of one plan() call; every field is filled on every exit.
struct PlanResult {
  PlanStatus status{PlanStatus::kTimeout};  ///< see PlanStatus
  std::optional<JointPath> path;            ///< when solved: start .. goal, exactly those two ends
  double planning_time_s{0.0};              ///< wall time in the OMPL planner, s
  double shortcut_time_s{0.0};              ///< wall time shortcutting, s
  double total_time_s{0.0};                 ///< wall time of the whole call, s
  std::size_t iterations{0};                ///< planner iterations (termination-condition polls)
  std::size_t samples{0};                   ///< states the planner sampled
  std::size_t state_checks{0};              ///< StateChecker::is_valid calls
  std::size_t motion_checks{0};             ///< MotionChecker calls
  int waypoints_before_shortcut{0};         ///< waypoints of the planner's raw path
  bool direct{false};                       ///< true when the straight motion start-goal was valid
};

/// Plans a collision-free joint path from a start to a goal configuration with an OMPL geometric
/// planner, validity and motion checks supplied by the caller, then shortcuts it with the same
/// motion checker. OMPL stays behind this interface (pimpl).
///
/// Determinism: each call seeds its own samplers and the planner's generator from `seed`, so the
/// same call with the same seed gives the same path, whatever ran before, when the planner stops
/// at its first solution before the time budget: RRTConnect, RRT, LazyRRT, EST, BiEST, SBL,
/// BiTRRT, LazyPRM. RRTstar uses the whole budget and repeats only when max_iterations ends it.
/// With wall_clock_budget off nothing reads a clock to decide: the same call and seed give the
/// same outcome, a timeout included, on any machine. Not guaranteed: KPIECE1, BKPIECE1, LBKPIECE1
/// (their cell selection draws from a generator OMPL does not expose) and PRM (it checks for
/// solutions in a second thread).
///
/// A call allocates (OMPL's trees and states), so it belongs to the re-plan branch of a frame,
/// not to the allocation-free steady state. Not thread-safe: one LocalPlanner per thread. Constructing one sets OMPL's
/// global log level to warnings, so that its per-call information messages stay off the control loop.
class LocalPlanner {
 public:
  /// Throws veer::InputError when the bounds are empty, of different sizes, not finite or not
  /// increasing, the planner name is unknown, or an option is out of range.
  LocalPlanner(JointBounds bounds, PlannerOptions options = {});
  ~LocalPlanner();
  LocalPlanner(LocalPlanner&&) noexcept;
  LocalPlanner& operator=(LocalPlanner&&) noexcept;
  LocalPlanner(const LocalPlanner&) = delete;
  LocalPlanner& operator=(const LocalPlanner&) = delete;

  /// Plans from `start` to `goal`. Invalid start or goal (size, non-finite, outside the bounds,
  /// rejected by `states`) is reported as a status, never thrown. When the straight motion is
  /// valid it is returned without running the planner. The checkers are used only during the call.
  [[nodiscard]] PlanResult plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const StateChecker& states,
                                const MotionChecker& motions, std::uint32_t seed = 1);

  /// The bounds planned in.
  [[nodiscard]] const JointBounds& bounds() const;
  /// The options used.
  [[nodiscard]] const PlannerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Names accepted by PlannerOptions::planner.
[[nodiscard]] std::vector<std::string> available_planners();

/// Defaults for a global path against the static scene: a 1 s budget and more shortcutting.
[[nodiscard]] PlannerOptions global_planner_options();

/// Plans the global path from `start` to `goal` against the static scene with the same machinery
/// as the local re-plan (default options: global_planner_options()). Throws veer::InputError on
/// bad bounds or options; a failure to plan is reported in the status.
[[nodiscard]] PlanResult plan_global(const JointBounds& bounds, const Eigen::VectorXd& start,
                                     const Eigen::VectorXd& goal, const StateChecker& states,
                                     const MotionChecker& motions,
                                     const PlannerOptions& options = global_planner_options(), std::uint32_t seed = 1);

}  // namespace veer::planning
