#pragma once
// The lateral exit of a penetration: when the other shape leaves a cylinder sideways, its depth is
// that of one point and needs no EPA. Part of the distance kernel, not API: installed only because
// the templated distance() includes it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

#include "veer/geometry/detail/gjk_simplex.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/distance_result.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry {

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

// The point of B nearest to A's axis line: GJK in the plane across the axis (A's xy plane) on B's
// shadow there, whose support along a direction of that plane is B's support along it, started from
// `start` (a point of B's core, B's frame). Writes the point (a convex combination of B's support
// points, A's frame) and returns true once the shadow's duality gap is within `tolerance`; false when
// the axis line meets B's shadow (or rounding stalls the search). `hint_b` is B's support hint, as
// everywhere; `calls` counts the support calls.
template <SupportMap Core, SupportMap A, SupportMap B>
bool nearest_to_axis(const Core& core, const MinkowskiDifference<A, B>& md, const Eigen::Vector3d& start,
                     double tolerance, int& hint_b, Eigen::Vector3d& p, int& calls) {
  // Worked in B's frame: A's x and y axes there, and the shadow of a point of B (A's x, y).
  const Eigen::Isometry3d X_AB = md.pose_of_b();
  const Eigen::Vector3d ex = X_AB.linear().row(0).transpose();
  const Eigen::Vector3d ey = X_AB.linear().row(1).transpose();
  const Eigen::Vector2d offset = X_AB.translation().head<2>();
  auto shadow = [&](const Eigen::Vector3d& b) {
    return Eigen::Vector2d(Eigen::Vector2d(ex.dot(b), ey.dot(b)) + offset);
  };
  std::array<Eigen::Vector3d, 3> q;  // the simplex's points of B (B's frame)
  std::array<Eigen::Vector2d, 3> w;  // their shadows
  std::array<double, 3> weight{1.0, 0.0, 0.0};
  q[0] = start;
  w[0] = shadow(start);
  int n = 1;
  Eigen::Vector2d v = w[0];
  constexpr int kMaxIterations = 32;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const double vv = v.squaredNorm();
    if (!(vv > 0.0)) return false;  // the axis line meets B
    // B's point lowest along v.
    ++calls;
    const Eigen::Vector3d s = core.support(-(v.x() * ex + v.y() * ey), hint_b);
    const Eigen::Vector2d s_shadow = shadow(s);
    const double sv = s_shadow.dot(v);
    // Every point of the shadow lies at least sv / |v| from the axis along v: the gap bounds |v|'s error.
    if (vv - sv <= tolerance * std::sqrt(vv)) {
      Eigen::Vector3d p_b = Eigen::Vector3d::Zero();
      for (int k = 0; k < n; ++k) p_b += weight[k] * q[k];
      p = md.to_a(p_b);
      return true;
    }
    q[n] = s;
    w[n] = s_shadow;
    ++n;
    // The shadow simplex's point closest to the origin: the best of its vertices and edges (a
    // triangle around the origin means the axis line meets B).
    if (n == 3) {
      auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
      const double ab = cross(w[0], w[1]), bc = cross(w[1], w[2]), ca = cross(w[2], w[0]);
      if ((ab >= 0.0 && bc >= 0.0 && ca >= 0.0) || (ab <= 0.0 && bc <= 0.0 && ca <= 0.0)) return false;
    }
    double best = INFINITY;
    int keep[2] = {0, 0};
    double t_best = 0.0;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const Eigen::Vector2d e = w[j] - w[i];
        const double ee = e.squaredNorm();
        const double t = ee > 0.0 ? std::clamp(-w[i].dot(e) / ee, 0.0, 1.0) : 0.0;
        const double d = (w[i] + t * e).squaredNorm();
        if (d < best) best = d, keep[0] = i, keep[1] = j, t_best = t;
      }
    }
    // Plain GJK decreases |v| strictly; no decrease means rounding dominates.
    if (!(best < vv)) return false;
    const std::array<Eigen::Vector3d, 3> old_q = q;
    const std::array<Eigen::Vector2d, 3> old_w = w;
    if (t_best <= 0.0 || t_best >= 1.0) {
      const int k = t_best <= 0.0 ? keep[0] : keep[1];
      q[0] = old_q[k], w[0] = old_w[k];
      weight = {1.0, 0.0, 0.0};
      n = 1;
      v = w[0];
    } else {
      q[0] = old_q[keep[0]], w[0] = old_w[keep[0]];
      q[1] = old_q[keep[1]], w[1] = old_w[keep[1]];
      weight = {1.0 - t_best, t_best, 0.0};
      n = 2;
      v = weight[0] * w[0] + weight[1] * w[1];
    }
  }
  return false;
}

/// Penetration depth of overlapping cores when A's core is a cylinder and B leaves it sideways
/// (perpendicular to the axis), proven without EPA; false (r untouched) otherwise.
///
/// Lower bound: B must at least move its every point out of A, so the depth is at least the distance
/// from any point p of B inside A to A's surface, min(radius - |p_xy|, half_length - |p_z|). The point
/// of B nearest to A's axis line (GJK on B's shadow across the axis from `start`, a point of B's core
/// in B's frame; nearest_to_axis) is the deepest
/// sideways. Upper bound: the support of A ⊖ B along that point's radial direction u. When the two
/// meet within `tolerance` the exit is along u and the depth is proven; otherwise (B leaves through a
/// rim or an end disc, or the axis pierces B) EPA decides.
// Not inlined: distance() stays as lean on its hot (separated, warm) paths as without it.
template <SupportMap A, SupportMap B>
[[gnu::noinline]] bool lateral_exit(const A& a, const B& b, const MinkowskiDifference<A, B>& md,
                                    const Eigen::Vector3d& start, double tolerance, int& hint_a, int& hint_b,
                                    PenetrationResult& r) {
  if constexpr (!HasRim<A>) {
    return false;
  } else {
    const Rim rim = a.rim();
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
    Eigen::Vector3d p;
    int calls = 0;
    // The rest of the tolerance is the certificate's.
    if (!nearest_to_axis(core, md, start, 0.25 * tolerance, hint_b, p, calls)) return false;
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double side = rim.radius - rho;
    const double end = rim.half_length - std::abs(p.z());
    if (!(side > 0.0) || !(side <= end)) return false;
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
    r.iterations = calls + 1;
    return true;
  }
}

}  // namespace detail
}  // namespace veer::geometry
