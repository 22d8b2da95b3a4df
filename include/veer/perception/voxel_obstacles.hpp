#pragma once

#include <span>

#include "veer/perception/obstacle_set.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// Appends to `set` one obstacle made of the occupied voxels `voxels` (unique keys of one cluster in
/// the grid of set.resolution_m), exactly as ObstaclePipeline gives a cluster it kept: the keys are
/// appended to set.voxels in the given order, the centroid is the mean of the voxel centres, the box
/// bounds the voxel cubes, the hull is voxel_hull() (exact method) of the voxels left by inner-voxel
/// deletion (fast method), and set.counts (voxels, clusters, voxels_after_deletion, hull_vertices)
/// grow accordingly. Connectivity and the pipeline's minimum cluster size are not checked: the
/// caller decides what one obstacle is; set.status is left as it is. Drops the set's cached octree. Set-up code
/// (allocates); throws veer::InputError naming the problem when `voxels` is empty or holds a key twice, or when
/// set.resolution_m is not positive.
void add_voxel_obstacle(std::span<const VoxelKey> voxels, ObstacleSet& set);

}  // namespace veer::perception
