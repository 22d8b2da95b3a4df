// Exact closest pair between a cylinder's rim and a vertex, edge or triangle: the step that spares
// GJK its linear convergence on curved rims (chords of the circle approach the rim point only
// linearly; Newton on the rim angle converges quadratically).
#include "veer/geometry/rim_step.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace veer::geometry {
namespace {

// Newton steps below this (radians) are final: the next error is of the order of its square,
// far below what GJK's tolerance resolves on the rim (1e-14 rad on a 0.06 m rim is 1e-15 m).
constexpr double kFinalStep = 1e-7;
// Bounded work: from GJK's estimate Newton needs 2-4 steps; more means the rim is not the feature.
constexpr int kMaxEvaluations = 8;
// Largest step (radians): keeps Newton in the basin when the start is poor.
constexpr double kMaxStep = 0.5;

}  // namespace

RimClosest closest_rim_point(double radius, double z, const std::array<Eigen::Vector3d, 4>& q, int count,
                             double theta0) {
  double theta = theta0;
  bool last = false;
  if (count == 1) {
    // A single point: the rim point in the direction of its projection on the disc's plane.
    if (q[0].x() != 0.0 || q[0].y() != 0.0) theta = std::atan2(q[0].y(), q[0].x());
    last = true;
  }
  RimClosest best;
  best.distance_sq = INFINITY;
  for (int evaluation = 1; evaluation <= kMaxEvaluations; ++evaluation) {
    const double c = std::cos(theta);
    const double s = std::sin(theta);
    const Eigen::Vector3d p(radius * c, radius * s, z);
    std::array<Eigen::Vector3d, 4> w;
    for (int i = 0; i < count; ++i) w[i] = q[i] - p;
    const SimplexSolution f = closest_point_to_origin(w, count);
    const double dist_sq = f.v.squaredNorm();
    if (dist_sq < best.distance_sq) {
      best.p_rim = p;
      best.feature = f;
      best.distance_sq = dist_sq;
    }
    best.evaluations = evaluation;
    if (last) break;
    // Derivatives of g/2 with D = -f.v, P' = radius * tangent, P'' = -radius * radial.
    const Eigen::Vector3d tangent(-s, c, 0.0);
    const double slope = -radius * f.v.dot(tangent);
    double bend = radius * radius;  // P'ᵀ(I - J)P': the part of P' that moves away from the feature
    if (f.count == 2) {
      const Eigen::Vector3d e = w[f.index[1]] - w[f.index[0]];
      const double et = e.dot(tangent);
      bend *= 1.0 - et * et / e.squaredNorm();
    } else if (f.count == 3) {
      const Eigen::Vector3d n = (w[f.index[1]] - w[f.index[0]]).cross(w[f.index[2]] - w[f.index[0]]);
      const double nt = n.dot(tangent);
      bend *= nt * nt / n.squaredNorm();
    }
    const double curvature = bend + radius * f.v.dot(Eigen::Vector3d(c, s, 0.0));
    // Not locally convex in the angle: the rim is not where the closest point is.
    if (!(curvature > 0.0)) break;
    const double step = std::clamp(-slope / curvature, -kMaxStep, kMaxStep);
    theta += step;
    last = std::abs(step) < kFinalStep;
  }
  return best;
}

bool closest_side_point(double radius, double half_length, const std::array<Eigen::Vector3d, 4>& q, int count,
                        Eigen::Vector3d& p_side) {
  std::array<Eigen::Vector3d, 4> flat;
  for (int i = 0; i < count; ++i) flat[i] = {q[i].x(), q[i].y(), 0.0};
  const SimplexSolution f = closest_point_to_origin(flat, count);
  const double rho_sq = f.v.squaredNorm();
  if (!(rho_sq > radius * radius)) return false;
  double z = 0.0;
  for (int k = 0; k < f.count; ++k) z += f.lambda[k] * q[f.index[k]].z();
  const double s = radius / std::sqrt(rho_sq);
  p_side = {s * f.v.x(), s * f.v.y(), std::clamp(z, -half_length, half_length)};
  return true;
}

}  // namespace veer::geometry
