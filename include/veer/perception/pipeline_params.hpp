#pragma once

#include <Eigen/Geometry>
#include <limits>

#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/voxel_hull.hpp"

namespace veer::perception {

/// Settings of the obstacle pipeline (the description; fixed after construction).
struct PipelineParams {
  double resolution_m{0.02};  ///< voxel edge, metres (OctoMap resolution)
  /// Workspace crop box, world frame, metres: points outside are dropped before anything else.
  Eigen::AlignedBox3d crop_W{Eigen::Vector3d(-2.0, -2.0, -0.5), Eigen::Vector3d(2.0, 2.0, 2.5)};
  int min_cluster_voxels{5};                           ///< clusters with fewer voxels are dropped as noise
  InnerDeletion inner_deletion{InnerDeletion::kFast};  ///< method run before QuickHull
  HullMethod hull_method{HullMethod::kExact};          ///< how each cluster's hull is computed
  double self_padding_m{0.03};    ///< robot link shapes are inflated by this before removing points
  double static_padding_m{0.02};  ///< known static shapes are inflated by this
  int static_dilation_voxels{1};  ///< learned static voxels are grown by this many voxels (depth noise)
  double cloud_min_range_m{0.0};  ///< point clouds: returns nearer than this (sensor frame) are out of range
  double cloud_max_range_m{std::numeric_limits<double>::infinity()};  ///< ... and farther than this
  /// Depth frames whose blind fraction (the share of the workspace's pixels that show nothing of it,
  /// WorkspaceView) exceeds this are kBlind; 1 never. Default justified in docs/perception.md.
  double max_blind_fraction{0.3};
  /// Metres, > 0 (+infinity: never): a cluster whose hull has a point farther than this from all its voxels is
  /// split into convex parts (ConcaveSplit), so that the hull of a concave object does not cover free space.
  /// Default justified in docs/perception.md.
  double max_hull_gap_m{0.10};
  int max_hull_parts{16};       ///< parts per split cluster, >= 1 (1: never split)
  int min_hull_part_voxels{8};  ///< a piece of fewer than twice this many voxels is not cut again, >= 1

  /// Throws veer::InputError naming the field when a setting is unusable (non-positive resolution,
  /// empty or non-finite crop box, crop box beyond the octree's key range, negative padding, ...).
  void validate() const;
};

}  // namespace veer::perception
