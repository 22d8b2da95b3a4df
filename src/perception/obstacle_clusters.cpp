#include "veer/perception/obstacle_clusters.hpp"

#include "voxel_extent.hpp"

namespace veer::perception {

void ObstacleClusters::clear() {
  clusters_.clear();
  noise_clusters_ = 0;
  noise_voxels_ = 0;
}

void ObstacleClusters::run(std::span<const VoxelKey> voxels, int min_voxels, double resolution_m,
                           std::vector<VoxelKey>& kept_voxels) {
  clear();
  clustering_.run(voxels);
  for (int k = 0; k < clustering_.cluster_count(); ++k) {
    const auto members = clustering_.cluster(k);
    if (static_cast<int>(members.size()) < min_voxels) {
      ++noise_clusters_;
      noise_voxels_ += static_cast<long>(members.size());
      continue;
    }
    const int first = static_cast<int>(kept_voxels.size());
    for (int i : members) kept_voxels.push_back(voxels[i]);
    const std::span<const VoxelKey> kept(kept_voxels.data() + first, members.size());
    const detail::VoxelExtent extent = detail::voxel_extent(kept, resolution_m);
    clusters_.push_back({first, static_cast<int>(members.size()), extent.centroid_W, extent.aabb_W});
  }
}

}  // namespace veer::perception
