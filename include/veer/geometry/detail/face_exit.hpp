#pragma once
// The face exit of a penetration: when a cylinder reaches into a small polytope through one of its
// faces, the depth is proven from that face's plane and one point, without EPA. Part of the distance
// kernel, not API: installed only because the templated distance() includes it.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// Largest polytope (triangles) the face exit scans: its two passes over every face plane cost
/// less than the EPA they replace on small hulls only.
inline constexpr int kFaceExitMaxFaces = 128;

/// The polytope of a polytope map, inflated or not (the kernel works on cores; margins are added
/// by the caller).
inline const ConvexPolytope& core_polytope(const PolytopeSupport& b) { return *b.polytope; }
inline const ConvexPolytope& core_polytope(const Inflated<PolytopeSupport>& b) { return *b.core.polytope; }

/// Penetration depth of overlapping cores when A's core is a cylinder, B is a polytope of at most
/// kFaceExitMaxFaces triangles and the cylinder leaves B through one face; false (r untouched) otherwise.
///
/// Upper bound: for B's face F (outward normal n), translating B by -n separates the cores after
/// h_A(-n) + offset(F), the support of A ⊖ B along -n (one support call). The face with the
/// smallest such value is the candidate. Lower bound: B must move so that every point of A leaves
/// B's interior, so the depth is at least the distance from any point q of A inside B to B's
/// surface, the smallest distance of q from a face plane (q inside a convex polytope). For q, the
/// cylinder's point deepest along -n: when the nearest plane to q is F's, the two bounds meet.
// Not inlined: distance() stays as lean on its hot (separated, warm) paths as without it.
template <SupportMap A, SupportMap B>
[[gnu::noinline]] bool face_exit(const A& a, const B& b, const MinkowskiDifference<A, B>& md, double tolerance,
                                 int& hint_a, int& hint_b, PenetrationResult& r) {
  if constexpr (!HasRim<A> || !requires { core_polytope(b); }) {
    return false;
  } else {
    const auto planes = core_polytope(b).face_planes();
    if (planes.empty() || planes.size() > static_cast<std::size_t>(kFaceExitMaxFaces)) return false;
    const Rim rim = a.rim();
    // The cylinder in B's frame: its axis and centre.
    const Eigen::Isometry3d X_AB = md.pose_of_b();
    const Eigen::Vector3d axis = X_AB.linear().row(2).transpose();
    const Eigen::Vector3d centre = -(X_AB.linear().transpose() * X_AB.translation());
    // Pass 1: the face whose plane A reaches deepest past, by the closed-form support of the cylinder.
    int best = -1;
    double best_reach = INFINITY;
    for (std::size_t f = 0; f < planes.size(); ++f) {
      const Eigen::Vector3d& n = planes[f].normal;
      const double s = n.dot(axis);
      const double reach = planes[f].offset - n.dot(centre) + rim.radius * std::sqrt(std::max(0.0, 1.0 - s * s)) +
                           rim.half_length * std::abs(s);
      if (reach < best_reach && n.squaredNorm() > 0.0) {
        best_reach = reach;
        best = static_cast<int>(f);
      }
    }
    if (best < 0) return false;
    // The proven upper bound along that face's inward normal, and A's deepest point q (A's frame).
    const Eigen::Vector3d u = -(X_AB.linear() * planes[best].normal);
    const SupportPoint top = md.support(u, hint_a, hint_b);
    const double upper = u.dot(top.w);
    // Pass 2: q's distance from B's surface, stopping at the first plane that rules the face out.
    const Eigen::Vector3d q = md.to_b(top.a);
    double lower = INFINITY;
    for (const auto& plane : planes) {
      lower = std::min(lower, plane.offset - plane.normal.dot(q));
      if (!(upper - lower <= tolerance)) return false;
    }
    if (!(lower > 0.0)) return false;  // q not strictly inside B: no overlap proven
    r.outcome = PenetrationResult::Outcome::kConverged;
    r.depth = lower;
    r.depth_upper = std::max(upper, lower);
    r.normal = u;
    r.p_A = top.a;
    r.p_B = top.a - lower * u;
    r.iterations = 1;
    return true;
  }
}

}  // namespace veer::geometry::detail
