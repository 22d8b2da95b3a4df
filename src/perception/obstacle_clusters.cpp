#include "veer/perception/obstacle_clusters.hpp"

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
    ClusterSummary summary{static_cast<int>(kept_voxels.size()), static_cast<int>(members.size()),
                           Eigen::Vector3d::Zero(), Eigen::AlignedBox3d()};
    for (int i : members) {
      const VoxelKey& v = voxels[i];
      kept_voxels.push_back(v);
      const Eigen::Vector3d centre = voxel_centre(v, resolution_m);
      summary.centroid_W += centre;
      summary.aabb_W.extend(centre);
    }
    summary.centroid_W /= static_cast<double>(members.size());
    // The box of the centres, grown by half a voxel: the box of the cubes.
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * resolution_m);
    summary.aabb_W = Eigen::AlignedBox3d(summary.aabb_W.min() - half, summary.aabb_W.max() + half);
    clusters_.push_back(summary);
  }
}

}  // namespace veer::perception
