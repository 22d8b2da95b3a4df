#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "veer/perception/voxel_key.hpp"

namespace veer::perception::detail {

// How voxel_hull_candidates() finds line extremes and unique corners: grids and a bitmap over the
// voxels' bounding box, or sorting (any voxel set); kAuto picks by the box's size. Both give the
// same corners in the same order (tested).
enum class CandidateSearch { kAuto, kDense, kSorted };

// perception::voxel_hull_candidates() with the search chosen.
int voxel_hull_candidates(std::span<const VoxelKey> voxels, std::vector<Eigen::Vector3d>& corners,
                          CandidateSearch search);

}  // namespace veer::perception::detail
