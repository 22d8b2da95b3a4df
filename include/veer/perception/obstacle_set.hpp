#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/perception/voxel_key.hpp"

namespace octomap {
class OcTree;
}

namespace veer::perception {

/// Outcome of processing one frame. Anything but kOk and kHullFallback means the obstacle set is
/// empty because the frame could not be used: a safe controller must not read "no obstacles" then.
enum class FrameStatus {
  kOk,                 ///< all stages ran; the obstacle set describes the frame
  kHullFallback,       ///< QuickHull failed for some cluster; its hull is its voxel AABB (still conservative)
  kNoValidPoints,      ///< every return of the frame was invalid (blind or covered sensor)
  kBadInput,           ///< the frame does not match the camera model or is empty
  kBlind,              ///< too much of the workspace is hidden: ObstacleSet::blind_fraction > max_blind_fraction
  kRejectedTimestamp,  ///< the timestamp is not finite or older than the previous frame's
};

/// The frame's obstacle set describes the workspace (kOk or kHullFallback): only then may "no obstacles" be read.
[[nodiscard]] constexpr bool usable(FrameStatus status) noexcept {
  return status == FrameStatus::kOk || status == FrameStatus::kHullFallback;
}

/// Name of a status for logs and the CLI ("ok", "hull_fallback", "no_valid_points", "bad_input", "blind",
/// "rejected_timestamp").
[[nodiscard]] const char* frame_status_name(FrameStatus status);

/// One obstacle: a 26-connected cluster of occupied voxels.
struct Obstacle {
  geometry::ConvexPolytope hull_W;  ///< world frame; contains every voxel cube of the cluster
  Eigen::Vector3d centroid_W;       ///< mean of the voxel centres, world frame, metres
  Eigen::AlignedBox3d aabb_W;       ///< bounding box of the voxel cubes, world frame, metres
  int voxel_count{0};               ///< occupied voxels in the cluster
  int voxels_after_deletion{0};     ///< voxels left by inner-voxel deletion (given to QuickHull)
  int first_voxel{0};               ///< this cluster's voxels are ObstacleSet::voxels[first_voxel, + voxel_count)
};

/// Time (seconds, wall clock) spent in each stage of a frame.
struct StageTimings {
  double filter_s{0.0};          ///< validity, camera-to-world transform, crop, static and self removal
  double voxelize_s{0.0};        ///< point keys to unique voxels
  double cluster_s{0.0};         ///< 26-connected components and noise removal
  double inner_deletion_s{0.0};  ///< inner-voxel deletion of every cluster
  double hull_s{0.0};            ///< QuickHull of every cluster
  double total_s{0.0};           ///< the whole frame (excluding the on-demand octree)
};

/// Counts of points and voxels through the stages of a frame.
struct FrameCounts {
  long points_in{0};              ///< pixels or points given
  long invalid{0};                ///< NaN, Inf or zero depth
  long out_of_range{0};           ///< outside the sensor's depth range
  long valid{0};                  ///< points_in - invalid - out_of_range
  long cropped{0};                ///< valid points outside the workspace crop box
  long static_removed{0};         ///< points of the learned or known static scene
  long self_removed{0};           ///< points on the robot (inside its padded link shapes)
  long obstacle_points{0};        ///< points left for the octree
  long voxels{0};                 ///< occupied voxels of those points
  long clusters{0};               ///< clusters kept (each one obstacle, or several when split)
  long split_clusters{0};         ///< of those, the concave ones split into convex parts (ConcaveSplit)
  long noise_clusters{0};         ///< clusters dropped as smaller than the minimum
  long noise_voxels{0};           ///< voxels of the dropped clusters
  long voxels_after_deletion{0};  ///< over all obstacles: points given to QuickHull
  long hull_vertices{0};          ///< over all obstacles
  long workspace_pixels{0};       ///< depth frames: pixels monitored for blindness (Blindness)
  long unseen_pixels{0};          ///< depth frames: of those, the ones that show nothing of the workspace
};

/// The obstacles seen in one frame. Filled by ObstaclePipeline (which reuses its storage frame
/// after frame); read by the collision layer. Not thread-safe: octree() builds on first use.
class ObstacleSet {
 public:
  ObstacleSet();
  ~ObstacleSet();
  ObstacleSet(ObstacleSet&&) noexcept;
  ObstacleSet& operator=(ObstacleSet&&) noexcept;
  ObstacleSet(const ObstacleSet&) = delete;
  ObstacleSet& operator=(const ObstacleSet&) = delete;

  double timestamp_s{0.0};    ///< time of the frame, seconds (as given by the caller)
  double resolution_m{0.0};   ///< voxel edge length, metres
  double hull_margin_m{0.0};  ///< inflation to add to the hulls to cover the voxels (0: hulls already do)
  FrameStatus status{FrameStatus::kBadInput};  ///< outcome of the frame
  /// Share of the workspace's pixels that the frame does not show (Blindness::fraction); NaN when not
  /// computed (point clouds, frames rejected before).
  double blind_fraction{std::numeric_limits<double>::quiet_NaN()};
  StageTimings timings;             ///< per-stage wall-clock times
  FrameCounts counts;               ///< per-stage counts
  std::vector<Obstacle> obstacles;  ///< one per kept cluster
  std::vector<VoxelKey> voxels;     ///< every obstacle voxel, cluster by cluster

  /// The voxels of obstacle `o`.
  [[nodiscard]] std::span<const VoxelKey> voxels_of(const Obstacle& o) const {
    return {voxels.data() + o.first_voxel, static_cast<std::size_t>(o.voxel_count)};
  }

  /// OctoMap octree of `voxels` at `resolution_m` (its occupied leaves are exactly `voxels`), built
  /// on the first call after a frame (endpoint updates, lazy, no ray casting) and kept until the
  /// next frame. Built only when needed (path checking), so the hull path never waits for it.
  [[nodiscard]] std::shared_ptr<const octomap::OcTree> octree() const;
  /// Seconds the last octree() build took (0 when not built for this frame).
  [[nodiscard]] double octree_build_s() const { return octree_build_s_; }
  /// Drops the cached octree and gives the set a new frame_id(); called by every writer of a new frame
  /// (the pipeline, add_voxel_obstacle, the obstacle sweep).
  void invalidate_octree();
  /// Identifies the frame the set holds: unique in the process, new for every constructed set and after every
  /// invalidate_octree(); kept by a move. The controller tells frames apart by it, not by the set's address.
  [[nodiscard]] std::uint64_t frame_id() const { return frame_id_; }

 private:
  std::uint64_t frame_id_;
  mutable std::shared_ptr<const octomap::OcTree> octree_;
  mutable double octree_build_s_{0.0};
};

}  // namespace veer::perception
