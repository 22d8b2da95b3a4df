#pragma once
// The Spine type of the SupportMap concept (support_map.hpp), kept apart so that ConvexPolytope
// can return one without including the support maps. Include support_map.hpp or
// convex_polytope.hpp, not this header.

#include <Eigen/Core>

namespace veer::geometry {

/// A segment from `a` to `b` (local frame, metres; a = b for a point) along the length of a core:
/// the core's axis, or the polytope's (ConvexPolytope::spine()). A cold GJK query first looks along
/// the shortest vector between the two shapes' spines: for elongated shapes (links, forearms) that is
/// far closer to the final separating direction than the vector between their centres.
struct Spine {
  Eigen::Vector3d a{Eigen::Vector3d::Zero()};  ///< one end
  Eigen::Vector3d b{Eigen::Vector3d::Zero()};  ///< the other end
};

}  // namespace veer::geometry
