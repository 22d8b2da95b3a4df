#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/shape_filter.hpp"
#include "veer/perception/voxel_clustering.hpp"
#include "veer/perception/voxel_hull.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// When a cluster's convex hull is far larger than its voxels (a V-shaped bar, a bent arm), and into how many
/// parts it may be split.
struct SplitOptions {
  /// Metres, > 0: a cluster is concave when a point of its hull (a triangle's centroid or an edge's midpoint) lies
  /// farther than this from every voxel cube of the cluster; +infinity never splits.
  double max_gap_m{std::numeric_limits<double>::infinity()};
  int max_parts{16};       ///< at most this many parts per cluster (>= 1); beyond it the last ranges stay whole
  int min_part_voxels{8};  ///< a range of fewer than twice this many voxels is not split further
  /// World frame, metres: the sensor's position. A far hull point counts only where the sensor sees it as free
  /// space: no voxel of the cluster, grown by one voxel (holes in a seen surface are no window), lies between them. A
  /// single view shows the front of a solid object, whose hull closes over the unseen (occupied) back: that is not a
  /// concavity. None: every far hull point counts.
  std::optional<Eigen::Vector3d> viewpoint_W{};
  /// Shapes between the sensor and the cluster that hide it too (the robot's links, whose points were removed);
  /// referenced, may be null.
  const ShapeFilter* hiding{nullptr};
};

/// One part of a split cluster: a range of the cluster's (reordered) voxels and its hull.
struct ClusterPart {
  geometry::ConvexPolytope hull_W;                      ///< contains every voxel cube of the part
  int first_voxel{0};                                   ///< offset into the cluster's voxel span
  int voxel_count{0};                                   ///< voxels of the part
  int survivors{0};                                     ///< voxels left by inner-voxel deletion (given to QuickHull)
  Eigen::Vector3d centroid_W{Eigen::Vector3d::Zero()};  ///< mean of the voxel centres
  Eigen::AlignedBox3d aabb_W;                           ///< bounding box of the voxel cubes
  bool hull_fallback{false};                            ///< QuickHull failed: the hull is the part's box
};

/// Splits concave clusters into parts whose hulls hug their voxels, so that a hull no longer covers free space the
/// arm may use. A concave range is cut in two by the plane through its centroid normal to its principal axis; each
/// half is split again into its 26-connected components; every piece is judged again, up to
/// SplitOptions::max_parts. Every voxel belongs to exactly one part and every part's hull contains its voxel cubes,
/// so the union of the hulls still contains the cluster. Deterministic. A reusable workspace. Not thread-safe.
class ConcaveSplit {
 public:
  ConcaveSplit(InnerDeletion deletion, HullMethod hull_method);

  /// Whether a point of `hull` lies farther than options.max_gap_m from every voxel cube of `voxels` (a grid of
  /// `resolution_m` metres) and, with a viewpoint, is seen free from it past the voxels of `occluders` (the whole
  /// cluster `voxels` belong to). False for an infinite gap or empty voxels.
  [[nodiscard]] bool concave(const geometry::ConvexPolytope& hull, std::span<const VoxelKey> voxels,
                             std::span<const VoxelKey> occluders, double resolution_m, const SplitOptions& options);

  /// Splits the cluster `voxels` (unique keys, a grid of `resolution_m` metres; reordered in place so that each
  /// part is a contiguous range), found concave(), into `parts` (replaced): the cluster is cut at once, its pieces
  /// are cut again while they are concave. One part (the whole cluster) when there is nothing to cut along.
  void run(std::span<VoxelKey> voxels, double resolution_m, const SplitOptions& options,
           std::vector<ClusterPart>& parts);

 private:
  struct Range {
    int first;
    int count;
  };
  // Cuts range `r` at its principal plane and appends its halves' connected components to `pending_`; false when
  // the cut leaves one side empty (nothing to split along).
  bool cut(std::span<VoxelKey> voxels, Range r, double resolution_m);
  // concave() with the occluders of the last set_occluders().
  bool judge(const geometry::ConvexPolytope& hull, std::span<const VoxelKey> voxels, double resolution_m,
             const SplitOptions& options);
  void set_occluders(std::span<const VoxelKey> occluders, double resolution_m);
  // Whether a voxel of the occluders (grown by one voxel) or a hiding shape lies on the segment from p to the
  // viewpoint.
  [[nodiscard]] bool occluded(const Eigen::Vector3d& p, const SplitOptions& options, double resolution_m) const;
  // The part of range `r` with its hull (its box when QuickHull fails).
  ClusterPart make_part(std::span<const VoxelKey> voxels, Range r, double resolution_m);

  InnerDeletion deletion_;
  HullMethod hull_method_;
  InnerVoxelDeletion fast_deletion_;
  VoxelClustering clustering_;
  std::vector<VoxelKey> survivors_;
  std::vector<VoxelKey> scratch_;
  std::vector<Range> pending_;
  std::vector<std::pair<std::uint64_t, int>> cells_;  // (coarse cell, voxel index), sorted: the gap search
  std::vector<Eigen::Vector3d> samples_;
  std::vector<std::uint64_t> occluders_;  // packed keys of the cluster grown by one voxel, sorted
  Eigen::AlignedBox3d occluder_box_;      // their cubes' bounding box
};

}  // namespace veer::perception
