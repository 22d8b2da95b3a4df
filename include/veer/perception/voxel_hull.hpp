#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// Convex hull (world frame, metres) of the union of the voxel cubes `voxels` of a grid of
/// `resolution` metres: conservative by construction, every point of every voxel cube is inside,
/// and tight, its vertices are voxel corners. Computed by one exact QuickHull on 64-bit integers
/// (no rounding; Qhull only as a fallback) on the candidate corners of voxel_hull_candidates(), in
/// whole voxel units until the final scaling, so the hull depends only on the union of the cubes
/// and its vertices are exactly the extreme corners. Always a solid (a single voxel gives its
/// cube), so line- and plane-shaped clusters are handled. `hull_points`, when given, receives the
/// number of points given to QuickHull. Throws veer::InputError on empty input.
/// How voxel_hull() computes the hull of the candidate corners; both give the same vertices (tested).
enum class HullMethod {
  kExact,  ///< QuickHull in exact integer arithmetic on the lattice corners (no facet merging; default)
  kQhull,  ///< Qhull (libqhull_r, 'Qt'), as the published method does
};

[[nodiscard]] geometry::ConvexPolytope voxel_hull(std::span<const VoxelKey> voxels, double resolution,
                                                  int* hull_points = nullptr, HullMethod method = HullMethod::kExact);

/// voxel_hull() for the per-frame path: never throws. Nothing when `voxels` is empty or QuickHull
/// fails (then box_hull() of the voxels' bounding box is the conservative stand-in).
[[nodiscard]] std::optional<geometry::ConvexPolytope> try_voxel_hull(std::span<const VoxelKey> voxels,
                                                                     double resolution,
                                                                     HullMethod method = HullMethod::kExact);

/// The box `box` (world frame) as a closed polytope: 8 corners, 12 outward triangles.
[[nodiscard]] geometry::ConvexPolytope box_hull(const Eigen::AlignedBox3d& box);

/// The voxel corners (voxel units: the cube of key k spans [k - 32768, k - 32767] per axis) that
/// can be vertices of the hull of all cube corners, into `corners` (cleared first; unique, sorted
/// by z, then x, then y). A corner qualifies only if its voxel is, along each axis, the extreme of
/// its line of voxels on that corner's side, and if it is a vertex of the 2-D hull of those
/// corners in its plane normal to z (exact integer arithmetic). Every vertex of the hull
/// qualifies, so the hull of `corners` equals the hull of all 8 n corners. Returns the number of
/// voxels that passed the first test. O(n log n) for any voxel set (by sorting); O(n) plus the
/// size of the bounding box (grids and a bitmap over it) when that box is small next to n.
int voxel_hull_candidates(std::span<const VoxelKey> voxels, std::vector<Eigen::Vector3d>& corners);

}  // namespace veer::perception
