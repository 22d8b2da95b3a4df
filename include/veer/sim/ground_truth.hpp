#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <vector>

#include "veer/geometry/distance.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_set.hpp"

namespace veer::sim {

/// The true clearance between the arm and a set of shapes at one instant (world frame, m).
struct TrueClearance {
  /// Smallest signed distance over all (arm shape, other shape) pairs: the gap, or minus the penetration
  /// depth; +inf when either side is empty. <= 0 is a collision.
  double distance{std::numeric_limits<double>::infinity()};
  int arm_shape{-1};                                   ///< index of the arm shape of the closest pair, -1: none
  int other{-1};                                       ///< index of the other shape of the closest pair, -1: none
  Eigen::Vector3d p_arm_W{Eigen::Vector3d::Zero()};    ///< witness point on the arm shape
  Eigen::Vector3d p_other_W{Eigen::Vector3d::Zero()};  ///< witness point on the other shape
  bool exact{true};  ///< false when some pair's GJK/EPA only bounded its distance (distance is then its lower bound)
};

/// Ground-truth distance between the arm's true link shapes and the true obstacle shapes, independent of the
/// perception pipeline: GJK (with EPA for penetration) on every pair, each pair warm-started from the previous
/// call. Deterministic for a given sequence of calls. Sized by the first call; allocation-free afterwards.
class ClearanceMeter {
 public:
  /// Closest pair between `arm_W` and `others_W` (both world-placed; margins count as part of the shapes).
  TrueClearance measure(std::span<const geometry::PlacedShape> arm_W, std::span<const geometry::PlacedShape> others_W);

 private:
  std::vector<geometry::DistanceCache> caches_;  // arm-major: pair (i, j) at i * others + j
  int arm_count_{-1};
  int other_count_{-1};
};

/// True when `shape_W` meets the axis-aligned box `box_W` (world frame): the shape has entered the monitored
/// workspace. Exact (GJK against the box as a shape), with touching counted as inside.
[[nodiscard]] bool meets_box(const geometry::PlacedShape& shape_W, const Eigen::AlignedBox3d& box_W);

/// True when some obstacle hull of `set` lies within `tolerance_m` of `shape_W`: the pipeline represents that
/// true obstacle in this frame. A set whose status is not usable (see perception::FrameStatus) represents nothing.
[[nodiscard]] bool represented(const perception::ObstacleSet& set, const geometry::PlacedShape& shape_W,
                               double tolerance_m);

/// One appear or clear event of one obstacle: when the truth changed and when the pipeline caught up.
struct LatencyEvent {
  double t_true_s{0.0};  ///< the obstacle entered (appear) or left (clear) the workspace box, s
  /// First time after t_true_s at which a delivered obstacle set showed (appear) or no longer showed (clear)
  /// the obstacle, s; NaN while unresolved.
  double t_perceived_s{std::numeric_limits<double>::quiet_NaN()};
  /// The truth changed back before the pipeline caught up (an appear that was never seen while the obstacle
  /// was inside, or a clear whose obstacle came back first).
  bool interrupted{false};

  /// t_perceived_s - t_true_s, or NaN while unresolved.
  [[nodiscard]] double latency_s() const { return t_perceived_s - t_true_s; }
};

/// Appear / clear latency of one obstacle: from entering / leaving the workspace box (ground truth, sampled
/// every control step) until the pipeline's delivered obstacle set shows / drops a cluster near it.
class LatencyTracker {
 public:
  /// Ground truth at time `t_s`: whether the obstacle is in the workspace box. Call once per control step, in
  /// increasing time.
  void observe_truth(double t_s, bool inside);
  /// A processed frame became available to the policy at `t_s`: whether it represents the obstacle.
  void observe_perception(double t_s, bool represented);

  [[nodiscard]] std::span<const LatencyEvent> appear_events() const { return appear_; }  ///< in time order
  [[nodiscard]] std::span<const LatencyEvent> clear_events() const { return clear_; }    ///< in time order
  [[nodiscard]] bool inside() const { return inside_; }                                  ///< the last observed truth

 private:
  std::vector<LatencyEvent> appear_;
  std::vector<LatencyEvent> clear_;
  bool inside_{false};
  bool seen_any_truth_{false};
};

}  // namespace veer::sim
