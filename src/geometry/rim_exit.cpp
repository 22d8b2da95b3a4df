// The rim exit's closed-form bound: the penetration depth of a cylinder and a segment.
#include "veer/geometry/detail/rim_exit.hpp"

#include <limits>

namespace veer::geometry::detail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Distance from (y0, y1), both >= 0, to the ellipse x0²/e0² + x1²/e1² = 1 (e0 >= e1 > 0), and the
// nearest point (x0, x1), which lies in the same quadrant (Eberly, "Distance from a point to an
// ellipse, an ellipsoid, or a hyperellipsoid", 2013). The root of his monotone function is found by
// Newton's method from the left end of its bracket: the function is convex and decreasing there, so
// the steps approach the root from one side and converge quadratically. Infinity when it does not.
double ellipse_distance(double e0, double e1, double y0, double y1, double& x0, double& x1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0;
      const double z1 = y1 / e1;
      const double r0 = (e0 / e1) * (e0 / e1);
      const double n0 = r0 * z0;
      double s = z1 - 1.0;  // F(s) >= 0 here
      bool converged = false;
      for (int iteration = 0; iteration < 64; ++iteration) {
        const double a = n0 / (s + r0);
        const double b = z1 / (s + 1.0);
        const double f = a * a + b * b - 1.0;
        if (!(f > 0.0)) {
          converged = true;
          break;
        }
        const double slope = -2.0 * (a * a / (s + r0) + b * b / (s + 1.0));
        const double next = s - f / slope;
        if (!(next > s)) {
          converged = true;
          break;
        }
        s = next;
      }
      if (!converged) return kInfinity;
      x0 = r0 * y0 / (s + r0);
      x1 = y1 / (s + 1.0);
      return std::hypot(x0 - y0, x1 - y1);
    }
    x0 = 0.0;
    x1 = e1;
    return std::abs(y1 - e1);
  }
  const double numer = e0 * y0;
  const double denom = e0 * e0 - e1 * e1;
  if (numer < denom) {
    const double ratio = numer / denom;
    x0 = e0 * ratio;
    x1 = e1 * std::sqrt(std::max(0.0, 1.0 - ratio * ratio));
    return std::hypot(x0 - y0, x1);
  }
  x0 = e0;
  x1 = 0.0;
  return std::abs(y0 - e0);
}

// Distance from q (plane coordinates) to the upper half of the ellipse with semi-axes (e0, e1)
// about `centre_y` on the y axis, from below at most (a point below the centre line is reflected
// across it, which brings it no nearer to the upper half). Writes the outward direction from q to
// the nearest point of the half it measured to.
double cap_distance(double e0, double e1, double centre_y, const Eigen::Vector2d& q, double sign,
                    Eigen::Vector2d& direction) {
  // `sign` = +1: the upper half (towards +y); -1: the lower half (mirrored).
  const double qy = sign * (q.y() - centre_y);  // height above the centre line, towards the cap
  const double y0 = std::abs(q.x());
  const double y1 = std::abs(qy);
  double x0 = 0.0;
  double x1 = 0.0;
  double d = kInfinity;
  if (e1 > 1e-9 * e0) {
    d = ellipse_distance(e0, e1, y0, y1, x0, x1);
  } else {
    // A flat ellipse: the segment |x| <= e0 on the centre line.
    x0 = std::min(y0, e0);
    x1 = 0.0;
    d = std::hypot(y0 - x0, y1);
  }
  // The nearest point in q's quadrant, then the direction from q (unreflected) towards it.
  const Eigen::Vector2d nearest(std::copysign(x0, q.x()), centre_y + sign * x1);
  const Eigen::Vector2d q_reflected(q.x(), centre_y + sign * y1);
  direction = nearest - q_reflected;
  return d;
}

}  // namespace

SegmentDepth cylinder_segment_depth(double radius, double half_length, const Eigen::Vector3d& v1,
                                    const Eigen::Vector3d& v2) {
  SegmentDepth out;
  const Eigen::Vector3d e = v2 - v1;
  const double length = e.norm();
  if (!(length > 0.0)) return out;
  const Eigen::Vector3d unit = e / length;
  // Both ends outside the cylinder, each end's nearest cylinder point behind it along the segment.
  const Rim rim{radius, half_length};
  const Eigen::Vector3d out1 = v1 - closest_point_of_cylinder(rim, v1);
  const Eigen::Vector3d out2 = v2 - closest_point_of_cylinder(rim, v2);
  if (!(out1.squaredNorm() > 0.0) || !(out2.squaredNorm() > 0.0)) return out;
  if (!(out1.dot(e) < 0.0) || !(out2.dot(e) > 0.0)) return out;
  // The plane across the segment: k horizontal, j the axis's projection (length s_z = |unit_xy|).
  const double s_z = std::hypot(unit.x(), unit.y());
  if (!(s_z > 1e-9)) return out;  // along the axis: no rim to leave through
  const Eigen::Vector3d k(-unit.y() / s_z, unit.x() / s_z, 0.0);
  const Eigen::Vector3d j = (Eigen::Vector3d::UnitZ() - unit.z() * unit) / s_z;
  const Eigen::Vector2d p(v1.dot(k), v1.dot(j));
  // The cylinder's projection: the disc's ellipse (semi-axes radius along k, radius |unit_z| along
  // j) swept along the projected axis, from -half_length s_z to +half_length s_z along j.
  const double e0 = radius;
  const double e1 = radius * std::abs(unit.z());
  const double reach = half_length * s_z;
  if (!(std::abs(p.x()) < e0)) return out;
  if (!(std::abs(p.y()) < reach + e1 * std::sqrt(std::max(0.0, 1.0 - (p.x() / e0) * (p.x() / e0))))) return out;
  // Distances from the point to the pieces of the projection's boundary.
  double best = kInfinity;
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  if (std::abs(p.y()) <= reach) {
    best = e0 - std::abs(p.x());
    direction = Eigen::Vector2d(p.x() >= 0.0 ? 1.0 : -1.0, 0.0);
  }
  for (const double sign : {1.0, -1.0}) {
    // Every point of a cap lies beyond its centre line: a quick bound skips the far cap.
    if (reach - sign * p.y() >= best) continue;
    Eigen::Vector2d cap_direction;
    const double d = cap_distance(e0, e1, sign * reach, p, sign, cap_direction);
    if (d < best) {
      best = d;
      direction = cap_direction;
    }
  }
  const double direction_norm = direction.norm();
  if (!(best < kInfinity) || !(direction_norm > 0.0)) return out;
  // Critical points of the two half-sphere functions off the great circle are at least a chord of
  // the cylinder long; rounding of the steps above is far below the tolerances GJK uses.
  const double scale = radius + half_length + v1.norm() + v2.norm();
  out.lower =
      std::min(best, 2.0 * std::min(radius, half_length)) - 64.0 * std::numeric_limits<double>::epsilon() * scale;
  out.direction = (direction.x() * k + direction.y() * j) / direction_norm;
  out.valid = true;
  return out;
}

}  // namespace veer::geometry::detail
