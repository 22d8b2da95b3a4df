#pragma once
// How far a shape reaches in its own frame, and the box polytope: the bounds every layer that
// encloses or rejects shapes needs, written once.

#include <Eigen/Geometry>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/geometry/shape.hpp"

namespace veer::geometry {

/// Radius (metres) of the smallest ball centred at the origin of the shape's frame that contains
/// the shape; lets a caller reject far points with one distance test before the exact one.
[[nodiscard]] double bounding_radius(const Shape& shape);

/// Half extents (metres) of the smallest box centred at the origin of the shape's frame, along its
/// axes, that contains the shape (local z is the axis of capsules and cylinders).
[[nodiscard]] Eigen::Vector3d local_half_extents(const Shape& shape);

/// The box of half extents `half_extents` (metres, each >= 0) placed at X_WB, as a polytope of its 8
/// corners in W: corner i has bit 0 set for +x, bit 1 for +y, bit 2 for +z (in the box's frame).
[[nodiscard]] ConvexPolytope box_polytope(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_extents);

/// The axis-aligned box `box` as a polytope of exactly its 8 corners (same frame, same corner order).
[[nodiscard]] ConvexPolytope box_polytope(const Eigen::AlignedBox3d& box);

}  // namespace veer::geometry
