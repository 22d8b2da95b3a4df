#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "veer/geometry/detail/epa_polytope.hpp"
#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/simplex.hpp"

namespace veer::geometry::detail {

/// Capacity of the expanding polytope (vertices); a closed triangulated polytope of V vertices has
/// 2V - 4 faces. 128 vertices reach 1e-9 m on round shapes of the sizes veer is tuned for.
inline constexpr int kPenetrationMaxVertices = 128;
/// Face capacity of the expanding polytope.
inline constexpr int kPenetrationMaxFaces = 2 * kPenetrationMaxVertices;

/// Penetration depth of two overlapping cores (EPA), in A's frame.
struct PenetrationResult {
  /// How the expansion ended.
  enum class Outcome {
    kConverged,  ///< depth_upper - depth <= tolerance
    kFlat,       ///< the difference has no volume within the tolerance (e.g. crossing segment cores): depth 0
    kStopped,    ///< capacity reached or a degenerate face: depth is only bounded by [depth, depth_upper]
  };
  Outcome outcome{Outcome::kStopped};  ///< see Outcome
  double depth{0.0};                   ///< metres, distance from the origin to the closest face of the final polytope
  double depth_upper{0.0};             ///< metres, proven upper bound of the depth
  Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};  ///< unit, A's frame: translating B by depth * normal separates
  Eigen::Vector3d p_A{Eigen::Vector3d::Zero()};      ///< witness on A's core (A's frame)
  Eigen::Vector3d p_B{Eigen::Vector3d::Zero()};      ///< witness on B's core (A's frame); p_A - p_B = depth * normal
  int iterations{0};                                 ///< support calls made
};

// Witnesses from the barycentric coordinates of the origin's projection on the closest face's
// plane, not clamped to the triangle: coplanar neighbours share that plane, and the closest one
// found need not be the triangle that contains the projection.
inline void face_witness(const EpaVertex* w, const EpaFace& f, PenetrationResult& r) {
  const Eigen::Vector3d p = f.dist * f.n;
  const Eigen::Vector3d& w0 = w[f.v[0]].w;
  const Eigen::Vector3d& w1 = w[f.v[1]].w;
  const Eigen::Vector3d& w2 = w[f.v[2]].w;
  const double area = (w1 - w0).cross(w2 - w0).dot(f.n);
  const std::array<double, 3> lambda = {(w1 - p).cross(w2 - p).dot(f.n) / area, (w2 - p).cross(w0 - p).dot(f.n) / area,
                                        0.0};
  const double l2 = 1.0 - lambda[0] - lambda[1];
  r.p_A.setZero();
  r.p_B.setZero();
  for (int k = 0; k < 3; ++k) {
    const double l = k < 2 ? lambda[k] : l2;
    const EpaVertex& q = w[f.v[k]];
    r.p_A += l * q.a;
    r.p_B += l * (q.a - q.w);
  }
}

/// Penetration depth of the cores of `md` by the expanding polytope algorithm (van den Bergen,
/// "Proximity queries and penetration depth computation on 3D game objects", GDC 2001), started from
/// GJK's final simplex, which contains the origin or lies within `tolerance` of it. The depth is the
/// smallest translation of B that separates the cores. Bounded: at most kPenetrationMaxVertices
/// support calls; fixed-size workspace on the stack, no allocation, no throw.
template <SupportMap A, SupportMap B>
[[nodiscard]] PenetrationResult penetration(const MinkowskiDifference<A, B>& md, std::array<SupportPoint, 4> simplex,
                                            int count, double tolerance, int& hint_a, int& hint_b) {
  using Outcome = PenetrationResult::Outcome;
  PenetrationResult r;
  // Blow a lower-dimensional simplex up to a tetrahedron. Where no direction adds more than
  // `tolerance` of extent, the difference is flat there, contains the origin (within tolerance) on
  // its boundary, and the depth is 0 (within tolerance).
  auto flat = [&](const Eigen::Vector3d& normal) {
    std::array<Eigen::Vector3d, 4> pts;
    for (int k = 0; k < count; ++k) pts[k] = simplex[k].w;
    const SimplexSolution s = closest_point_to_origin(pts, count);
    r.outcome = Outcome::kFlat;
    r.depth = 0.0;
    r.depth_upper = tolerance;
    r.normal = normal;
    for (int k = 0; k < s.count; ++k) {
      r.p_A += s.lambda[k] * simplex[s.index[k]].a;
      r.p_B += s.lambda[k] * (simplex[s.index[k]].a - simplex[s.index[k]].w);
    }
    return r;
  };
  if (count == 1) {
    double best = -1.0;
    SupportPoint pick;
    for (int k = 0; k < 6; ++k) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      d[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
      const SupportPoint p = md.support(d, hint_a, hint_b);
      ++r.iterations;
      const double e = (p.w - simplex[0].w).norm();
      if (e > best) {
        best = e;
        pick = p;
      }
    }
    if (best <= tolerance) return flat(Eigen::Vector3d::UnitZ());
    simplex[1] = pick;
    count = 2;
  }
  if (count == 2) {
    const Eigen::Vector3d e = (simplex[1].w - simplex[0].w).normalized();
    int axis = 0;
    if (std::abs(e.y()) < std::abs(e[axis])) axis = 1;
    if (std::abs(e.z()) < std::abs(e[axis])) axis = 2;
    const Eigen::Vector3d u1 = e.cross(Eigen::Vector3d::Unit(axis)).normalized();
    const Eigen::Vector3d u2 = e.cross(u1);
    double best = -1.0;
    SupportPoint pick;
    for (const Eigen::Vector3d& d : {u1, Eigen::Vector3d(-u1), u2, Eigen::Vector3d(-u2)}) {
      const SupportPoint p = md.support(d, hint_a, hint_b);
      ++r.iterations;
      const double off_line = (p.w - simplex[0].w).cross(e).norm();
      if (off_line > best) {
        best = off_line;
        pick = p;
      }
    }
    if (best <= tolerance) return flat(u1);
    simplex[2] = pick;
    count = 3;
  }
  if (count == 3) {
    const Eigen::Vector3d n = (simplex[1].w - simplex[0].w).cross(simplex[2].w - simplex[0].w).normalized();
    const SupportPoint up = md.support(n, hint_a, hint_b);
    const SupportPoint down = md.support(-n, hint_a, hint_b);
    r.iterations += 2;
    const double e_up = n.dot(up.w - simplex[0].w);
    const double e_down = -n.dot(down.w - simplex[0].w);
    if (std::max(e_up, e_down) <= tolerance) return flat(e_up >= e_down ? n : Eigen::Vector3d(-n));
    simplex[3] = e_up >= e_down ? up : down;
    count = 4;
  }

  // Workspace (about 30 kB): left uninitialised, as every entry is written before it is read.
  EpaPolytope<kPenetrationMaxVertices> polytope;
  if (!polytope.start(simplex)) return flat(Eigen::Vector3d::UnitZ());

  double upper = INFINITY;
  EpaFace face;
  // Each pass adds one vertex or stops, so the loop ends within the vertex capacity.
  for (int pass = 4; pass <= kPenetrationMaxVertices; ++pass) {
    const int closest = polytope.closest();
    face = polytope.face(closest);
    const SupportPoint p = md.support(face.n, hint_a, hint_b);
    ++r.iterations;
    const double reach = face.n.dot(p.w);
    upper = std::min(upper, reach);
    // Stopping rule: the polytope lies inside the difference, so the depth is at least the distance
    // of its closest face; the difference's support along that face normal reaches `reach`, so the
    // depth is at most `upper`. A gap of at most `tolerance` bounds the error of `face.dist`.
    r.depth = std::max(face.dist, 0.0);
    r.depth_upper = std::max(upper, r.depth);
    r.normal = face.n;
    if (reach - face.dist <= tolerance) {
      r.outcome = Outcome::kConverged;
      break;
    }
    // Capacity, a degenerate face or a broken rim: keep the bounds proven so far.
    if (!polytope.expand(closest, p)) break;
  }
  face_witness(polytope.vertices(), face, r);
  return r;
}

}  // namespace veer::geometry::detail
