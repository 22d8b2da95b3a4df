#pragma once
// The end exit of a penetration: when the other shape leaves a cylinder through an end disc, its
// depth is that of one point and needs no EPA. Part of the distance kernel, not API: installed only
// because the templated distance() includes it.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// Penetration depth of overlapping cores when A's core is a cylinder and B leaves it along the axis
/// through the end disc on the side of `start` (a point of B's core, B's frame), proven without EPA;
/// false (r untouched) otherwise.
///
/// Upper bound: the support of A ⊖ B along the axis towards that end (one support call), which is
/// how far B's point p farthest the other way lies below the end disc. Lower bound: B must move its
/// every point out of A, so the depth is at least p's distance from A's surface,
/// min(radius - |p_xy|, half_length - |p_z|). The two meet when p is nearer to that end disc than to
/// the lateral surface.
// Not inlined: distance() stays as lean on its hot (separated, warm) paths as without it.
template <SupportMap A, SupportMap B>
[[gnu::noinline]] bool end_exit(const A& a, const MinkowskiDifference<A, B>& md, const Eigen::Vector3d& start,
                                double tolerance, int& hint_a, int& hint_b, PenetrationResult& r) {
  if constexpr (!HasRim<A>) {
    return false;
  } else {
    const Rim rim = a.rim();
    const double sign = md.to_a(start).z() >= 0.0 ? 1.0 : -1.0;
    const Eigen::Vector3d u(0.0, 0.0, sign);
    const SupportPoint top = md.support(u, hint_a, hint_b);
    const double reach = u.dot(top.w);
    const Eigen::Vector3d p = top.a - top.w;  // B's point, A's frame
    const double side = rim.radius - std::hypot(p.x(), p.y());
    const double lower = std::min({side, rim.half_length - sign * p.z(), rim.half_length + sign * p.z()});
    if (!(lower > 0.0) || !(reach - lower <= tolerance)) return false;
    r.outcome = PenetrationResult::Outcome::kConverged;
    r.depth = lower;
    r.depth_upper = std::max(reach, lower);
    r.normal = u;
    r.p_B = p;
    r.p_A = Eigen::Vector3d(p.x(), p.y(), sign * rim.half_length);
    r.iterations = 1;
    return true;
  }
}

}  // namespace veer::geometry::detail
