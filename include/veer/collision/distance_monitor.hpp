#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <vector>

#include "veer/geometry/distance.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/robot/kinematic_chain.hpp"
#include "veer/robot/robot_description.hpp"

namespace veer::collision {

/// Outcome of a DistanceMonitor query. Anything but kOk and kNoObstacles means the distance is not
/// to be trusted as clearance: it is then -infinity, so a caller comparing it with a safe distance
/// stops (fails safe).
enum class MonitorStatus {
  kOk,              ///< every pair was measured (exactly or, for far pairs, by a proven lower bound)
  kNoObstacles,     ///< the obstacle set is usable and empty: distance = +infinity
  kNoObstacleData,  ///< no obstacle set given, or its frame status says it is unusable: distance = -infinity
  kInvalidInput,    ///< configuration or link poses of the wrong size or not finite: distance = -infinity
};

/// Name of a status: "ok", "no_obstacles", "no_obstacle_data", "invalid_input".
[[nodiscard]] const char* to_string(MonitorStatus status);

/// Settings of a DistanceMonitor (fixed at construction).
struct MonitorOptions {
  geometry::DistanceOptions gjk;  ///< tolerances and iteration cap of each GJK query (cutoff is set per pair)
};

/// Per-call variations of a query: where the obstacles are and how much they are grown. The default
/// measures the obstacles as perceived.
struct MeasureRequest {
  /// Metres, >= 0: every obstacle hull is grown by this on top of ObstacleSet::hull_margin_m (the
  /// required clearance, a position uncertainty). Distances are to the grown hulls.
  double obstacle_margin_m{0.0};
  /// World frame, metres: every obstacle is translated by this (a predicted displacement).
  Eigen::Vector3d obstacle_shift_W{Eigen::Vector3d::Zero()};
  /// Per-obstacle translations (world frame, metres), added to obstacle_shift_W; empty = none,
  /// otherwise one per obstacle of the set.
  std::span<const Eigen::Vector3d> obstacle_shifts_W{};
  /// Also compute the minimum distance of every link (MonitorResult::link_distance). Without it
  /// only the overall minimum is exact and pairs that cannot beat it are skipped.
  bool per_link{false};
  /// Metres, one per link (or empty = +infinity): a link's distance above its cutoff need not be
  /// exact; a proven lower bound above the cutoff is reported instead (cheaper).
  std::span<const double> link_cutoff_m{};
  /// Metres: the overall distance above this need not be exact (a proven lower bound is reported).
  double cutoff_m{std::numeric_limits<double>::infinity()};
};

/// Result of a DistanceMonitor query. Points are in the world frame W; distances in metres between
/// the padded link shapes and the (grown, shifted) obstacle hulls, negative when they overlap.
struct MonitorResult {
  MonitorStatus status{MonitorStatus::kNoObstacleData};  ///< see MonitorStatus
  /// Minimum over all (link shape, obstacle) pairs: exact within the GJK tolerance, or a proven
  /// lower bound when above the request's cutoff. +inf without obstacles, -inf on a fault.
  double distance{-std::numeric_limits<double>::infinity()};
  int shape{-1};     ///< index (into CollisionModel::shapes) of the closest link shape, -1 if none
  int link{-1};      ///< chain link index of that shape, -1 if none
  int obstacle{-1};  ///< index into ObstacleSet::obstacles of the closest obstacle, -1 if none
  Eigen::Vector3d p_WA{Eigen::Vector3d::Zero()};  ///< witness point on the padded link shape (W)
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};  ///< witness point on the grown obstacle hull (W)
  /// Unit, W, from the link towards the obstacle: moving the obstacle along it increases the distance.
  Eigen::Vector3d normal_W{Eigen::Vector3d::UnitZ()};
  bool exact{false};  ///< true when `distance` is the converged GJK value, false for a lower bound
  /// Per link (chain index), when MeasureRequest::per_link: minimum distance of the link's shapes
  /// (+inf for links without shapes or without obstacles); same exactness rule with the link cutoff.
  std::span<const double> link_distance{};
  int pairs{0};           ///< (shape, obstacle) pairs in the query
  int narrow_phase{0};    ///< pairs that ran GJK (the rest were culled by their bounding volumes)
  int gjk_iterations{0};  ///< GJK + EPA iterations over all pairs
};

/// Stage 1 of the method: the closest distance between the arm's padded link shapes and the
/// obstacle hulls, every control frame. Keeps a GJK warm-start cache per (link shape, obstacle)
/// pair across calls, and a broad phase (link bounding spheres against hull bounding boxes) that
/// orders the pairs and skips those that cannot be closest. The robot description is shared (never
/// copied); the monitor holds only its workspace. After warm-up (the largest obstacle count seen)
/// set_obstacles() and measure() never allocate. Not thread-safe: one monitor per thread (and one
/// per obstacle set it is used with, so that its warm-start caches stay warm).
class DistanceMonitor {
 public:
  /// Measures the robot `robot` (shared, not null).
  explicit DistanceMonitor(robot::RobotDescriptionPtr robot, MonitorOptions options = {});
  /// Makes its own description of `chain` and `model`. Throws veer::InputError when `model` does not fit
  /// `chain` (see CollisionModel::validate).
  DistanceMonitor(const robot::KinematicChain& chain, const robot::CollisionModel& model, MonitorOptions options = {});

  /// Uses `set` (referenced, must outlive its use; call again after each new perception frame).
  /// Pairs whose hull has changed since the previous set lose their warm-start simplex (a stale
  /// simplex could name points no longer on the hull) but keep their support hint. Never throws.
  void set_obstacles(const perception::ObstacleSet& set);
  /// Forgets the obstacle set: queries report kNoObstacleData until set_obstacles() is called.
  void clear_obstacles();

  /// Distance at configuration `q` (chain.dof() values): forward kinematics, then the query.
  const MonitorResult& measure(std::span<const double> q, const MeasureRequest& request = {});
  /// Distance at the link poses `poses` (from robot::forward_kinematics of the same chain).
  const MonitorResult& measure(const robot::LinkPoses& poses, const MeasureRequest& request = {});

  /// The link poses of the last measure(q) call (world frame).
  [[nodiscard]] const robot::LinkPoses& link_poses() const { return poses_; }
  /// World poses of the link shapes at the last query (one per CollisionModel shape).
  [[nodiscard]] std::span<const Eigen::Isometry3d> shape_poses() const { return X_WS_; }
  /// The robot's link shapes, as given.
  [[nodiscard]] const robot::CollisionModel& model() const { return robot_->collision(); }
  /// The robot description, shared.
  [[nodiscard]] const robot::RobotDescriptionPtr& robot() const { return robot_; }
  /// Number of chain links.
  [[nodiscard]] int link_count() const { return link_count_; }
  /// Drops every warm-start cache (the next queries start cold; results are the same within tolerance).
  void reset_caches();

 private:
  struct ObstacleBound {  // broad-phase volumes of one hull (world frame, unshifted)
    Eigen::Vector3d lo;   // vertex bounding box
    Eigen::Vector3d hi;
    Eigen::Vector3d centre;  // bounding sphere (box centre, farthest vertex)
    double radius;
  };
  struct ShapeBound {  // the padded shape lies within `radius` of the segment +-half_length along local z
    double half_length;
    double radius;
  };
  struct PairOrder {
    double lower_bound;
    int pair;  // shape * obstacle_count_ + obstacle
    int shape;
    int obstacle;
  };
  void fail(MonitorStatus status);

  robot::RobotDescriptionPtr robot_;
  MonitorOptions options_;
  int link_count_{0};
  int shape_count_{0};
  std::vector<double> shape_radius_;       // bounding-sphere radius of each padded shape about its origin
  std::vector<ShapeBound> shape_segment_;  // enclosing capsule of each padded shape
  robot::LinkPoses poses_;
  std::vector<Eigen::Isometry3d> X_WS_;
  const perception::ObstacleSet* set_{nullptr};
  int obstacle_count_{0};
  std::vector<ObstacleBound> bounds_;
  std::vector<std::vector<Eigen::Vector3d>> seen_hulls_;  // vertices of each slot's hull at the last set
  int cache_stride_{0};                                   // obstacle slots per shape in caches_
  std::vector<geometry::DistanceCache> caches_;           // [shape * cache_stride_ + obstacle]
  std::vector<PairOrder> order_;
  std::vector<double> pair_bound_;  // broad-phase lower bound per pair, [shape * obstacle_count_ + obstacle]
  std::vector<double> link_distance_;
  MonitorResult result_;
};

}  // namespace veer::collision
