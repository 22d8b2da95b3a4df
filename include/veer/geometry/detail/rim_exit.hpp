#pragma once
// The rim exit of a penetration: when a polytope leaves a cylinder through an end-disc rim across
// one of its edges, the depth is proven from that edge alone, without EPA. Part of the distance
// kernel, not API: installed only because the templated distance() includes it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// A proven lower bound of the penetration depth of a cylinder and a segment, and the direction in
/// which the segment leaves the cylinder at that depth.
struct SegmentDepth {
  bool valid{false};  ///< false: no bound (an end inside the cylinder, the segment misses it, ...)
  double lower{0.0};  ///< metres: every translation shorter than this leaves the segment meeting the cylinder
  Eigen::Vector3d direction{Eigen::Vector3d::UnitZ()};  ///< unit, cylinder frame: where the bound is met
};

/// Lower bound of the penetration depth of the solid cylinder {x² + y² <= radius², |z| <= half_length}
/// and the segment [v1, v2] (cylinder frame), min over unit u of h_C(u) + max(-u·v1, -u·v2), when
/// both ends lie outside the cylinder and each end's nearest cylinder point lies behind it along the
/// segment (the segment runs through the cylinder from end to end).
///
/// Why it holds: on the half of the directions with u·(v2 - v1) >= 0 the function is h_C(u) - u·v1,
/// the support function of the cylinder moved by -v1, whose critical points on the sphere are v1's
/// nearest-point direction (negative value; excluded from this half by the condition on the ends)
/// and directions along which a chord of the cylinder runs back to v1 (values of at least
/// 2 min(radius, half_length)); the same for v2 on the other half. Elsewhere the minimum is on the
/// great circle u ⊥ v2 - v1 between the halves, where the function is the depth of the segment's
/// projection (a point) in the cylinder's projection across the segment: a rectangle capped by the
/// two rims' half-ellipses, whose distance from the point is taken from each piece in closed form
/// (the ellipses by Eberly's method; a point below a cap's centre line is reflected across it,
/// which brings it no nearer to the cap).
[[nodiscard]] SegmentDepth cylinder_segment_depth(double radius, double half_length, const Eigen::Vector3d& v1,
                                                  const Eigen::Vector3d& v2);

/// Penetration depth of overlapping cores when A's core is a cylinder, B is a polytope and B leaves
/// A across an edge of B's face `face` (the face exit's candidate) through a rim; false (r untouched)
/// otherwise.
///
/// Lower bound: an edge of B is a subset of B, so the depth is at least the segment depth of each of
/// the face's three edges (cylinder_segment_depth); the best is taken. Upper bound: the support of
/// A ⊖ B along that bound's direction (one support call). Where the two meet within `tolerance` the
/// depth is proven without EPA.
template <SupportMap A, SupportMap B>
bool rim_exit(const A& a, const ConvexPolytope& polytope, const MinkowskiDifference<A, B>& md, int face,
              double tolerance, int& hint_a, int& hint_b, PenetrationResult& r) {
  const Rim rim = a.rim();
  const auto triangles = polytope.triangles();
  if (face < 0 || face >= static_cast<int>(triangles.size())) return false;
  const auto& t = triangles[face];
  const auto vertices = polytope.vertices();
  SegmentDepth best;
  for (int k = 0; k < 3; ++k) {
    const SegmentDepth edge =
        cylinder_segment_depth(rim.radius, rim.half_length, md.to_a(vertices[t[k]]), md.to_a(vertices[t[(k + 1) % 3]]));
    if (edge.valid && (!best.valid || edge.lower > best.lower)) best = edge;
  }
  if (!best.valid || !(best.lower > 0.0)) return false;
  const Eigen::Vector3d& u = best.direction;
  const SupportPoint top = md.support(u, hint_a, hint_b);
  const double reach = u.dot(top.w);
  if (!(reach - best.lower <= tolerance)) return false;
  r.outcome = PenetrationResult::Outcome::kConverged;
  r.depth = best.lower;
  r.depth_upper = std::max(reach, best.lower);
  r.normal = u;
  r.p_A = top.a;
  r.p_B = top.a - best.lower * u;
  r.iterations = 1;
  return true;
}

}  // namespace veer::geometry::detail
