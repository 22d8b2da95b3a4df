#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <utility>

#include "veer/avoidance/decision.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/joint_path.hpp"
#include "veer/planning/time_parameterization.hpp"

namespace veer::sim {

struct Scenario;

/// What a policy tells the simulated arm to do: the avoidance controller's actions, one definition for the
/// controller and the simulator (follow, new path, scale speed, stop).
using Action = avoidance::Action;

/// The closest pair between the arm and the perceived obstacles, as a policy measured it: the controller's.
using ClosestPair = avoidance::ClosestPair;

/// A policy's answer for one control step: the avoidance controller's decision (the controller's adapter passes
/// it through unchanged), defaulting to "follow the current path at full speed" so that another policy sets only
/// what it changes. The simulator executes `action`, `path`, `speed_factor` and `path_speed_scale`; it counts
/// `predicted` as a predicted collision, shows `closest` in the replay and, for a policy that
/// reports_stage_times(), summarises `times`. A new path's first waypoint must lie within kPathStartTolerance
/// (max-norm) of the current configuration, otherwise the simulator rejects the decision and stops the arm (fail
/// safe; counted as a rejected decision in the report).
struct Decision : avoidance::Decision {
  Decision() {
    action = Action::kFollow;
    reason = avoidance::Reason::kClear;
    speed_factor = 1.0;
  }
  /// The controller's decision as it is.
  explicit Decision(avoidance::Decision decision) : avoidance::Decision(std::move(decision)) {}
};

/// Largest max-norm distance (rad) between a new path's first waypoint and the arm's configuration when the path
/// takes effect. A policy decides on the state it predicts for the time its command acts (the command latency
/// later); the arm starts the path from where it really is, so the first edge is off the checked one by at most
/// this much.
inline constexpr double kPathStartTolerance = 0.005;

/// Everything a policy sees at one control step. References are valid during the step() call only.
struct PolicyInput {
  double t_s{0.0};               ///< simulation time of the step, s
  std::span<const double> q;     ///< current joint positions, rad (robot.chain.dof() values)
  std::span<const double> qdot;  ///< current joint velocities, rad/s
  const planning::TimeParameterization* trajectory{nullptr};  ///< the motion being executed; never null
  /// The newest obstacle set the pipeline delivered (its timestamp_s is the frame's capture time, its status
  /// says whether the frame was usable); nullptr before the first frame has been processed.
  const perception::ObstacleSet* obstacles{nullptr};
  bool new_frame{false};  ///< `obstacles` comes from a frame that no earlier step has seen
  /// Arc-length speed (rad/s) the arm has on the trajectory's path at speed factor 1 where it is now.
  double nominal_path_speed{0.0};
};

/// The decision-maker of the closed loop, stepped once per control step (deterministically: same inputs, same
/// decisions). Implementations: FollowPathPolicy (follow_path_policy.hpp, the "none" baseline) and the
/// avoidance controller's adapter, which is registered in policies() below.
class Policy {
 public:
  virtual ~Policy() = default;
  /// The decision for this step. Must not throw: report trouble through the decision (e.g. kStop with a reason).
  virtual Decision step(const PolicyInput& input) = 0;
  /// True when the decisions' `times` hold the policy's per-stage compute times (monitor, path check, local goal,
  /// re-plan), which the report then summarises as "policy.<stage>"; false (the default) leaves them out.
  [[nodiscard]] virtual bool reports_stage_times() const { return false; }
};

/// A policy the simulator (and `veer simulate --policy NAME`) can build.
struct PolicyInfo {
  const char* name;     ///< command-line name, e.g. "none"
  const char* summary;  ///< one line for --help and reports
  bool avoids;          ///< false for baselines that do not avoid anything (reports label them so)
  /// Builds the policy for a scenario (robot, static scene, global path, safe distance, the scenario's
  /// `controller:` block). Throws veer::InputError naming the field when the scenario's settings are invalid.
  std::unique_ptr<Policy> (*make)(const Scenario& scenario);
};

/// Every policy built into this library, in the order `veer simulate --help` lists them.
///
/// Plugging in the avoidance controller: write an adapter `class AvoidancePolicy : public Policy` in
/// src/sim/ (e.g. avoidance_policy.cpp) whose step() hands input.obstacles and the robot state to
/// avoidance::Controller::step() and returns its decision as a Decision; then add its entry, with
/// avoids = true, to the table in src/sim/policy_registry.cpp. It becomes default_policy() automatically.
[[nodiscard]] std::span<const PolicyInfo> policies();

/// The policy called `name`, or nullptr.
[[nodiscard]] const PolicyInfo* find_policy(std::string_view name);

/// The first registered policy that avoids obstacles (the avoidance controller), or nullptr while none is
/// built in: callers must then ask for the baseline explicitly instead of silently running without avoidance.
[[nodiscard]] const PolicyInfo* default_policy();

}  // namespace veer::sim
