#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/joint_path.hpp"
#include "veer/planning/time_parameterization.hpp"

namespace veer::sim {

struct Scenario;

/// What a policy tells the simulated arm to do for the next control period.
enum class Action {
  kFollow,      ///< keep following the current path at the scenario's speed (also: resume after a slow-down or stop)
  kNewPath,     ///< switch to Decision::path, which starts at the current configuration (a re-plan)
  kScaleSpeed,  ///< keep following the current path at Decision::speed_factor times the scenario's speed
  kStop,        ///< brake to rest on the current path at full deceleration and hold there
};

/// The replay format's name of an action: "follow", "replan", "slow", "stop".
[[nodiscard]] const char* action_name(Action action);

/// The closest pair between the arm and the perceived obstacles, as a policy measured it (world frame, m).
struct ClosestPair {
  Eigen::Vector3d p_arm_W{Eigen::Vector3d::Zero()};       ///< point on the arm's (padded) link shape
  Eigen::Vector3d p_obstacle_W{Eigen::Vector3d::Zero()};  ///< point on the obstacle hull
  double distance{0.0};                                   ///< m, signed (< 0: overlap)
  int link_shape{-1};  ///< index into the robot's CollisionModel::shapes, -1 when unknown
  int obstacle{-1};    ///< index into ObstacleSet::obstacles, -1 when unknown
};

/// Compute time of one named stage of a decision (e.g. "monitor", "path_check", "replan").
struct StageTime {
  std::string name;     ///< stage name, snake_case; stages of the same name are summarised together
  double seconds{0.0};  ///< wall-clock seconds
};

/// A policy's answer for one control step.
struct Decision {
  Action action{Action::kFollow};  ///< see Action
  /// kNewPath: the path to follow from now on (global waypoints, rad). Its first waypoint must lie within
  /// kPathStartTolerance (max-norm) of the current configuration, otherwise the simulator rejects the
  /// decision and stops the arm (fail safe; counted as a rejected decision in the report).
  std::optional<planning::JointPath> path;
  double speed_factor{1.0};  ///< kScaleSpeed: fraction of the path's speed scale, in [0, 1]
  /// kNewPath: > 0 follows the new path at this fraction of the joint velocity limits (at most 1) instead of the
  /// scenario's speed_scale, until the next new path (e.g. a step aside as fast as the arm can go).
  double path_speed_scale{0.0};
  std::string reason;                  ///< short human-readable cause, e.g. "clear" or "forearm 0.07 m from obstacle 0"
  std::optional<ClosestPair> closest;  ///< the policy's perceived closest pair, when it measured one
  bool collision_predicted{false};     ///< a check of the path ahead found a collision
  std::vector<StageTime> stages;       ///< the policy's own per-stage compute times
};

/// Largest max-norm distance (rad) between a new path's first waypoint and the current configuration.
inline constexpr double kPathStartTolerance = 1e-6;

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
};

/// The decision-maker of the closed loop, stepped once per control step (deterministically: same inputs, same
/// decisions). Implementations: FollowPathPolicy (follow_path_policy.hpp, the "none" baseline) and the
/// avoidance controller's adapter, which is registered in policies() below.
class Policy {
 public:
  virtual ~Policy() = default;
  /// The decision for this step. Must not throw: report trouble through the decision (e.g. kStop with a reason).
  virtual Decision step(const PolicyInput& input) = 0;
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
/// avoidance::Controller::step() and translates its decision (follow / new path / scale speed / stop, the
/// reason, closest pair, predicted collision and per-stage timings) into a Decision; then add its entry, with
/// avoids = true, to the table in src/sim/policy_registry.cpp. It becomes default_policy() automatically.
[[nodiscard]] std::span<const PolicyInfo> policies();

/// The policy called `name`, or nullptr.
[[nodiscard]] const PolicyInfo* find_policy(std::string_view name);

/// The first registered policy that avoids obstacles (the avoidance controller), or nullptr while none is
/// built in: callers must then ask for the baseline explicitly instead of silently running without avoidance.
[[nodiscard]] const PolicyInfo* default_policy();

}  // namespace veer::sim
