#include "voxel_extent.hpp"

namespace veer::perception::detail {

VoxelExtent voxel_extent(std::span<const VoxelKey> voxels, double resolution_m) {
  VoxelExtent extent;
  for (const VoxelKey& v : voxels) {
    const Eigen::Vector3d centre = voxel_centre(v, resolution_m);
    extent.centroid_W += centre;
    extent.aabb_W.extend(centre);
  }
  extent.centroid_W /= static_cast<double>(voxels.size());
  // The box of the centres, grown by half a voxel: the box of the cubes.
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * resolution_m);
  extent.aabb_W = Eigen::AlignedBox3d(extent.aabb_W.min() - half, extent.aabb_W.max() + half);
  return extent;
}

}  // namespace veer::perception::detail
