#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>

#include "veer/planning/joint_path.hpp"
#include "veer/planning/local_planner.hpp"

namespace veer::avoidance {

/// What the arm is told to do until the next step.
enum class Action {
  kFollow,      ///< follow the path being executed at full (scenario) speed; also: resume after a slow-down or stop
  kNewPath,     ///< switch to Decision::path, which starts at the current configuration (a local re-plan spliced in)
  kScaleSpeed,  ///< follow the path being executed at Decision::speed_factor of full speed
  kStop,        ///< protective stop: brake to rest on the path at full deceleration and hold
};

/// Name of an action as reports and the replay write it: "follow", "replan", "slow", "stop".
[[nodiscard]] const char* to_string(Action action);

/// Why the controller decided what it did. Every reason after kEvading leads to a stop.
enum class Reason {
  kClear,        ///< no obstacle within the check distance (follow)
  kPathFree,     ///< an obstacle is near but the path ahead keeps the required clearance (follow)
  kApproaching,  ///< closer than the safe distance on a free path (scale speed)
  kReplanned,    ///< a collision was predicted and a local path around it was found (new path)
  /// Stopping would leave the arm where an obstacle is (or is coming): it steps aside to a nearby configuration
  /// that keeps the safe distance from where the obstacles may be, then resumes its path (new path).
  kEvading,
  kTooClose,          ///< closer than the stop distance, or not yet back beyond the resume distance (stop)
  kNoObstacleData,    ///< no frame has been processed yet (stop)
  kUnusableFrame,     ///< the newest frame could not be used, e.g. a blind sensor (stop)
  kStaleData,         ///< no usable frame for longer than the stale timeout (stop)
  kInvalidState,      ///< the robot state has the wrong size, is not finite, or the path does not fit (stop)
  kLocalGoalBlocked,  ///< a collision is predicted and no clear configuration follows it on the path (stop, wait)
  kNoLocalPath,       ///< a collision is predicted and no local path was found within the budget (stop)
  kDeadlineOverrun,   ///< the step took longer than the deadline: its answer is late (stop)
  /// Speed and separation monitoring: at full speed the arm could not stop before the clearance fell below the safe
  /// distance (scale speed), or not even at rest would it keep the protective separation while closing in (stop).
  kSeparation,
};

/// Name of a reason, snake_case, e.g. "local_goal_blocked".
[[nodiscard]] const char* to_string(Reason reason);

/// The closest (link shape, obstacle) pair the controller measured, world frame, metres.
struct ClosestPair {
  double distance{0.0};  ///< signed clearance between the padded link shape and the grown hull (< 0: overlap)
  int shape{-1};         ///< index into the robot's CollisionModel::shapes
  int link{-1};          ///< chain link index of that shape
  int obstacle{-1};      ///< index into the ObstacleSet's obstacles
  Eigen::Vector3d p_arm_W{Eigen::Vector3d::Zero()};       ///< witness point on the padded link shape
  Eigen::Vector3d p_obstacle_W{Eigen::Vector3d::Zero()};  ///< witness point on the grown hull
};

/// The protective separation distance of speed and separation monitoring (ISO/TS 15066 5.5.4) at the step's
/// closest pair and speed factor: S_p = S_h + S_r + S_s + C, metres and seconds (all 0 when nothing was monitored).
struct Separation {
  double obstacle_travel_m{0.0};  ///< S_h = v_h (T_r + T_s)
  double reaction_travel_m{0.0};  ///< S_r = v_r T_r
  double stopping_m{0.0};         ///< S_s, the arm's braking distance at the speed factor
  double intrusion_m{0.0};        ///< C
  double total_m{0.0};            ///< S_p, to keep on top of the safe distance
  double reaction_time_s{0.0};    ///< T_r
  double stopping_time_s{0.0};    ///< T_s
};

/// The first collision the path check predicted on the path ahead.
struct PredictedCollision {
  planning::PathPosition position;  ///< where on the executed path
  double s{0.0};                    ///< arc length from the path's start, rad
  double distance_ahead{0.0};       ///< arc length from the arm to it, rad
  int link{-1};                     ///< chain link that collides
  int obstacle{-1};                 ///< obstacle index (-1 when found in the voxels only)
};

/// Compute time of each stage of one step, seconds, measured with the controller's clock (0 when skipped).
struct StageTimes {
  double monitor_s{0.0};     ///< distance of every link to every obstacle (GJK)
  double path_check_s{0.0};  ///< adaptive DCD of the path ahead (and the octree build it needed)
  double local_goal_s{0.0};  ///< local-goal search
  double replan_s{0.0};      ///< local re-plan (OMPL) and splice
  double total_s{0.0};       ///< the whole step
};

/// The local re-plan a step posed (stage 3b): what the planner had to solve, for logs and tools that solve the
/// same problem another way.
struct ReplanProblem {
  Eigen::VectorXd start;           ///< the arm's configuration, rad
  Eigen::VectorXd local_goal;      ///< the local goal on the executed path, rad
  planning::JointBounds region;    ///< the box the planner sampled in (within the joint limits), rad
  double clearance_m{0.0};         ///< clearance every configuration keeps from the perceived obstacles ...
  double obstacle_margin_m{0.0};   ///< ... each grown by this much, m
  double static_clearance_m{0.0};  ///< clearance from the known static scene, m
};

/// One step's answer, with what it was based on.
struct Decision {
  Action action{Action::kStop};          ///< see Action
  Reason reason{Reason::kInvalidState};  ///< see Reason
  /// kNewPath: the path to follow from now on (rad); its first waypoint is the configuration of the step, it
  /// rejoins the executed path at the local goal and ends at its goal.
  std::optional<planning::JointPath> path;
  double speed_factor{0.0};  ///< kScaleSpeed: fraction of full speed, (0, 1); 1 for kFollow, 0 for kStop
  /// kNewPath: > 0 asks the executor to follow the new path at this fraction of the joint velocity limits rather
  /// than at the task's speed, until the next new path (steps aside use 1: as fast as the arm can).
  double path_speed_scale{0.0};
  std::optional<ClosestPair> closest;           ///< when obstacle data was usable and there was an obstacle
  std::optional<PredictedCollision> predicted;  ///< when a path check predicted a collision
  bool path_checked{false};                     ///< a path check of the path ahead ran this step
  bool replan_attempted{false};                 ///< a local re-plan ran this step
  std::optional<ReplanProblem> replan;          ///< when replan_attempted: what it had to solve
  StageTimes times;                             ///< per-stage compute times
  Separation separation;                        ///< speed and separation monitoring's terms this step
  /// Times the step's last-resort catch has fired since the controller was made, this step included: a step
  /// whose callees threw (they are meant to return statuses) answers a stop with Reason::kInvalidState. 0 in a
  /// healthy run.
  std::size_t faults_caught{0};
  /// This step escalated past a dead end (a wider region, a global re-plan, a retreat): the simulator counts these
  /// steps (Report::escalations). Always false for a policy without escalation.
  bool escalated{false};
};

}  // namespace veer::avoidance
