// The cylinder step's exact sub-problems: the closest pair between a cylinder's rim (or lateral
// surface) and a vertex, edge or triangle. They spare GJK its linear convergence on curved rims
// (chords of the circle approach the rim point only linearly; Halley steps on the rim angle
// converge cubically).
#include "veer/geometry/detail/cylinder_step.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace veer::geometry::detail {
namespace {

// Steps below this (radians) are final. The step is Halley's (cubic convergence), so the error it
// leaves is of the order of its cube (1e-5 rad), which changes the distance only at second order
// (radius * 1e-10 / 2: 3e-12 m on a 0.06 m rim). Where that is more than GJK's tolerance (rims over
// about 20 m), GJK's duality gap sees it and iterates once more: the step only has to be close,
// GJK proves the answer.
constexpr double kFinalStep = 2e-2;
// Bounded work: from GJK's estimate the search needs 2-4 steps; more means the rim is not the feature.
constexpr int kMaxEvaluations = 8;
// Largest step (radians): keeps the search in the basin when the start is poor.
constexpr double kMaxStep = 0.5;

// Closest point of the vertex (count 1) or triangle (count 3) q[0 .. count) to the rim point p, as
// closest_point_to_origin over w = q[k] - p (written to `w`), the vertex case inline.
SimplexSolution closest_to(const std::array<Eigen::Vector3d, 4>& q, int count, const Eigen::Vector3d& p,
                           std::array<Eigen::Vector3d, 4>& w) {
  if (count == 1) {
    SimplexSolution f;
    f.count = 1;
    f.lambda[0] = 1.0;
    f.v = w[0] = q[0] - p;
    return f;
  }
  for (int i = 0; i < count; ++i) w[i] = q[i] - p;
  return closest_point_to_origin(w, count);
}

// The closest point of the triangle q[0 .. 3) to p when it is p's projection on the triangle's plane,
// i.e. when that projection lies strictly inside: written to `f` (as closest_point_to_origin over
// q[k] - p) and true; false otherwise. `n` = (q[1] - q[0]) x (q[2] - q[0]), non-zero. The weights are
// the triple products n·(w_j x w_k) of w = q - p over |n|^2: the offset of the projection from p is
// parallel to n and drops out of them, so no projection is formed before the test.
bool triangle_interior(const std::array<Eigen::Vector3d, 4>& q, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                       SimplexSolution& f) {
  const Eigen::Vector3d w0 = q[0] - p;
  const Eigen::Vector3d w1 = q[1] - p;
  const Eigen::Vector3d w2 = q[2] - p;
  const double c0 = n.dot(w1.cross(w2));
  const double c1 = n.dot(w2.cross(w0));
  const double c2 = n.dot(w0.cross(w1));
  if (!(c0 > 0.0 && c1 > 0.0 && c2 > 0.0)) return false;
  const double inv = 1.0 / (c0 + c1 + c2);  // = 1 / |n|^2 up to rounding
  f.count = 3;
  f.index = {0, 1, 2, 0};
  f.lambda = {c0 * inv, c1 * inv, c2 * inv, 0.0};
  f.v = f.lambda[0] * w0 + f.lambda[1] * w1 + f.lambda[2] * w2;
  return true;
}

// One Halley step on g/2 (see cylinder_step_on_rim in the header) while the closest point of the other
// feature lies inside an edge `e` (inv_ee = 1 / |e|^2): D = -d, with `d` that point minus the rim
// point r (c, s, z), P' = r * tangent, P'' = -r * radial. On a fixed edge the third derivative costs
// a few products more than Newton's step and gains an order of convergence. Writes the next
// direction (not unit) and whether the step is final; false when g is not locally convex in the
// angle (the rim is not where the closest point is). Forced inline: GCC kept it out of line, and
// the call sat on the warm query's critical path (measured: about 5 % of a warm query).
[[gnu::always_inline]] inline bool rim_halley_step(double radius, const Eigen::Vector2d& u, const Eigen::Vector3d& d,
                                                   const Eigen::Vector3d& e, double inv_ee, Eigen::Vector2d& next,
                                                   bool& last) {
  const double c = u.x();
  const double s = u.y();
  const double slope = -radius * (d.y() * c - d.x() * s);
  // P'ᵀ(I - J)P': the part of P' that moves away from the edge.
  const double et = e.y() * c - e.x() * s;
  const double curvature = radius * radius * (1.0 - et * et * inv_ee) + radius * (d.x() * c + d.y() * s);
  if (!(curvature > 0.0)) return false;
  // g'''/2 = 3 r^2 (e·tangent)(e·radial) / |e|^2 - slope. Halley's step is Newton's, -slope / g'',
  // divided by 1 + newton g''' / (2 g''), written over one division; Newton's where that factor is
  // far from 1 (a poor start).
  const double er = e.x() * c + e.y() * s;
  const double third = 3.0 * radius * radius * et * er * inv_ee - slope;
  const double cc = curvature * curvature;
  const double halley = cc - 0.5 * slope * third;  // g''^2 times that factor
  const bool near = halley > 0.5 * cc && halley < 2.0 * cc;
  const double step = std::clamp(-slope * (near ? curvature : 1.0) / (near ? halley : curvature), -kMaxStep, kMaxStep);
  next = Eigen::Vector2d(c - step * s, s + step * c);
  last = std::abs(step) < kFinalStep;
  return true;
}

// `next` scaled to unit length. Late steps leave |next| within 1e-6 of 1: a series for
// 1/sqrt (error below 1e-18) spares the square root and division there.
Eigen::Vector2d unit_direction(const Eigen::Vector2d& next) {
  const double excess = next.squaredNorm() - 1.0;
  return std::abs(excess) < 1e-6 ? Eigen::Vector2d(next * (1.0 - excess * (0.5 - 0.375 * excess))) : next.normalized();
}

// cylinder_step_on_rim() for one edge [q0, q0 + e] of non-zero length (most calls GJK makes): the same
// search as the general loop below, in scalars, with the feature written out once at the end.
RimPair cylinder_step_on_rim_edge(double radius, double z, const Eigen::Vector3d& q0, const Eigen::Vector3d& e,
                                  Eigen::Vector2d u) {
  const double inv_ee = 1.0 / e.squaredNorm();
  // The best evaluation: rim point, edge parameter (clamped to [0, 1]: a vertex), offset, distance.
  Eigen::Vector3d best_p = Eigen::Vector3d::Zero();
  Eigen::Vector3d best_d = Eigen::Vector3d::Zero();
  double best_t = 0.0;
  double best_sq = INFINITY;
  int evaluations = 0;
  int jumped_vertex = -1;  // the vertex whose rim point the last step jumped to, -1: none
  bool last = false;
  for (int evaluation = 1; evaluation <= kMaxEvaluations; ++evaluation) {
    const double c = u.x();
    const double s = u.y();
    const Eigen::Vector3d p(radius * c, radius * s, z);
    const Eigen::Vector3d w0 = q0 - p;
    const double t_line = -w0.dot(e) * inv_ee;
    const int vertex = t_line <= 0.0 ? 0 : (t_line >= 1.0 ? 1 : -1);
    const double t = vertex == 0 ? 0.0 : (vertex == 1 ? 1.0 : t_line);
    const Eigen::Vector3d d = w0 + t * e;  // closest edge point minus the rim point
    const double dist_sq = d.squaredNorm();
    if (dist_sq < best_sq) {
      best_p = p;
      best_d = d;
      best_t = t;
      best_sq = dist_sq;
    }
    evaluations = evaluation;
    if (last) break;
    // The jump to a vertex's rim point is exact when that vertex stayed the closest edge point.
    if (jumped_vertex >= 0 && vertex == jumped_vertex) break;
    jumped_vertex = -1;
    Eigen::Vector2d next;
    if (vertex >= 0) {
      // Closest to one vertex: the rim point towards the vertex's projection (closed form).
      next = (vertex == 0 ? q0 : Eigen::Vector3d(q0 + e)).head<2>();
      if (!(next.squaredNorm() > 0.0)) break;  // above the centre: every rim point is as close
      jumped_vertex = vertex;
    } else if (!rim_halley_step(radius, u, d, e, inv_ee, next, last)) {
      break;
    }
    u = unit_direction(next);
  }
  RimPair best;
  best.p_rim = best_p;
  best.distance_sq = best_sq;
  best.evaluations = evaluations;
  SimplexSolution& f = best.feature;
  f.v = best_d;
  if (best_t <= 0.0 || best_t >= 1.0) {
    f.count = 1;
    f.index = {best_t <= 0.0 ? 0 : 1, 0, 0, 0};
    f.lambda = {1.0, 0.0, 0.0, 0.0};
  } else {
    f.count = 2;
    f.index = {0, 1, 0, 0};
    f.lambda = {1.0 - best_t, best_t, 0.0, 0.0};
  }
  return best;
}

}  // namespace

RimPair cylinder_step_on_rim(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                             double theta0) {
  return cylinder_step_on_rim(radius, z, q, count, Eigen::Vector2d(std::cos(theta0), std::sin(theta0)));
}

RimPair cylinder_step_on_rim(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                             Eigen::Vector2d u) {
  // The angle is carried as the unit vector u = (cos t, sin t): no trigonometry in the loop. A
  // step dt turns u by atan(dt) (u + dt * tangent, renormalised), which differs from dt by dt^3 / 3
  // and so keeps the step's order of convergence.
  if (!(u.squaredNorm() > 0.0)) u = Eigen::Vector2d::UnitX();
  u = unit_direction(u);  // a warm start's u is a cached rim point over the radius: no root needed
  if (count == 2) {
    const Eigen::Vector3d e = q[1] - q[0];
    if (e.squaredNorm() > 0.0) return cylinder_step_on_rim_edge(radius, z, q[0], e, u);
    count = 1;  // both ends coincide: a vertex
  }
  RimPair best;
  best.distance_sq = INFINITY;
  bool last = false;
  // The active sub-feature the previous closed-form jump assumed (count 0: none).
  SimplexSolution jumped;
  auto same_sub_feature = [](const SimplexSolution& x, const SimplexSolution& y) {
    if (x.count != y.count) return false;
    for (int k = 0; k < x.count; ++k) {
      if (x.index[k] != y.index[k]) return false;
    }
    return true;
  };
  // A whole vertex or triangle is the likely active feature (a warm start's cached simplex is the
  // previous answer's sub-feature): jump to its closed form at once, the first evaluation checks it.
  // If the check fails, the search restarts from the caller's start.
  const Eigen::Vector2d start = u;
  Eigen::Vector3d jump_normal = Eigen::Vector3d::Zero();  // the triangle jump's plane normal, q's orientation
  if (count == 1 && (q[0].x() != 0.0 || q[0].y() != 0.0)) {
    u = q[0].head<2>().normalized();
    jumped.count = 1;
    jumped.index = {0, 0, 0, 0};
  } else if (count == 3) {
    // Only when the whole rim lies on one side of the triangle's plane (else the plane cuts the
    // disc and the interior of the triangle is not what the rim is closest to).
    Eigen::Vector3d n = (q[1] - q[0]).cross(q[2] - q[0]);
    const double centre_side = n.dot(Eigen::Vector3d(0.0, 0.0, z) - q[0]);
    const double reach = radius * n.head<2>().norm();
    if (std::abs(centre_side) > reach && reach > 0.0) {
      jump_normal = n;
      if (centre_side < 0.0) n = -n;  // towards the rim
      u = -n.head<2>().normalized();
      jumped.count = 3;
      jumped.index = {0, 1, 2, 0};
    }
  }
  bool pre_jumped = jumped.count != 0;
  for (int evaluation = 1; evaluation <= kMaxEvaluations; ++evaluation) {
    const double c = u.x();
    const double s = u.y();
    const Eigen::Vector3d p(radius * c, radius * s, z);
    // The triangle jump is checked directly (a third of warm GJK queries end here): when p's
    // projection on the plane is inside, the interior is the active sub-feature and the jump exact.
    SimplexSolution interior;
    if (pre_jumped && jumped.count == 3 && triangle_interior(q, p, jump_normal, interior)) {
      best.p_rim = p;
      best.feature = interior;
      best.distance_sq = interior.v.squaredNorm();
      best.evaluations = evaluation;
      break;
    }
    std::array<Eigen::Vector3d, 4> w;
    const SimplexSolution f = closest_to(q, count, p, w);
    const double dist_sq = f.v.squaredNorm();
    if (dist_sq < best.distance_sq) {
      best.p_rim = p;
      best.feature = f;
      best.distance_sq = dist_sq;
    }
    best.evaluations = evaluation;
    if (last) break;
    // A closed-form jump is exact when the active sub-feature stayed the one it assumed.
    if (jumped.count != 0 && same_sub_feature(jumped, f)) break;
    jumped.count = 0;
    if (pre_jumped) {
      pre_jumped = false;
      u = start;
      continue;
    }
    Eigen::Vector2d next;
    if (f.count == 1) {
      // Closest to one vertex: the rim point towards the vertex's projection (closed form).
      next = q[f.index[0]].head<2>();
      if (!(next.squaredNorm() > 0.0)) break;  // above the centre: every rim point is as close
      jumped = f;
    } else if (f.count == 3) {
      // Closest to the triangle's interior: the rim point deepest towards the plane, i.e. the
      // rim point opposite the plane normal's horizontal part (normal oriented towards the rim).
      Eigen::Vector3d n = (w[f.index[1]] - w[f.index[0]]).cross(w[f.index[2]] - w[f.index[0]]);
      if (n.dot(f.v) > 0.0) n = -n;  // f.v runs from the rim point to the plane: n now points back
      next = -n.head<2>();
      if (!(next.squaredNorm() > 0.0)) break;  // plane parallel to the disc: every rim point is as close
      jumped = f;
    } else {
      // Closest to an edge of the triangle: the same Halley step as for a lone edge.
      const Eigen::Vector3d e = w[f.index[1]] - w[f.index[0]];
      if (!rim_halley_step(radius, u, f.v, e, 1.0 / e.squaredNorm(), next, last)) break;
    }
    u = unit_direction(next);
  }
  return best;
}

bool cylinder_step_on_side(double radius, double half_length, const std::array<Eigen::Vector3d, 4>& q, int count,
                           Eigen::Vector3d& p_side) {
  // The projection's point closest to the axis (xy) and the height above it (z, by the same weights).
  Eigen::Vector2d xy;
  double z = 0.0;
  const Eigen::Vector2d e = count == 2 ? Eigen::Vector2d((q[1] - q[0]).head<2>()) : Eigen::Vector2d::Zero();
  const double ee = e.squaredNorm();
  if (ee > 0.0) {
    // An edge (most calls): the closest point of a 2-D segment, inline.
    const double t = std::clamp(-q[0].head<2>().dot(e) / ee, 0.0, 1.0);
    xy = q[0].head<2>() + t * e;
    z = q[0].z() + t * (q[1].z() - q[0].z());
  } else {
    std::array<Eigen::Vector3d, 4> flat;
    for (int i = 0; i < count; ++i) flat[i] = {q[i].x(), q[i].y(), 0.0};
    const SimplexSolution f = closest_point_to_origin(flat, count);
    xy = f.v.head<2>();
    for (int k = 0; k < f.count; ++k) z += f.lambda[k] * q[f.index[k]].z();
  }
  const double rho_sq = xy.squaredNorm();
  if (!(rho_sq > radius * radius)) return false;
  const double s = radius / std::sqrt(rho_sq);
  p_side = {s * xy.x(), s * xy.y(), std::clamp(z, -half_length, half_length)};
  return true;
}

}  // namespace veer::geometry::detail
