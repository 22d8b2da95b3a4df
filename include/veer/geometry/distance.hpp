#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "veer/geometry/minkowski_difference.hpp"
#include "veer/geometry/penetration.hpp"
#include "veer/geometry/rim_step.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/geometry/simplex.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry {

/// How a distance query ended. Every status fills every field of DistanceResult.
enum class DistanceStatus {
  kSeparated,     ///< converged: distance > tolerance, within tolerance of the true distance
  kTouching,      ///< converged: |distance| <= tolerance
  kPenetrating,   ///< converged: distance < -tolerance is minus the penetration depth (within tolerance)
  kAboveCutoff,   ///< stopped early: lower_bound > DistanceOptions::cutoff; distance = lower_bound
  kBounded,       ///< stopped with proven bounds (iteration cap, numerical stall, EPA capacity)
  kInvalidInput,  ///< a pose is not finite: distance = lower_bound = -inf, upper_bound = +inf (fails safe)
};

/// Lower-case name of a status, as the CLI prints it ("separated", "touching", ...).
[[nodiscard]] const char* to_string(DistanceStatus status);

/// Settings of a distance query. Defaults are tuned for shapes of 1e-4 m to 1e3 m.
struct DistanceOptions {
  /// Metres. A converged query's distance is within max(absolute_tolerance, relative_tolerance *
  /// |core distance|) of the true one; core distances below it count as contact (touching or EPA).
  double absolute_tolerance{1e-9};
  double relative_tolerance{1e-12};  ///< unitless, see absolute_tolerance (covers huge scales)
  /// Metres. Stop as soon as the distance is proven to exceed this (status kAboveCutoff).
  double cutoff{std::numeric_limits<double>::infinity()};
  int max_iterations{64};  ///< GJK iterations (support calls) before stopping with kBounded
};

/// Warm-start state of one shape pair, owned by the caller (zero-initialised = cold). Holds the last
/// query's simplex as pairs of support points in each shape's own frame, which stay points of the
/// shapes when they move, so the next query restarts from them. Use one cache per (A, B) pair, in
/// the same order; warm and cold queries give the same answer within the tolerance.
struct DistanceCache {
  std::array<Eigen::Vector3d, 4> a{};  ///< support points of A's core, A's frame (metres)
  std::array<Eigen::Vector3d, 4> b{};  ///< matching support points of B's core, B's frame (metres)
  int count{0};                        ///< simplex size, 0..4; 0 = cold start
  int hint_a{-1};                      ///< A's support hint (last support vertex of a polytope), -1 = none
  int hint_b{-1};                      ///< B's support hint, -1 = none
  /// Forgets everything: the next query starts cold.
  void reset() { *this = DistanceCache{}; }
};

/// Outcome of a distance query; all points and directions are in the world frame W.
struct DistanceResult {
  DistanceStatus status{DistanceStatus::kInvalidInput};  ///< see DistanceStatus
  /// Signed distance in metres: the gap between the shapes, or minus the penetration depth.
  double distance{-std::numeric_limits<double>::infinity()};
  double lower_bound{-std::numeric_limits<double>::infinity()};  ///< metres, proven: true distance >= this
  double upper_bound{std::numeric_limits<double>::infinity()};   ///< metres, proven: true distance <= this
  Eigen::Vector3d p_WA{Eigen::Vector3d::Zero()};                 ///< witness point on A (W); on A's surface
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};  ///< witness point on B (W); distance = (p_WB - p_WA)·normal_W
  /// Unit, W: translating B along it increases the distance at rate 1 (from A towards B when apart).
  Eigen::Vector3d normal_W{Eigen::Vector3d::UnitZ()};
  int iterations{0};              ///< GJK iterations (one support call of each shape each)
  int penetration_iterations{0};  ///< EPA support calls (0 unless the cores overlap)
};

namespace detail {

// Conservative result for non-finite input: the pair counts as deeply penetrating.
inline DistanceResult invalid_input() { return DistanceResult{}; }

// GJK's simplex as parallel arrays (the sub-algorithm reads only w), compacted in place.
struct GjkSimplex {
  std::array<Eigen::Vector3d, 4> w;  // a - b, A's frame
  std::array<Eigen::Vector3d, 4> a;  // A's core support points, A's frame
  std::array<Eigen::Vector3d, 4> b;  // B's core support points, B's frame
  int n{0};

  void push(const SupportPoint& p) {
    w[n] = p.w;
    a[n] = p.a;
    b[n] = p.b;
    ++n;
  }
  void pop() { --n; }
  // The closest point to the origin and its sub-simplex (indices ascending); see
  // closest_point_to_origin for `newest_last`.
  [[nodiscard]] SimplexSolution solve(bool newest_last) const { return closest_point_to_origin(w, n, newest_last); }
  // Keeps only the sub-simplex of `sol` (compacted in place, safe as indices ascend) and re-indexes it.
  void keep(SimplexSolution& sol) {
    for (int k = 0; k < sol.count; ++k) {
      const int from = sol.index[k];
      if (from != k) {
        w[k] = w[from];
        a[k] = a[from];
        b[k] = b[from];
      }
      sol.index[k] = k;
    }
    n = sol.count;
  }
};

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
// on the same rim) by closest_rim_point(), or on the lateral surface (the simplex spans both rims)
// by closest_side_point(). The simplex is replaced by (cylinder point - F's vertices), re-solved,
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
    // Start Newton from the angle of the current witness on the rim.
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int k = 0; k < sol.count; ++k) p += sol.lambda[k] * cyl[sol.index[k]];
    if (sol.count == 0 || (p.x() == 0.0 && p.y() == 0.0)) p = cyl[0];
    const RimClosest rc = closest_rim_point(rim.radius, z, q, m, Eigen::Vector2d(p.x(), p.y()));
    p_cyl = rc.p_rim;
    feature = rc.feature;
  } else {
    if (!closest_side_point(rim.radius, rim.half_length, q, m, p_cyl)) return false;
    if (p_cyl.z() == rim.half_length || p_cyl.z() == -rim.half_length) {
      // The lateral point was clamped to an end: the closest point is on that rim (the lateral
      // answer is only a start there), and the rim search from it is exact.
      const RimClosest rc = closest_rim_point(rim.radius, p_cyl.z(), q, m, Eigen::Vector2d(p_cyl.x(), p_cyl.y()));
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

}  // namespace detail

/// Distance between two support maps placed in the world (X_WA, X_WB: poses of their frames in W)
/// by GJK (Gilbert, Johnson, Keerthi 1988) with the signed-volume sub-algorithm, and EPA when the
/// cores overlap. Margins are added in closed form. Allocation-free and never throws; reads and
/// updates `cache` (see DistanceCache).
template <SupportMap A, SupportMap B>
[[nodiscard]] DistanceResult distance(const A& a, const Eigen::Isometry3d& X_WA, const B& b,
                                      const Eigen::Isometry3d& X_WB, const DistanceOptions& options,
                                      DistanceCache& cache) {
  const MinkowskiDifference<A, B> md(a, b, X_WA, X_WB);
  if (!md.relative_pose_is_finite()) return detail::invalid_input();
  const double margin = a.margin() + b.margin();
  const double abs_tol = options.absolute_tolerance;
  const double rel_tol = options.relative_tolerance;
  int hint_a = cache.hint_a;
  int hint_b = cache.hint_b;

  detail::GjkSimplex s;
  SimplexSolution sol;
  detail::CylinderStepMemo rim_memo;
  const bool warm = cache.count >= 1 && cache.count <= 4;
  bool walked = false;  // a cold start's walk or cylinder step moved the simplex (the hint is on its feature)
  if (warm) {
    // Warm start: the stored support pairs are still points of the shapes, so their differences
    // are points of A ⊖ B at the new poses and the reduced simplex is a valid upper bound.
    for (int k = 0; k < cache.count; ++k) s.push(md.rebuild(cache.a[k], cache.b[k]));
    // A pair that moved a little has its closest points on the same features: the cylinder step
    // (when it applies) solves the cached simplex and moves it to the exact answer at once.
    sol.count = 0;
    if (!detail::try_cylinder_step(a, b, md, s, sol, rim_memo)) {
      sol = s.solve(false);
      s.keep(sol);
    }
  } else {
    const SegmentPairClosest spines = md.spine_pair();
    if (!detail::start_from_spines(a, b, md, spines, hint_a, hint_b, s)) {
      Eigen::Vector3d d = spines.q - spines.p;
      if (!(d.squaredNorm() > 0.0)) d = Eigen::Vector3d::UnitX();  // the spines meet: any direction will do
      s.push(md.support(d, hint_a, hint_b));
      detail::project_first_point(a, b, md, abs_tol, s);
    }
    sol.count = 1;
    sol.lambda[0] = 1.0;
    sol.v = s.w[0];
    walked = detail::walk_first_point(a, b, md, abs_tol, hint_a, hint_b, s, sol, rim_memo);
  }

  enum class End { kConverged, kOverlap, kCutoff, kIterationCap, kStall } end = End::kIterationCap;
  double lower = 0.0;  // proven lower bound of the core distance
  int iterations = 0;
  while (iterations < options.max_iterations) {
    const Eigen::Vector3d v = sol.v;
    const double vv = v.squaredNorm();
    const double v_norm = std::sqrt(vv);
    // Contact: |v| is the distance of a point of A ⊖ B, an upper bound of the core distance; below
    // the tolerance (or with the origin inside the tetrahedron) the cores touch or overlap and the
    // depth decides (EPA).
    if (s.n == 4 || v_norm <= abs_tol) {
      end = End::kOverlap;
      break;
    }
    // A warm start's first direction is close to the last query's last one, which the hints answered;
    // a walked cold start's is close to the normal of the feature the polytope's hint lies on.
    const SupportPoint p =
        (warm || walked) && iterations == 0 ? md.support_near(-v, hint_a, hint_b) : md.support(-v, hint_a, hint_b);
    ++iterations;
    // Lower bound: every point x of A ⊖ B satisfies x·v >= p.w·v (p is extreme along -v), so the
    // core distance is at least p.w·v / |v|.
    const double lower_along_v = p.w.dot(v) / v_norm;
    lower = std::max(lower, lower_along_v);
    // Cutoff: the proven lower bound already exceeds what the caller needs to know exactly.
    if (lower - margin > options.cutoff) {
      end = End::kCutoff;
      break;
    }
    // Convergence: the gap |v| - lower bounds the error of |v| by the tolerance. The gap along the
    // current v is used (not the best bound so far), so the reported normal -v/|v| is itself proven:
    // the shapes are separated along it by at least |v| - tolerance.
    if (v_norm - lower_along_v <= std::max(abs_tol, rel_tol * v_norm)) {
      end = End::kConverged;
      break;
    }
    // Not converged, so p.w·v < |v|^2 - tolerance·|v|: the precondition of `newest_last` holds.
    s.push(p);
    SimplexSolution next = s.solve(true);
    // Stall: GJK strictly decreases |v| in exact arithmetic; no decrease means rounding dominates.
    // On a curved surface that happens while the gap is still open (chords of a rim close in only
    // linearly), and the cylinder step with the new point may still decrease |v|: try it on a copy.
    // Otherwise keep the previous simplex: its |v| and the lower bound are still proven bounds.
    if (!(next.v.squaredNorm() < vv)) {
      detail::GjkSimplex trial = s;
      trial.keep(next);
      if (detail::try_cylinder_step(a, b, md, trial, next, rim_memo) && next.v.squaredNorm() < vv) {
        s = trial;
        sol = next;
        continue;
      }
      s.pop();
      end = End::kStall;
      break;
    }
    s.keep(next);
    sol = next;
    detail::try_cylinder_step(a, b, md, s, sol, rim_memo);
  }
  if (!sol.v.allFinite()) return detail::invalid_input();  // non-finite shape data reached the kernel
  if (end == End::kIterationCap && (s.n == 4 || sol.v.norm() <= abs_tol)) end = End::kOverlap;

  cache.count = s.n;
  for (int k = 0; k < s.n; ++k) {
    cache.a[k] = s.a[k];
    cache.b[k] = s.b[k];
  }

  DistanceResult r;
  r.iterations = iterations;
  const Eigen::Matrix3d& R_WA = X_WA.linear();
  if (end == End::kOverlap) {
    std::array<SupportPoint, 4> start;
    for (int k = 0; k < s.n; ++k) start[k] = {s.w[k], s.a[k], s.b[k]};
    const PenetrationResult pen = penetration(md, start, s.n, abs_tol, hint_a, hint_b);
    cache.hint_a = hint_a;
    cache.hint_b = hint_b;
    r.penetration_iterations = pen.iterations;
    // The grown shapes overlap by the core depth plus both margins along the same normal.
    const Eigen::Vector3d p_A = pen.p_A + a.margin() * pen.normal;
    const Eigen::Vector3d p_B = pen.p_B - b.margin() * pen.normal;
    r.distance = -(pen.depth + margin);
    r.lower_bound = -(pen.depth_upper + margin);
    r.upper_bound = r.distance;
    r.p_WA = X_WA * p_A;
    r.p_WB = X_WA * p_B;
    r.normal_W = R_WA * pen.normal;
    const bool exact = pen.outcome != PenetrationResult::Outcome::kStopped;
    if (!exact) {
      r.status = DistanceStatus::kBounded;
    } else if (-r.distance <= abs_tol) {
      r.status = DistanceStatus::kTouching;
    } else {
      r.status = DistanceStatus::kPenetrating;
    }
    return r;
  }
  cache.hint_a = hint_a;
  cache.hint_b = hint_b;

  // Separated cores: witnesses from the barycentric weights, grown by the margins along the normal.
  const double v_norm = sol.v.norm();
  const Eigen::Vector3d normal = -sol.v / v_norm;  // from A towards B
  Eigen::Vector3d p_A = Eigen::Vector3d::Zero();
  for (int k = 0; k < s.n; ++k) p_A += sol.lambda[k] * s.a[k];
  const Eigen::Vector3d p_B = p_A - sol.v;
  // (Margins are often zero and known at compile time: x + 0 * n is not folded away for doubles.)
  r.p_WA = X_WA * (a.margin() == 0.0 ? p_A : Eigen::Vector3d(p_A + a.margin() * normal));
  r.p_WB = X_WA * (b.margin() == 0.0 ? p_B : Eigen::Vector3d(p_B - b.margin() * normal));
  r.normal_W = R_WA * normal;
  r.upper_bound = v_norm - margin;
  r.lower_bound = lower - margin;
  r.distance = r.upper_bound;
  const double tolerance = std::max(abs_tol, rel_tol * v_norm);
  if (end == End::kCutoff) {
    r.status = DistanceStatus::kAboveCutoff;
    r.distance = r.lower_bound;  // conservative: the true distance is at least this
  } else if (v_norm - lower > tolerance) {
    r.status = DistanceStatus::kBounded;
  } else if (std::abs(r.distance) <= tolerance) {
    r.status = DistanceStatus::kTouching;
  } else {
    r.status = r.distance > 0.0 ? DistanceStatus::kSeparated : DistanceStatus::kPenetrating;
  }
  return r;
}

/// Distance between two placed shapes (each grown by its `margin`): dispatches once on the shape
/// types, then runs the templated kernel above. Never throws: validate the shapes where they enter
/// the program (see validate()); non-finite poses give kInvalidInput.
[[nodiscard]] DistanceResult distance(const PlacedShape& a, const PlacedShape& b, const DistanceOptions& options,
                                      DistanceCache& cache);

}  // namespace veer::geometry
