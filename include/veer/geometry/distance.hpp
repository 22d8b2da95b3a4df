#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "veer/geometry/detail/cylinder_step.hpp"
#include "veer/geometry/detail/end_exit.hpp"
#include "veer/geometry/detail/face_exit.hpp"
#include "veer/geometry/detail/gjk_simplex.hpp"
#include "veer/geometry/detail/gjk_start.hpp"
#include "veer/geometry/detail/lateral_exit.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/penetration.hpp"
#include "veer/geometry/detail/segment_pair.hpp"
#include "veer/geometry/detail/simplex.hpp"
#include "veer/geometry/detail/warm_rim_query.hpp"
#include "veer/geometry/distance_result.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry {

namespace detail {

// Conservative result for non-finite input: the pair counts as deeply penetrating.
inline DistanceResult invalid_input() { return DistanceResult{}; }

// The result of overlapping cores from their penetration depth (A's frame), grown by the margins.
inline DistanceResult penetrating_result(const PenetrationResult& pen, double margin_a, double margin_b, double abs_tol,
                                         const Eigen::Isometry3d& X_WA, int iterations) {
  DistanceResult r;
  r.iterations = iterations;
  r.penetration_iterations = pen.iterations;
  // The grown shapes overlap by the core depth plus both margins along the same normal.
  const Eigen::Vector3d p_A = pen.p_A + margin_a * pen.normal;
  const Eigen::Vector3d p_B = pen.p_B - margin_b * pen.normal;
  const double margin = margin_a + margin_b;
  r.distance = -(pen.depth + margin);
  r.lower_bound = -(pen.depth_upper + margin);
  r.upper_bound = r.distance;
  r.p_WA = X_WA * p_A;
  r.p_WB = X_WA * p_B;
  r.normal_W = X_WA.linear() * pen.normal;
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

// Stores the simplex and hints of a query in its cache.
inline void store(const GjkSimplex& s, int hint_a, int hint_b, DistanceCache& cache) {
  cache.count = s.n;
  for (int k = 0; k < s.n; ++k) {
    cache.a[k] = s.a[k];
    cache.b[k] = s.b[k];
  }
  cache.hint_a = hint_a;
  cache.hint_b = hint_b;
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
  const detail::MinkowskiDifference<A, B> md(a, b, X_WA, X_WB);
  if (!md.relative_pose_is_finite()) return detail::invalid_input();
  const double margin = a.margin() + b.margin();
  const double abs_tol = options.absolute_tolerance;
  const double rel_tol = options.relative_tolerance;
  int hint_a = cache.hint_a;
  int hint_b = cache.hint_b;

  detail::GjkSimplex s;
  detail::SimplexSolution sol;
  detail::CylinderStepMemo cylinder_memo;
  const bool warm = cache.count >= 1 && cache.count <= 4;
  bool walked = false;          // a cold start's walk or cylinder step moved the simplex (the hint is on its feature)
  bool lateral_failed = false;  // the lateral and face exits were tried before GJK iterated, and did not apply
  if (warm) {
    // The common warm query (a cylinder's cached rim point or vertex pair, proven at once) without
    // the general loop's bookkeeping; the same computation as the steps below.
    DistanceResult done;
    if (detail::warm_rim_query(a, b, md, X_WA, options, cache, done)) return done;
    // Warm start: the stored support pairs are still points of the shapes, so their differences
    // are points of A ⊖ B at the new poses and the reduced simplex is a valid upper bound.
    for (int k = 0; k < cache.count; ++k) s.push(md.rebuild(cache.a[k], cache.b[k]));
    // A pair that moved a little has its closest points on the same features: the cylinder step
    // (when it applies) solves the cached simplex and moves it to the exact answer at once.
    sol.count = 0;
    if (!detail::try_cylinder_step(a, b, md, s, sol, cylinder_memo)) {
      sol = s.solve(false);
      s.keep(sol);
    }
  } else {
    const detail::SegmentPairClosest spines = md.spine_pair();
    if (!detail::start_from_spines(a, b, md, spines, hint_a, hint_b, s)) {
      Eigen::Vector3d d = spines.q - spines.p;
      if (!(d.squaredNorm() > 0.0)) d = Eigen::Vector3d::UnitX();  // the spines meet: any direction will do
      s.push(md.support(d, hint_a, hint_b));
      detail::project_first_point(a, b, md, abs_tol, s);
    }
    sol.count = 1;
    sol.lambda[0] = 1.0;
    sol.v = s.w[0];
    // A point of B inside A's core proves that the cores overlap before GJK iterates. Where B then
    // leaves A sideways (or A leaves a polytope B through a face), the lateral (face) exit proves the
    // depth at once, and GJK's iterations towards a tetrahedron around the origin (which only EPA
    // needs) are saved. Tried on the first point before the walk (which only GJK needs), then on the
    // walked simplex.
    auto try_exits = [&](int near_contact) {
      lateral_failed = true;  // unless it returns at once
      detail::PenetrationResult pen;
      if (detail::lateral_exit(a, b, md, s.b[0], abs_tol, hint_a, hint_b, pen) ||
          detail::face_exit(a, b, md, abs_tol, near_contact, hint_a, hint_b, pen) ||
          detail::end_exit(a, md, s.b[0], abs_tol, hint_a, hint_b, pen)) {
        detail::store(s, hint_a, hint_b, cache);
        return std::optional(detail::penetrating_result(pen, a.margin(), b.margin(), abs_tol, X_WA, 0));
      }
      return std::optional<DistanceResult>();
    };
    // (The lateral exit moves the hint away from the contact: the face exit starts from a copy, and
    // the walk from the hint as it was.)
    if (detail::point_of_b_inside_a(a, s)) {
      const int start_hint = hint_b;
      if (auto exited = try_exits(hint_b)) return *exited;
      hint_b = start_hint;
    }
    walked = detail::walk_first_point(a, b, md, abs_tol, hint_a, hint_b, s, sol, cylinder_memo);
    if (!lateral_failed && detail::point_of_b_inside_a(a, s)) {
      if (auto exited = try_exits(hint_b)) return *exited;
    }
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
    const detail::SupportPoint p =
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
    detail::SimplexSolution next = s.solve(true);
    // Stall: GJK strictly decreases |v| in exact arithmetic; no decrease means rounding dominates.
    // On a curved surface that happens while the gap is still open (chords of a rim close in only
    // linearly), and the cylinder step with the new point may still decrease |v|: try it on a copy.
    // Otherwise keep the previous simplex: its |v| and the lower bound are still proven bounds.
    if (!(next.v.squaredNorm() < vv)) {
      detail::GjkSimplex trial = s;
      trial.keep(next);
      if (detail::try_cylinder_step(a, b, md, trial, next, cylinder_memo) && next.v.squaredNorm() < vv) {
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
    detail::try_cylinder_step(a, b, md, s, sol, cylinder_memo);
  }
  if (!sol.v.allFinite()) return detail::invalid_input();  // non-finite shape data reached the kernel
  if (end == End::kIterationCap && (s.n == 4 || sol.v.norm() <= abs_tol)) end = End::kOverlap;

  if (end == End::kOverlap) {
    std::array<detail::SupportPoint, 4> start;
    for (int k = 0; k < s.n; ++k) start[k] = {s.w[k], s.a[k], s.b[k]};
    detail::store(s, hint_a, hint_b, cache);
    detail::PenetrationResult pen;
    const int near_contact = hint_b;  // GJK's last vertex (the lateral exit moves the hint away)
    if (lateral_failed || !(detail::lateral_exit(a, b, md, s.b[0], abs_tol, hint_a, hint_b, pen) ||
                            detail::face_exit(a, b, md, abs_tol, near_contact, hint_a, hint_b, pen) ||
                            detail::end_exit(a, md, s.b[0], abs_tol, hint_a, hint_b, pen))) {
      pen = detail::penetration(md, start, s.n, abs_tol, hint_a, hint_b);
    }
    cache.hint_a = hint_a;
    cache.hint_b = hint_b;
    return detail::penetrating_result(pen, a.margin(), b.margin(), abs_tol, X_WA, iterations);
  }
  detail::store(s, hint_a, hint_b, cache);

  DistanceResult r;
  r.iterations = iterations;
  const Eigen::Matrix3d& R_WA = X_WA.linear();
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

// The kernel for a cylinder against a polytope (the path checker's and monitor's most common pair)
// is compiled once, in the library's small translation unit (distance.cpp): there GCC's inliner has
// the budget to inline the kernel's small helpers, which it stops doing in large translation units.
extern template DistanceResult distance(const CylinderSupport&, const Eigen::Isometry3d&, const PolytopeSupport&,
                                        const Eigen::Isometry3d&, const DistanceOptions&, DistanceCache&);

/// Distance between two placed shapes (each grown by its `margin`): dispatches once on the shape
/// types, then runs the templated kernel above. Never throws: validate the shapes where they enter
/// the program (see validate()); non-finite poses give kInvalidInput.
[[nodiscard]] DistanceResult distance(const PlacedShape& a, const PlacedShape& b, const DistanceOptions& options,
                                      DistanceCache& cache);

}  // namespace veer::geometry
