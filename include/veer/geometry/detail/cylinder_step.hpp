#pragma once
// GJK's cylinder step: the exact closest pair of a cylinder core and the other shape's feature in
// the simplex, on an end-disc rim or on the lateral surface. Part of the distance kernel, not API:
// installed only because the templated distance() includes it.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

#include "veer/geometry/detail/gjk_simplex.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/simplex.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// Closest pair between an end-disc rim of a cylinder and a small convex feature of another shape.
struct RimPair {
  Eigen::Vector3d p_rim{Eigen::Vector3d::Zero()};  ///< point of the rim circle (cylinder frame, metres)
  /// The feature's point closest to p_rim: sub-simplex of the input points (indices, weights) and
  /// `feature.v` = that point minus p_rim (cylinder frame, metres).
  SimplexSolution feature;
  double distance_sq{0.0};  ///< |feature.v|^2 (m^2)
  int evaluations{0};       ///< closest-point evaluations made (angle steps + 1)
};

/// The cylinder step on one rim: the pair of points closest to each other on the circle
/// {(r cos t, r sin t, z)} (an end-disc rim of a cylinder along local z, all in the cylinder's frame)
/// and on the convex hull of q[0 .. count), count 1..3 (a vertex, edge or triangle of the other
/// shape), by Halley steps on the rim angle t (Newton's where a start is poor) from `theta0`
/// (radians), and closed-form jumps where a vertex or the triangle's interior is the closest part. The squared distance
/// g(t) from the rim point to the hull is C1 with g'(t) = 2 D·P'(t) and, on a fixed active sub-feature, g''(t) = 2
/// (P'ᵀ(I - J)P' + D·P''), where D is the rim point minus its closest hull point and J the projection onto that
/// sub-feature's tangent space. Converges at least quadratically where the rim is the closest feature of its cylinder;
/// returns the closest pair evaluated (always a pair of true points of both sets; a caller that
/// needs optimality verifies it, as GJK does with its duality gap).
[[nodiscard]] RimPair cylinder_step_on_rim(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                                           double theta0);
/// As above, with the start angle given as a direction in the disc's plane: `u` = (cos t, sin t)
/// up to a positive factor (zero: the +x direction). No trigonometry (the form GJK calls).
[[nodiscard]] RimPair cylinder_step_on_rim(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                                           Eigen::Vector2d u);

/// The cylinder step on the lateral surface: the point of the lateral surface of the cylinder
/// {x² + y² = radius², |z| <= half_length} (local
/// frame, metres) that faces the convex hull of q[0 .. count) (count 1..3, cylinder frame) across the
/// axis: when the closest points of the cylinder and the hull lie on the lateral surface, the
/// shortest vector between them is perpendicular to the axis, so their distance is that of the
/// hull's projection on the xy plane from the disc of the cylinder's cross-section, i.e. the
/// projection's distance from the axis minus the radius (closed form). Writes the lateral point
/// above the projection's closest point (z clamped to the cylinder) to `p_side` and returns true;
/// false when the projection reaches into the cross-section (no lateral gap to close).
[[nodiscard]] bool cylinder_step_on_side(double radius, double half_length, const std::array<Eigen::Vector3d, 4>& q,
                                         int count, Eigen::Vector3d& p_side);

// The cylinder step's bookkeeping within one query: the other shape's point set it tried last (the
// exact answer for a set does not change, so a set is not tried twice in a row) and a bound on the
// number of tries.
struct CylinderStepMemo {
  std::array<Eigen::Vector3d, 3> last;
  int last_count{0};
  int tries{0};

  bool same_as_last(const std::array<Eigen::Vector3d, 3>& set, int count) const {
    if (tries == 0 || count != last_count) return false;
    for (int i = 0; i < count; ++i) {
      bool found = false;
      for (int j = 0; j < count; ++j) found = found || last[j] == set[i];
      if (!found) return false;
    }
    return true;
  }
};

// GJK's cylinder step. GJK approaches a point of a cylinder's curved surface only linearly (its
// support points are rim points, whose chords close in on the closest point). When one shape's core
// is a cylinder, the other shape's distinct points in the simplex (up to 3) span a vertex, edge or
// triangle F of that shape; if F is the other shape's closest feature, the closest pair of the
// cylinder and F is found directly: on one end-disc rim (every cylinder point in the simplex lies
// on the same rim) by cylinder_step_on_rim(), or on the lateral surface (the simplex spans both rims)
// by cylinder_step_on_side(). The simplex is replaced by (cylinder point - F's vertices), re-solved,
// when that is strictly closer to the origin: a valid GJK state (points of A ⊖ B whose closest
// point is v), so the next support call either proves convergence (GJK's own duality gap, nothing
// is taken on trust) or continues plain GJK from a better v. Returns true when replaced.
// `sol.count == 0` means the simplex is not solved yet (a warm start): any pair the step finds is
// then taken, as its simplex is as valid a start as the cached one.
template <bool kRimIsA, SupportMap A, SupportMap B>
bool cylinder_step(const Rim& rim, const MinkowskiDifference<A, B>& md, GjkSimplex& s, SimplexSolution& sol,
                   CylinderStepMemo& memo) {
  // Bounded work per query. Near-touching queries on large hulls need 9-16 tries (one per feature
  // GJK passes on the way); with fewer, the rest of the query falls back to GJK's linear approach.
  constexpr int kMaxTries = 16;
  if (memo.tries >= kMaxTries || s.n > 3) return false;
  const std::array<Eigen::Vector3d, 4>& cyl = kRimIsA ? s.a : s.b;
  const std::array<Eigen::Vector3d, 4>& other = kRimIsA ? s.b : s.a;
  // One rim: every cylinder point has the same end-disc z. Otherwise (both rims, or points an
  // earlier lateral step placed) the lateral surface is the candidate.
  const double z = cyl[0].z();
  bool one_rim = z == rim.half_length || z == -rim.half_length;
  for (int k = 1; k < s.n; ++k) one_rim = one_rim && cyl[k].z() == z;
  // The other shape's distinct points (in its own frame) and the same in the cylinder's frame.
  std::array<Eigen::Vector3d, 3> set;
  std::array<Eigen::Vector3d, 4> q;
  int m = 0;
  for (int k = 0; k < s.n; ++k) {
    bool repeated = false;
    for (int j = 0; j < m; ++j) repeated = repeated || set[j] == other[k];
    if (repeated) continue;
    set[m] = other[k];
    // In A's frame B's point is a - w (as w = a - b_A): no rotation needed.
    q[m] = kRimIsA ? Eigen::Vector3d(s.a[k] - s.w[k]) : md.to_b(other[k]);
    ++m;
  }
  if (memo.same_as_last(set, m)) return false;
  memo.last = set;
  memo.last_count = m;
  ++memo.tries;
  Eigen::Vector3d p_cyl;    // the cylinder's candidate closest point, its own frame
  SimplexSolution feature;  // closest point of F to p_cyl, over q[k] - p_cyl
  if (m == 1) {
    // A single vertex: the cylinder's nearest point in closed form (it may lie on a rim, the lateral
    // surface or an end disc).
    p_cyl = closest_point_of_cylinder(rim, q[0]);
    // Inside: the shapes overlap, and EPA needs GJK's own support points to start from.
    if (p_cyl == q[0]) return false;
    feature.count = 1;
    feature.index = {0, 0, 0, 0};
    feature.lambda = {1.0, 0.0, 0.0, 0.0};
    feature.v = q[0] - p_cyl;
  } else if (one_rim) {
    // Start the rim search from the angle of the current witness on the rim.
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < sol.count; ++k) p += sol.lambda[k] * cyl[sol.index[k]];
    if (sol.count == 0 || (p.x() == 0.0 && p.y() == 0.0)) p = cyl[0];
    // Over the radius: a rim point's direction is then already unit (the search skips a root).
    const RimPair rc = cylinder_step_on_rim(rim.radius, z, q, m, Eigen::Vector2d(p.x(), p.y()) * (1.0 / rim.radius));
    p_cyl = rc.p_rim;
    feature = rc.feature;
  } else {
    if (!cylinder_step_on_side(rim.radius, rim.half_length, q, m, p_cyl)) return false;
    if (p_cyl.z() == rim.half_length || p_cyl.z() == -rim.half_length) {
      // The lateral point was clamped to an end: the closest point is on that rim (the lateral
      // answer is only a start there), and the rim search from it is exact.
      const RimPair rc = cylinder_step_on_rim(rim.radius, p_cyl.z(), q, m, Eigen::Vector2d(p_cyl.x(), p_cyl.y()));
      p_cyl = rc.p_rim;
      feature = rc.feature;
    } else {
      std::array<Eigen::Vector3d, 4> w;
      for (int k = 0; k < m; ++k) w[k] = q[k] - p_cyl;
      feature = closest_point_to_origin(w, m);
    }
  }
  const double vv = sol.count == 0 ? INFINITY : sol.v.squaredNorm();
  if (!(feature.v.squaredNorm() < vv)) return false;
  // The new simplex's points, built apart from `s` (which stays valid if the step is refused).
  std::array<Eigen::Vector3d, 4> next_w;
  std::array<int, 3> from{0, 0, 0};  // index of each new point's vertex in `set`
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const int count = std::min(feature.count, 3);
  for (int k = 0; k < count; ++k) {
    from[k] = feature.index[k];
    if constexpr (kRimIsA) {
      next_w[k] = p_cyl - q[from[k]];
    } else {
      next_w[k] = set[from[k]] - md.to_a(p_cyl);
    }
    v += feature.lambda[k] * next_w[k];
  }
  // Rounding (B's side is rotated back) may undo a marginal gain: keep GJK's strict decrease.
  if (!(v.squaredNorm() < vv)) return false;
  std::array<Eigen::Vector3d, 4>& s_cyl = kRimIsA ? s.a : s.b;
  std::array<Eigen::Vector3d, 4>& s_other = kRimIsA ? s.b : s.a;
  for (int k = 0; k < count; ++k) {
    s.w[k] = next_w[k];
    s_cyl[k] = p_cyl;
    s_other[k] = set[from[k]];
  }
  s.n = count;
  sol.count = s.n;
  sol.index = {0, 1, 2, 3};
  sol.lambda = feature.lambda;
  sol.v = v;
  return true;
}

// Tries the cylinder step on whichever shape is a cylinder (A first); true when it replaced the
// simplex.
template <SupportMap A, SupportMap B>
bool try_cylinder_step(const A& a, const B& b, const MinkowskiDifference<A, B>& md, GjkSimplex& s, SimplexSolution& sol,
                       CylinderStepMemo& memo) {
  if constexpr (HasRim<A>) {
    if (cylinder_step<true>(a.rim(), md, s, sol, memo)) return true;
  }
  if constexpr (HasRim<B>) return cylinder_step<false>(b.rim(), md, s, sol, memo);
  return false;
}

}  // namespace veer::geometry::detail
