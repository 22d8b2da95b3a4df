#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>

#include "veer/geometry/convex_polytope.hpp"

namespace veer::perception::detail {

// QuickHull (Qhull) of `points`, which must span 3-D, with every vertex scaled by `scale` (the
// hull is computed on the points as given, so that integer coordinates stay exact). Nothing when
// Qhull fails, with its message in `error` when given.
std::optional<geometry::ConvexPolytope> try_solid_hull(std::span<const Eigen::Vector3d> points, double scale,
                                                       std::string* error = nullptr);

// try_solid_hull(), throwing veer::InputError with Qhull's message when it fails.
geometry::ConvexPolytope solid_hull(std::span<const Eigen::Vector3d> points, double scale);

}  // namespace veer::perception::detail
