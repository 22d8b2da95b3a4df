#pragma once

#include <array>
#include <optional>
#include <span>

#include "veer/geometry/convex_polytope.hpp"

namespace veer::perception::detail {

// Exact convex hull of integer points (QuickHull on 64-bit integers: no rounding anywhere), every
// component within [-65536, 65536]. The vertices are exactly the extreme points (points inside a
// face or an edge of the hull are not vertices), scaled by `scale`; the faces are triangles,
// coplanar ones included, counter-clockwise seen from outside. Points must be unique. Returns
// nothing when the points do not span 3-D (or, never expected, when the construction finds its
// own state inconsistent), so the caller can fall back to another method.
std::optional<geometry::ConvexPolytope> lattice_hull(std::span<const std::array<int, 3>> points, double scale);

}  // namespace veer::perception::detail
