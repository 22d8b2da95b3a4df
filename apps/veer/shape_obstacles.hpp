#pragma once

#include <string>

#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace veer::cli {

/// Adds `shape` to `set` as an obstacle the way perception would see it: every voxel whose cube meets the shape
/// (conservatively: its centre within half a voxel diagonal), and the voxel hull of those, at set.resolution_m.
/// Throws veer::InputError "`where`: problem" when the shape covers no voxel, too many, or leaves the key range.
void add_shape_obstacle(const geometry::PlacedShape& shape, const std::string& where, perception::ObstacleSet& set);

}  // namespace veer::cli
