#include "triangle_closest_point.hpp"

namespace veer::geometry::detail {

TriangleClosestPoint closest_point_of_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                               const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  auto vertex = [](const Eigen::Vector3d& x, int i) { return TriangleClosestPoint{x, 1, {i, i, i}, {1.0, 0.0, 0.0}}; };
  auto edge = [](const Eigen::Vector3d& x, const Eigen::Vector3d& e, double s, int i, int j) {
    return TriangleClosestPoint{x + s * e, 2, {i, j, j}, {1.0 - s, s, 0.0}};
  };
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return vertex(a, 0);
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return vertex(b, 1);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return edge(a, ab, d1 / (d1 - d3), 0, 1);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return vertex(c, 2);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return edge(a, ac, d2 / (d2 - d6), 0, 2);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return edge(b, c - b, (d4 - d3) / ((d4 - d3) + (d5 - d6)), 1, 2);
  }
  const double denom = 1.0 / (va + vb + vc);
  return {a + ab * (vb * denom) + ac * (vc * denom), 3, {0, 1, 2}, {va * denom, vb * denom, vc * denom}};
}

}  // namespace veer::geometry::detail
