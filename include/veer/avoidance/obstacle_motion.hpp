#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "veer/perception/obstacle_set.hpp"

namespace veer::avoidance {

/// Settings of ObstacleTracker.
struct TrackerOptions {
  double max_speed_mps{3.0};   ///< fastest obstacle motion believed (m/s): gates the frame-to-frame association
  double gate_margin_m{0.10};  ///< extra association distance for centroid jitter (occlusion, noise), m
  double smoothing{0.5};       ///< weight of a new velocity measurement, (0, 1] (exponential smoothing)
};

/// Velocities of the perceived obstacles, estimated from frame to frame: each obstacle of a new frame is
/// associated with the nearest obstacle centroid of the previous frame within the gate (max speed times the frame
/// interval plus a margin); its velocity is the centroid's displacement over the interval, smoothed. An obstacle
/// without a match (new, or split off) has velocity zero until its next frame. Allocation-free after warm-up.
class ObstacleTracker {
 public:
  explicit ObstacleTracker(TrackerOptions options = {});
  /// Takes a new frame (call once per frame, usable frames only: status kOk or kHullFallback) and returns one
  /// velocity per obstacle of `set` (world frame, m/s), valid until the next call.
  std::span<const Eigen::Vector3d> update(const perception::ObstacleSet& set);
  /// The velocities of the last update().
  [[nodiscard]] std::span<const Eigen::Vector3d> velocities() const { return velocities_; }
  /// Per obstacle of the last update(): 1 when it was matched to the previous frame (its velocity is measured),
  /// 0 when it is new (its velocity is not known).
  [[nodiscard]] std::span<const char> tracked() const { return tracked_; }
  /// Largest speed of the last update() (m/s), 0 without obstacles.
  [[nodiscard]] double max_speed() const;
  /// Forgets the previous frame (the next update() starts with zero velocities).
  void reset();

 private:
  TrackerOptions options_;
  bool have_previous_{false};
  double previous_t_{0.0};
  std::vector<Eigen::Vector3d> previous_centroids_;
  std::vector<Eigen::Vector3d> previous_velocities_;
  std::vector<Eigen::Vector3d> velocities_;
  std::vector<char> tracked_;
};

/// Where the obstacles may be within the next `horizon_s` seconds: each obstacle moving faster than
/// `min_speed_mps` is replaced by the convex hull of its hull at its position now and moved by
/// velocity * horizon (the volume it sweeps moving straight at that velocity); slower ones are copied. `out`
/// gets the obstacles without voxels (the octree would not contain the swept volumes), the frame's status,
/// timestamp and hull margin. `velocities` holds one entry per obstacle of `set`.
void sweep_obstacles(const perception::ObstacleSet& set, std::span<const Eigen::Vector3d> velocities, double horizon_s,
                     double min_speed_mps, perception::ObstacleSet& out);

}  // namespace veer::avoidance
