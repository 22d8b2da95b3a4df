#pragma once
// The lateral exit of a penetration: when the other shape leaves a cylinder sideways, its depth is
// that of one point and needs no EPA. Part of the distance kernel, not API: installed only because
// the templated distance() includes it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "veer/geometry/detail/gjk_simplex.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/distance_result.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry {

template <SupportMap A, SupportMap B>
DistanceResult distance(const A& a, const Eigen::Isometry3d& X_WA, const B& b, const Eigen::Isometry3d& X_WB,
                        const DistanceOptions& options, DistanceCache& cache);

namespace detail {

/// True when A's core is a cylinder and a point of B in the simplex lies strictly inside it: the
/// cores then overlap (a cheap proof, tried before GJK iterates). False for every other A.
template <SupportMap A>
bool point_of_b_inside_a(const A& a, const GjkSimplex& s) {
  if constexpr (!HasRim<A>) {
    return false;
  } else {
    const Rim rim = a.rim();
    for (int k = 0; k < s.n; ++k) {
      const Eigen::Vector3d q = s.a[k] - s.w[k];  // B's point, A's frame
      if (q.x() * q.x() + q.y() * q.y() < rim.radius * rim.radius && std::abs(q.z()) < rim.half_length) return true;
    }
    return false;
  }
}

/// Penetration depth of overlapping cores when A's core is a cylinder and B leaves it sideways
/// (perpendicular to the axis), proven without EPA; false (r untouched) otherwise.
///
/// Lower bound: B must at least move its every point out of A, so the depth is at least the distance
/// from any point p of B inside A to A's surface, min(radius - |p_xy|, half_length - |p_z|). The point
/// of B nearest to A's axis segment (a GJK distance query of that segment against B) is the deepest
/// sideways. Upper bound: the support of A ⊖ B along that point's radial direction u. When the two
/// meet within `tolerance` the exit is along u and the depth is proven; otherwise (B leaves through a
/// rim or an end disc, or the axis pierces B) EPA decides.
// Not inlined: distance() stays as lean on its hot (separated, warm) paths as without it.
template <SupportMap A, SupportMap B>
[[gnu::noinline]] bool lateral_exit(const A& a, const B& b, const MinkowskiDifference<A, B>& md, double tolerance,
                                    int& hint_a, int& hint_b, PenetrationResult& r) {
  if constexpr (!HasRim<A>) {
    return false;
  } else {
    const Rim rim = a.rim();
    DistanceOptions options;
    options.absolute_tolerance = 0.25 * tolerance;  // the rest of the tolerance is the certificate's
    options.cutoff = rim.radius;                    // farther from the axis, no point of B is inside A
    DistanceCache cache;
    cache.hint_b = hint_b;
    // B's core (without its margin, which the caller adds): its witness must be a point of the core.
    const auto& core = [&b]() -> const auto& {
      if constexpr (requires { b.core; }) {
        return b.core;
      } else {
        return b;
      }
    }
    ();
    if (core.margin() != 0.0) return false;
    const DistanceResult axis =
        distance(SegmentSupport{rim.half_length}, Eigen::Isometry3d::Identity(), core, md.pose_of_b(), options, cache);
    if (!(axis.distance > 0.0)) return false;  // the axis touches or pierces B (or the query failed)
    // Both witnesses are in A's frame (the segment sits at A's origin). B's is a convex combination
    // of B's support points, so a point of B whatever the accuracy of the query.
    const Eigen::Vector3d p = axis.p_WB;
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double side = rim.radius - rho;
    const double end = rim.half_length - std::abs(p.z());
    if (!(side > 0.0) || !(side <= end) || std::abs(axis.p_WA.z()) >= rim.half_length) return false;
    const Eigen::Vector3d u(p.x() / rho, p.y() / rho, 0.0);
    const SupportPoint top = md.support(u, hint_a, hint_b);
    const double reach = u.dot(top.w);
    if (!(reach - side <= tolerance)) return false;
    r.outcome = PenetrationResult::Outcome::kConverged;
    r.depth = side;
    r.depth_upper = std::max(reach, side);
    r.normal = u;
    r.p_B = p;
    r.p_A = Eigen::Vector3d(rim.radius * u.x(), rim.radius * u.y(), p.z());
    r.iterations = axis.iterations + 1;
    return true;
  }
}

}  // namespace detail
}  // namespace veer::geometry
