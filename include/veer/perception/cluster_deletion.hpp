#pragma once

#include <span>
#include <vector>

#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/obstacle_clusters.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// Inner-voxel deletion of every cluster of a frame by one method: the voxels each cluster gives
/// to its hull, kept until the next run(). A reusable workspace: allocation-free once grown to the
/// largest frame (kFast and kNone; kPaper's std::multimap allocates). Not thread-safe.
class ClusterDeletion {
 public:
  explicit ClusterDeletion(InnerDeletion method) : method_(method) {}

  /// Deletes the inner voxels of each of `clusters`, whose voxels are `voxels`[first_voxel, +
  /// voxel_count) (unique keys), replacing the survivors of the last run().
  void run(std::span<const VoxelKey> voxels, std::span<const ClusterSummary> clusters);
  /// Drops the survivors of the last run().
  void clear();

  /// Survivors of cluster `c` of the last run() (the order of the method: see InnerDeletion).
  [[nodiscard]] std::span<const VoxelKey> survivors(int c) const {
    return {survivors_.data() + offsets_[c], static_cast<std::size_t>(offsets_[c + 1] - offsets_[c])};
  }
  /// Survivors over all clusters of the last run().
  [[nodiscard]] long survivor_count() const { return static_cast<long>(survivors_.size()); }

 private:
  InnerDeletion method_;
  InnerVoxelDeletion fast_;
  std::vector<VoxelKey> cluster_survivors_;  // one cluster's, before they are appended
  std::vector<VoxelKey> survivors_;
  std::vector<int> offsets_{0};
};

}  // namespace veer::perception
