#pragma once
// The warm query of a cylinder whose cached closest point is on a rim (or whose cached feature is a
// single vertex): the cached feature re-solved at the new poses and proven by one support call, with
// none of GJK's general bookkeeping. Part of the distance kernel, not API: installed only because the
// templated distance() includes it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "veer/geometry/detail/cylinder_step.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/distance_result.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// The warm query in one step, when A's core is a cylinder and the cache holds what the cylinder
/// step stores: one cylinder point (all of the cache's A points equal, on a rim when there are
/// several) against 1-3 points of B. The cylinder step's exact pair for those points of B at the new
/// poses (cylinder_step_on_rim, or the cylinder's closest point to a lone vertex) is GJK's v; one
/// support call along -v proves it with GJK's duality gap, exactly as the general loop's first
/// iteration would. Writes the result to `r` and updates the cache when that proof holds and the
/// pair is separated by more than the tolerance; false (r, cache and hints untouched) otherwise, and
/// the caller runs the general query.
template <SupportMap A, SupportMap B>
bool warm_rim_query(const A& a, const B& b, const MinkowskiDifference<A, B>& md, const Eigen::Isometry3d& X_WA,
                    const DistanceOptions& options, DistanceCache& cache, DistanceResult& r) {
  if constexpr (!HasRim<A>) {
    return false;
  } else {
    const int m = cache.count;
    if (m < 1 || m > 3) return false;
    const Eigen::Vector3d& a0 = cache.a[0];
    for (int k = 1; k < m; ++k) {
      if (cache.a[k] != a0) return false;
    }
    const Rim rim = a.rim();
    std::array<Eigen::Vector3d, 4> q;  // the cached points of B, A's frame
    for (int k = 0; k < m; ++k) q[k] = md.to_a(cache.b[k]);
    Eigen::Vector3d p_cyl;
    SimplexSolution feature;
    if (m == 1) {
      p_cyl = closest_point_of_cylinder(rim, q[0]);
      if (p_cyl == q[0]) return false;  // inside: the cores overlap
      feature.count = 1;
      feature.lambda[0] = 1.0;
      feature.v = q[0] - p_cyl;
    } else {
      if (a0.z() != rim.half_length && a0.z() != -rim.half_length) return false;
      if (!(a0.x() != 0.0 || a0.y() != 0.0)) return false;
      // From the cached rim point's angle (its direction over the radius is already unit).
      const RimPair rc =
          cylinder_step_on_rim(rim.radius, a0.z(), q, m, Eigen::Vector2d(a0.x(), a0.y()) * (1.0 / rim.radius));
      p_cyl = rc.p_rim;
      feature = rc.feature;
    }
    // GJK's v for the new simplex (p_cyl - the feature's vertices): from p_cyl to the feature's point.
    const Eigen::Vector3d v = -feature.v;
    const double vv = v.squaredNorm();
    const double v_norm = std::sqrt(vv);
    const double abs_tol = options.absolute_tolerance;
    if (!(v_norm > abs_tol)) return false;  // contact: the general query decides
    int hint_a = cache.hint_a;
    int hint_b = cache.hint_b;
    const SupportPoint p = md.support_near(-v, hint_a, hint_b);
    // As in distance(): the lower bound along v, and the duality gap along it.
    const double lower = p.w.dot(v) / v_norm;
    const double margin = a.margin() + b.margin();
    if (lower - margin > options.cutoff) return false;
    const double tolerance = std::max(abs_tol, options.relative_tolerance * v_norm);
    if (!(v_norm - lower <= tolerance)) return false;

    const int count = std::min(feature.count, 3);
    std::array<Eigen::Vector3d, 3> b_points;
    for (int k = 0; k < count; ++k) b_points[k] = cache.b[feature.index[k]];
    cache.count = count;
    for (int k = 0; k < count; ++k) {
      cache.a[k] = p_cyl;
      cache.b[k] = b_points[k];
    }
    cache.hint_a = hint_a;
    cache.hint_b = hint_b;

    r.iterations = 1;
    r.penetration_iterations = 0;
    const Eigen::Vector3d normal = v * (-1.0 / v_norm);  // from A towards B
    const Eigen::Vector3d p_B = p_cyl - v;
    r.p_WA = X_WA * (a.margin() == 0.0 ? p_cyl : Eigen::Vector3d(p_cyl + a.margin() * normal));
    r.p_WB = X_WA * (b.margin() == 0.0 ? p_B : Eigen::Vector3d(p_B - b.margin() * normal));
    r.normal_W = X_WA.linear() * normal;
    r.upper_bound = v_norm - margin;
    r.lower_bound = std::max(lower, 0.0) - margin;
    r.distance = r.upper_bound;
    if (std::abs(r.distance) <= tolerance) {
      r.status = DistanceStatus::kTouching;
    } else {
      r.status = r.distance > 0.0 ? DistanceStatus::kSeparated : DistanceStatus::kPenetrating;
    }
    return true;
  }
}

}  // namespace veer::geometry::detail
