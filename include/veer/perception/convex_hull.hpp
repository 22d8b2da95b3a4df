#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>

#include "veer/geometry/convex_polytope.hpp"

namespace veer::perception {

/// Convex hull of `points` by QuickHull (Qhull, reentrant libqhull_r), as a geometry-layer polytope
/// whose vertices are a subset of the input points. Degenerate input still gives the exact hull:
/// coincident points give a single vertex, collinear points a segment, coplanar points a flat
/// polygon (ring adjacency, no triangles). Throws veer::InputError on empty or non-finite input.
[[nodiscard]] geometry::ConvexPolytope convex_hull(std::span<const Eigen::Vector3d> points);

/// convex_hull() for per-frame code: never throws. Nothing when `points` is empty, a point is not finite
/// or Qhull fails.
[[nodiscard]] std::optional<geometry::ConvexPolytope> try_convex_hull(std::span<const Eigen::Vector3d> points);

}  // namespace veer::perception
