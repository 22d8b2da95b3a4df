#pragma once

#include <Eigen/Geometry>
#include <span>

#include "veer/perception/voxel_key.hpp"

namespace veer::perception::detail {

/// Where a set of voxels is and what it spans, world frame, metres.
struct VoxelExtent {
  Eigen::Vector3d centroid_W{Eigen::Vector3d::Zero()};  ///< mean of the voxel centres
  Eigen::AlignedBox3d aabb_W;                           ///< bounding box of the voxel cubes
};

/// The extent of the non-empty `voxels` of a grid of `resolution_m` metres: centres summed in the order of
/// `voxels`, the box of the centres grown by half a voxel. Every obstacle and part gets its figures from here, so
/// the same voxels in the same order give the same floating-point results wherever they are summarised.
[[nodiscard]] VoxelExtent voxel_extent(std::span<const VoxelKey> voxels, double resolution_m);

}  // namespace veer::perception::detail
