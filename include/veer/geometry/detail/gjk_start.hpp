#pragma once
// How a cold GJK query picks its first simplex: from the shapes' spines, projected support pairs
// and a polytope's nearest-feature walk. Part of the distance kernel, not API: installed only
// because the templated distance() includes it.

#include <Eigen/Core>
#include <array>

#include "veer/geometry/detail/cylinder_step.hpp"
#include "veer/geometry/detail/gjk_simplex.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/segment_pair.hpp"
#include "veer/geometry/detail/simplex.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

// A cold start's first point of A ⊖ B moved closer to the origin: the point of A nearest to B's
// support point (when A's core has a closest point in closed form), then the point of B nearest to
// that (likewise). Any pair of points of the two shapes is a valid GJK start, and the nearest pair
// to one vertex points along the final normal far better than a pair of support points: 15-20 %
// fewer iterations on a cylinder against a hull.
// A move to within `contact` metres of the origin is not made: the shapes then touch or overlap,
// and EPA needs GJK's own support points to start from.
template <SupportMap A, SupportMap B>
void project_first_point(const A& a, const B& b, const MinkowskiDifference<A, B>& md, double contact, GjkSimplex& s) {
  const double contact_sq = contact * contact;
  if constexpr (HasClosestPoint<A>) {
    const Eigen::Vector3d q = s.a[0] - s.w[0];  // B's point, A's frame
    const Eigen::Vector3d p = a.closest_point(q);
    const Eigen::Vector3d w = p - q;
    const double ww = w.squaredNorm();
    if (ww < s.w[0].squaredNorm() && ww > contact_sq) {
      s.a[0] = p;
      s.w[0] = w;
    }
  }
  if constexpr (HasClosestPoint<B>) {
    const Eigen::Vector3d p = b.closest_point(md.to_b(s.a[0]));
    const SupportPoint moved = md.rebuild(s.a[0], p);
    const double ww = moved.w.squaredNorm();
    if (ww < s.w[0].squaredNorm() && ww > contact_sq) {
      s.b[0] = p;
      s.w[0] = moved.w;
    }
  }
}

// A cold start's first point when one shape's core has a closed-form closest point and the other
// a nearest-feature walk (a cylinder, box or segment against a polytope): the first shape's point
// nearest to the second's spine point, paired with the second's vertex towards the first from its
// direction table, with no support search. walk_first_point then moves the second shape's point to
// its feature nearest to that point, and the cylinder step the first's to match. Against a support
// pair moved by project_first_point this saves a hull climb and, on the benchmark scene, 4-13 % of
// the iterations on hulls of 128 vertices and more (as many at 32). False (nothing pushed) when no
// pairing applies or the spine point lies inside the other shape (the cores may overlap: GJK's own
// start is kept).
template <SupportMap A, SupportMap B>
bool start_from_spines(const A& a, const B& b, const MinkowskiDifference<A, B>& md, const SegmentPairClosest& spines,
                       int& hint_a, int& hint_b, GjkSimplex& s) {
  const Eigen::Vector3d d = spines.q - spines.p;  // A's frame, from A's spine towards B's
  if constexpr (HasClosestPoint<A> && HasNearestFeature<B>) {
    const Eigen::Vector3d p = a.closest_point(spines.q);
    if (p == spines.q) return false;
    s.push(md.rebuild(p, start_support(b, -md.direction_to_b(d), hint_b)));
    return true;
  } else if constexpr (HasClosestPoint<B> && HasNearestFeature<A>) {
    const Eigen::Vector3d q = md.to_b(spines.p);
    const Eigen::Vector3d p = b.closest_point(q);
    if (p == q) return false;
    s.push(md.rebuild(start_support(a, d, hint_a), p));
    return true;
  } else {
    return false;
  }
}

// After the first point: the feature of a polytope nearest to the other shape's point (a local walk
// from the polytope's hint) replaces the lone vertex, and the cylinder step (when one shape is a
// cylinder) moves that shape's point to match. Any such pairs are points of A ⊖ B, so the start
// stays valid, and it is often the exact answer. The walk solved the feature in the polytope's frame;
// the simplex is its rigid image, so the weights carry over. The feature is taken only when strictly
// closer to the origin and not within `contact`; the cylinder step is tried either way (the first
// point need not be the nearest pair for its vertex). Sets the polytope's hint to a vertex of the
// feature and returns true when the simplex moved.
template <SupportMap A, SupportMap B>
bool walk_first_point(const A& a, const B& b, const MinkowskiDifference<A, B>& md, double contact, int& hint_a,
                      int& hint_b, GjkSimplex& s, SimplexSolution& sol, CylinderStepMemo& memo) {
  std::array<SupportPoint, 3> walked;
  NearestFeature f;
  if constexpr (HasNearestFeature<B>) {
    f = b.nearest_feature(md.to_b(s.a[0]), hint_b);
    for (int k = 0; k < f.count; ++k) walked[k] = md.rebuild(s.a[0], f.point[k]);
  } else if constexpr (HasNearestFeature<A>) {
    f = a.nearest_feature(md.to_a(s.b[0]), hint_a);
    for (int k = 0; k < f.count; ++k) walked[k] = md.rebuild(f.point[k], s.b[0]);
  } else {
    return false;
  }
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int k = 0; k < f.count; ++k) v += f.weight[k] * walked[k].w;
  const double vv = v.squaredNorm();
  const bool moved = vv < sol.v.squaredNorm() && vv > contact * contact;
  if (moved) {
    s.n = 0;
    sol.count = f.count;
    for (int k = 0; k < f.count; ++k) {
      s.push(walked[k]);
      sol.index[k] = k;
      sol.lambda[k] = f.weight[k];
    }
    sol.v = v;
  }
  return try_cylinder_step(a, b, md, s, sol, memo) || moved;
}

}  // namespace veer::geometry::detail
