#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/octree_checker.hpp"
#include "veer/collision/path_position.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/kinematic_chain.hpp"
#include "veer/robot/motion_bound.hpp"
#include "veer/robot/robot_description.hpp"

namespace veer::collision {

/// Arrival time (s) of the arm at a path position, from the path's time parameterisation; must be
/// non-decreasing along the path (the path is followed forwards).
using ArrivalTime = std::function<double(const PathPosition&)>;

/// Time-aware checking: each path sample is checked against the obstacles where they will be when
/// the arm gets there, grown by their position uncertainty at that time.
struct TimeAware {
  ArrivalTime arrival_time;  ///< s, see ArrivalTime; required
  double now_s{0.0};         ///< s: time at which the obstacle positions were observed
  /// m/s, world frame: one velocity per obstacle of the set, or a single one for all of them.
  std::span<const Eigen::Vector3d> velocity_W{};
  double uncertainty_m{0.0};           ///< m, >= 0: position uncertainty at now_s
  double uncertainty_growth_mps{0.0};  ///< m/s, >= 0: growth of the uncertainty with look-ahead time
};

/// How samples are placed along the path.
enum class StepMethod {
  kAdaptive,   ///< conservative advancement: each step as long as the measured clearance proves safe
  kFixedStep,  ///< the baseline: samples every PathCheckOptions::fixed_step (can tunnel)
};

/// Settings of one path check.
struct PathCheckOptions {
  StepMethod method{StepMethod::kAdaptive};  ///< see StepMethod
  /// Metres, >= 0: the clearance the arm must keep (the obstacles are grown by it). 0 = contact.
  double required_clearance_m{0.0};
  /// Joint-space arc length (rad), > 0: an adaptive step shorter than this declares a collision.
  double min_step{1e-3};
  /// Metres, >= 0: subtracted from every measured clearance before it sets a step (numerical slack).
  double epsilon_m{1e-6};
  double fixed_step{0.05};  ///< rad, > 0: sample spacing of kFixedStep
  /// Confirm hull contacts against the exact voxels of ObstacleSet::octree() with FCL; a hull contact
  /// the voxels do not confirm continues with the voxel distance as clearance. Off: hulls only.
  bool use_octree{true};
  int max_checks{1000000};    ///< samples before giving up with kCheckLimit (counts as unsafe)
  bool record_profile{true};  ///< fill PathCheckResult::profile
};

/// Outcome of a path check.
enum class PathStatus {
  kFree,            ///< no collision on the remaining path
  kCollision,       ///< a (predicted) collision at PathCheckResult::collision
  kCheckLimit,      ///< max_checks reached before the end: unknown, treat as a collision at `collision`
  kNoObstacleData,  ///< the obstacle set is unusable (see perception::FrameStatus): treat as unsafe
  kInvalidInput,    ///< waypoints of the wrong size or not finite, start out of range, bad options
};

/// Name of a status: "free", "collision", "check_limit", "no_obstacle_data", "invalid_input".
[[nodiscard]] const char* to_string(PathStatus status);

/// What declared the collision.
enum class CollisionSource {
  kNone,     ///< no collision
  kHull,     ///< a link shape touches an obstacle hull (octree not used)
  kOctree,   ///< a link shape touches occupied voxels (FCL), or the hull where they were not available
  kMinStep,  ///< the clearance proves only a step shorter than the minimum step
};

/// Name of a source: "none", "hull", "octree", "min_step".
[[nodiscard]] const char* to_string(CollisionSource source);

/// One checked sample.
struct ClearanceSample {
  PathPosition position;    ///< where
  double s{0.0};            ///< joint-space arc length from the start position (rad)
  double clearance_m{0.0};  ///< smallest link clearance to the grown obstacles (m; lower bound above cutoffs)
};

/// Result of PathChecker::check().
struct PathCheckResult {
  PathStatus status{PathStatus::kInvalidInput};    ///< see PathStatus
  PathPosition collision{};                        ///< first colliding (or unproven) position
  double collision_s{0.0};                         ///< arc length (rad) from the start position to `collision`
  int link{-1};                                    ///< chain link index in collision (-1 if none)
  int obstacle{-1};                                ///< obstacle index from the hull check (-1 if none or voxels only)
  CollisionSource source{CollisionSource::kNone};  ///< what declared the collision
  double min_clearance_m{std::numeric_limits<double>::infinity()};  ///< smallest clearance sampled (m)
  double checked_s{0.0};                 ///< arc length (rad) proven free from the start position
  int checks{0};                         ///< configurations checked (forward kinematics + hull query each)
  int octree_checks{0};                  ///< of those, checks that also queried the octree
  double time_s{0.0};                    ///< wall-clock time of the check
  std::vector<ClearanceSample> profile;  ///< one per check when record_profile
};

/// Stage 2 of the method: discrete collision detection along the rest of a joint path. With
/// StepMethod::kAdaptive it is free of tunnelling: at a sample q with link clearances c_k the next
/// sample is the farthest along the path for which the robot layer's motion bound of every link
/// stays within c_k - epsilon (robot::MotionBound::max_step), so no link can reach an obstacle
/// between two samples; steps grow in free space and shrink near obstacles. See docs/collision.md.
/// The robot description (with its motion bound) is shared, never copied; the checker holds only its
/// workspace. A check allocates only to grow the profile and inside FCL (octree queries near
/// contact). Not thread-safe: one checker per thread.
class PathChecker {
 public:
  /// Checks paths of the robot `robot` (shared, not null).
  explicit PathChecker(robot::RobotDescriptionPtr robot);
  /// Makes its own description. Throws veer::InputError when `model` does not fit `chain`.
  PathChecker(const robot::KinematicChain& chain, const robot::CollisionModel& model);

  /// Checks the path `waypoints` (each chain.dof() joint values) from `start` to its last waypoint
  /// against `obstacles` (hulls, and its octree when options.use_octree). `time_aware` (optional)
  /// moves the obstacles with their velocities to the arm's arrival time at each sample. Never
  /// throws; the result is valid until the next call.
  const PathCheckResult& check(std::span<const Eigen::VectorXd> waypoints, const PathPosition& start,
                               const perception::ObstacleSet& obstacles, const PathCheckOptions& options,
                               const TimeAware* time_aware = nullptr);

  /// The distance monitor used for the hull checks (its caches persist across checks).
  [[nodiscard]] DistanceMonitor& monitor() { return monitor_; }
  /// The motion bound used for the steps.
  [[nodiscard]] const robot::MotionBound& motion_bound() const { return robot_->motion_bound(); }
  /// The robot description, shared.
  [[nodiscard]] const robot::RobotDescriptionPtr& robot() const { return robot_; }

 private:
  struct Query;  // the settings of the running check
  [[nodiscard]] bool valid(std::span<const Eigen::VectorXd> waypoints, const PathPosition& start,
                           const PathCheckOptions& options, const perception::ObstacleSet& obstacles,
                           const TimeAware* time_aware) const;
  // Checks the configuration q_ at `position` (arc length s); fills clearance_ when adaptive.
  // Returns false when it declared a collision.
  bool check_sample(const Query& query, const PathPosition& position, double s, const Eigen::VectorXd& segment_end);
  // Largest safe step (rad) from q_ along dir_, within `remaining` of the segment.
  double adaptive_step(const Query& query, const PathPosition& position, double segment_length, double u);
  void declare(PathStatus status, CollisionSource source, const PathPosition& position, double s, int link,
               int obstacle);

  robot::RobotDescriptionPtr robot_;
  const robot::MotionBound* bound_;  // robot_'s
  DistanceMonitor monitor_;
  OctreeChecker octree_;
  int dof_{0};
  // Per-check workspace, sized once.
  robot::LinkPoses poses_;
  Eigen::VectorXd q_;
  Eigen::VectorXd dir_;
  Eigen::VectorXd probe_;
  std::vector<double> cutoff_;
  std::vector<double> clearance_;
  std::vector<double> step_clearance_;
  std::vector<Eigen::Vector3d> shifts_;
  PathCheckResult result_;
};

}  // namespace veer::collision
