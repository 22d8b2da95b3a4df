#pragma once

#include <span>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// Convex hull (world frame, metres) of the union of the voxel cubes `voxels` of a grid of
/// `resolution` metres: conservative by construction, every point of every voxel cube is inside,
/// and tight, its vertices are voxel corners. Computed as one QuickHull (Qhull) run on the
/// candidate corners of voxel_hull_candidates(), in whole voxel units until the final scaling, so
/// the hull is computed exactly on the lattice and depends only on the union of the cubes. Always a solid (a single
/// voxel gives its cube), so line- and plane-shaped clusters are handled. `hull_points`, when given, receives the
/// number of points given to QuickHull. Throws veer::InputError on empty input.
[[nodiscard]] geometry::ConvexPolytope voxel_hull(std::span<const VoxelKey> voxels, double resolution,
                                                  int* hull_points = nullptr);

/// The voxel corners (voxel units: the cube of key k spans [k - 32768, k - 32767] per axis) that
/// can be vertices of the hull of all cube corners, into `corners` (cleared first; unique, sorted
/// by x, then y, then z). A corner qualifies only if its voxel is, along each axis, the extreme of
/// its line of voxels on that corner's side, and if it is a vertex of the 2-D hull of those
/// corners in each of its three axis planes (exact integer arithmetic). Every vertex of the hull
/// qualifies, so the hull of `corners` equals the hull of all 8 n corners. Returns the number of
/// voxels that passed the first test. O(n log n), for any voxel set.
int voxel_hull_candidates(std::span<const VoxelKey> voxels, std::vector<Eigen::Vector3d>& corners);

}  // namespace veer::perception
