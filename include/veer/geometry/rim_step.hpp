#pragma once

#include <Eigen/Core>
#include <array>

#include "veer/geometry/simplex.hpp"

namespace veer::geometry {

/// Closest pair between an end-disc rim of a cylinder and a small convex feature of another shape.
struct RimClosest {
  Eigen::Vector3d p_rim{Eigen::Vector3d::Zero()};  ///< point of the rim circle (cylinder frame, metres)
  /// The feature's point closest to p_rim: sub-simplex of the input points (indices, weights) and
  /// `feature.v` = that point minus p_rim (cylinder frame, metres).
  SimplexSolution feature;
  double distance_sq{0.0};  ///< |feature.v|^2 (m^2)
  int evaluations{0};       ///< closest-point evaluations made (Newton steps + 1)
};

/// The pair of points closest to each other on the circle {(r cos t, r sin t, z)} (an end-disc rim
/// of a cylinder along local z, all in the cylinder's frame) and on the convex hull of q[0 .. count),
/// count 1..3 (a vertex, edge or triangle of the other shape), by Newton's method on the rim angle t
/// from `theta0` (radians). The squared distance g(t) from the rim point to the hull is C1 with
/// g'(t) = 2 D·P'(t) and, on a fixed active sub-feature, g''(t) = 2 (P'ᵀ(I - J)P' + D·P''), where
/// D is the rim point minus its closest hull point and J the projection onto that sub-feature's
/// tangent space. Converges quadratically where the rim is the closest feature of its cylinder;
/// returns the closest pair evaluated (always a pair of true points of both sets; a caller that
/// needs optimality verifies it, as GJK does with its duality gap).
[[nodiscard]] RimClosest closest_rim_point(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                                           double theta0);
/// As above, with the start angle given as a direction in the disc's plane: `u` = (cos t, sin t)
/// up to a positive factor (zero: the +x direction). No trigonometry (the form GJK calls).
[[nodiscard]] RimClosest closest_rim_point(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                                           Eigen::Vector2d u);

/// The point of the lateral surface of the cylinder {x² + y² = radius², |z| <= half_length} (local
/// frame, metres) that faces the convex hull of q[0 .. count) (count 1..3, cylinder frame) across the
/// axis: when the closest points of the cylinder and the hull lie on the lateral surface, the
/// shortest vector between them is perpendicular to the axis, so their distance is that of the
/// hull's projection on the xy plane from the disc of the cylinder's cross-section, i.e. the
/// projection's distance from the axis minus the radius (closed form). Writes the lateral point
/// above the projection's closest point (z clamped to the cylinder) to `p_side` and returns true;
/// false when the projection reaches into the cross-section (no lateral gap to close).
[[nodiscard]] bool closest_side_point(double radius, double half_length, const std::array<Eigen::Vector3d, 4>& q,
                                      int count, Eigen::Vector3d& p_side);

}  // namespace veer::geometry
