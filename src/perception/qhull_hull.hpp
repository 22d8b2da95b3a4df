#pragma once

#include <Eigen/Core>
#include <span>

#include "veer/geometry/convex_polytope.hpp"

namespace veer::perception::detail {

// QuickHull (Qhull) of `points`, which must span 3-D, with every vertex scaled by `scale` (the
// hull is computed on the points as given, so that integer coordinates stay exact). Throws
// veer::InputError when Qhull fails.
geometry::ConvexPolytope solid_hull(std::span<const Eigen::Vector3d> points, double scale);

}  // namespace veer::perception::detail
