#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "veer/perception/voxel_clustering.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// One cluster kept as an obstacle: where its voxels are and what they span.
struct ClusterSummary {
  int first_voxel{0};  ///< its voxels are kept_voxels[first_voxel, + voxel_count) (see ObstacleClusters::run)
  int voxel_count{0};  ///< occupied voxels
  Eigen::Vector3d centroid_W{Eigen::Vector3d::Zero()};  ///< mean of the voxel centres, world frame, metres
  Eigen::AlignedBox3d aabb_W;                           ///< bounding box of the voxel cubes, world frame, metres
};

/// The clusters of a frame's voxels that are obstacles: the 26-connected components
/// (VoxelClustering) of at least a minimum size, the smaller ones counted as noise. A reusable
/// workspace: allocation-free once grown to the largest frame. Not thread-safe.
class ObstacleClusters {
 public:
  /// Clusters the unique keys `voxels` (a grid of `resolution_m` metres) and keeps the components
  /// of at least `min_voxels` voxels, in the order of their first voxel in `voxels`: appends each
  /// one's voxels (breadth-first from that voxel) to `kept_voxels` and summarises it.
  void run(std::span<const VoxelKey> voxels, int min_voxels, double resolution_m, std::vector<VoxelKey>& kept_voxels);

  /// The kept clusters of the last run().
  [[nodiscard]] std::span<const ClusterSummary> clusters() const { return clusters_; }
  /// Components of the last run() dropped as smaller than the minimum, and their voxels.
  [[nodiscard]] long noise_clusters() const { return noise_clusters_; }
  [[nodiscard]] long noise_voxels() const { return noise_voxels_; }
  /// Drops the clusters of the last run() (for a frame that stops before clustering).
  void clear();

 private:
  VoxelClustering clustering_;
  std::vector<ClusterSummary> clusters_;
  long noise_clusters_{0};
  long noise_voxels_{0};
};

}  // namespace veer::perception
