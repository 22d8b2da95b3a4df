#include "veer/perception/cluster_deletion.hpp"

namespace veer::perception {

void ClusterDeletion::clear() {
  survivors_.clear();
  offsets_.assign(1, 0);
}

void ClusterDeletion::run(std::span<const VoxelKey> voxels, std::span<const ClusterSummary> clusters) {
  clear();
  for (const ClusterSummary& cluster : clusters) {
    const std::span<const VoxelKey> members =
        voxels.subspan(static_cast<std::size_t>(cluster.first_voxel), static_cast<std::size_t>(cluster.voxel_count));
    delete_inner_voxels(method_, members, fast_, cluster_survivors_);
    survivors_.insert(survivors_.end(), cluster_survivors_.begin(), cluster_survivors_.end());
    offsets_.push_back(static_cast<int>(survivors_.size()));
  }
}

}  // namespace veer::perception
