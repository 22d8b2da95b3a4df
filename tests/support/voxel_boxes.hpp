// Obstacles as grid-aligned boxes of whole voxels, so that the union of the voxel cubes, its convex
// hull and the box shape are the same set: three independent descriptions of one obstacle.
#pragma once

#include <Eigen/Core>
#include <span>

#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_set.hpp"

namespace veer::test {

/// An axis-aligned box of whole voxels: keys [lo, hi] inclusive, world extent from the voxel grid.
struct VoxelBox {
  Eigen::Vector3i lo;
  Eigen::Vector3i hi;

  /// Lowest corner of the box (world frame, m) in a grid of resolution r (m).
  [[nodiscard]] Eigen::Vector3d min_W(double r) const;
  /// Highest corner of the box (world frame, m) in a grid of resolution r (m).
  [[nodiscard]] Eigen::Vector3d max_W(double r) const;
  /// The box as a placed shape (world frame).
  [[nodiscard]] geometry::PlacedShape shape(double r) const;
};

/// The voxel box containing the world box [min_W, max_W] (snapped outwards to the grid of resolution r).
[[nodiscard]] VoxelBox voxel_box(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W, double r);

/// An obstacle set (status kOk) of voxel boxes, one obstacle each, as the perception pipeline gives
/// it (perception::add_voxel_obstacle).
[[nodiscard]] perception::ObstacleSet make_obstacles(std::span<const VoxelBox> boxes, double resolution);

}  // namespace veer::test
