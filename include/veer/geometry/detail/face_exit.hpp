#pragma once
// The face exit of a penetration: when a cylinder reaches into a small polytope through one of its
// faces, the depth is proven from that face's plane and one point, without EPA. Part of the distance
// kernel, not API: installed only because the templated distance() includes it.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/detail/rim_exit.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// The polytope of a polytope map, inflated or not (the kernel works on cores; margins are added
/// by the caller).
inline const ConvexPolytope& core_polytope(const PolytopeSupport& b) { return *b.polytope; }
inline const ConvexPolytope& core_polytope(const Inflated<PolytopeSupport>& b) { return *b.core.polytope; }

/// Penetration depth of overlapping cores when A's core is a cylinder, B is a polytope and the
/// cylinder leaves B through one face; false (r untouched) otherwise.
///
/// Upper bound: for B's face F (outward normal n), translating B by -n separates the cores after
/// h_A(-n) + offset(F), the support of A ⊖ B along -n (one support call). The candidate is the face
/// with the smallest such value that a descent over the faces from B's vertex `start` finds (closed-form
/// cylinder support, no support call). Lower bound: B must move so that every point of A leaves
/// B's interior, so the depth is at least the distance from any point q of A inside B to B's
/// surface, the smallest distance of q from a face plane (q inside a convex polytope). For q, the
/// cylinder's point deepest along -n: when the nearest plane to q is F's, the two bounds meet. The
/// planes around F (the likeliest to be nearer) are checked first, then every plane.
// Not inlined: distance() stays as lean on its hot (separated, warm) paths as without it.
template <SupportMap A, SupportMap B>
[[gnu::noinline]] bool face_exit(const A& a, const B& b, const MinkowskiDifference<A, B>& md, double tolerance,
                                 int start, int& hint_a, int& hint_b, PenetrationResult& r) {
  if constexpr (!HasRim<A> || !requires { core_polytope(b); }) {
    return false;
  } else {
    const ConvexPolytope& polytope = core_polytope(b);
    const auto planes = polytope.face_planes();
    const auto triangles = polytope.triangles();
    if (planes.empty()) return false;
    const Rim rim = a.rim();
    // The cylinder in B's frame: its axis and centre.
    const Eigen::Isometry3d X_AB = md.pose_of_b();
    const Eigen::Vector3d axis = X_AB.linear().row(2).transpose();
    const Eigen::Vector3d centre = -(X_AB.linear().transpose() * X_AB.translation());
    // How far A reaches past a face's plane, by the closed-form support of the cylinder.
    auto reach_past = [&](int f) {
      const Eigen::Vector3d& n = planes[f].normal;
      if (!(n.squaredNorm() > 0.0)) return double{INFINITY};  // degenerate triangle
      const double s = n.dot(axis);
      return planes[f].offset - n.dot(centre) + rim.radius * std::sqrt(std::max(0.0, 1.0 - s * s)) +
             rim.half_length * std::abs(s);
    };
    // Descent over the faces: from the faces around `start` to a face none of whose corners' faces
    // A reaches deeper past. Each move strictly decreases the reach: it ends.
    int best = -1;
    double best_reach = INFINITY;
    for (int f : polytope.triangles_around(start >= 0 && start < polytope.vertex_count() ? start : 0)) {
      const double reach = reach_past(f);
      if (reach < best_reach) best_reach = reach, best = f;
    }
    if (best < 0) return false;
    for (int from = -1; from != best;) {
      from = best;
      for (int corner : triangles[from]) {
        for (int f : polytope.triangles_around(corner)) {
          const double reach = reach_past(f);
          if (reach < best_reach) best_reach = reach, best = f;
        }
      }
    }
    // The proven upper bound along that face's inward normal, and A's deepest point q (A's frame).
    const Eigen::Vector3d u = -(X_AB.linear() * planes[best].normal);
    const SupportPoint top = md.support(u, hint_a, hint_b);
    const double upper = u.dot(top.w);
    const Eigen::Vector3d q = md.to_b(top.a);
    // Where the face's bound is not met, A may leave B across one of the face's edges through a rim.
    auto or_rim_exit = [&] { return rim_exit(a, polytope, md, best, tolerance, hint_a, hint_b, r); };
    // q's distance from B's surface, the planes around the face first (a nearer one rules it out).
    for (int corner : triangles[best]) {
      for (int f : polytope.triangles_around(corner)) {
        if (!(upper - (planes[f].offset - planes[f].normal.dot(q)) <= tolerance)) return or_rim_exit();
      }
    }
    // Every plane: the nearest one's distance (positive: q strictly inside B).
    const double lower = polytope.plane_clearance(q, upper - tolerance);
    if (!(upper - lower <= tolerance) || !(lower > 0.0)) return or_rim_exit();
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
