#include "veer/geometry/point_containment.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "triangle_closest_point.hpp"

namespace veer::geometry {
namespace {

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Minimum over the hull edges given by the adjacency (segments and flat rings have no triangles).
double distance_to_edges(const ConvexPolytope& poly, const Eigen::Vector3d& p) {
  const auto v = poly.vertices();
  double best = (p - v[0]).norm();
  for (int i = 0; i < poly.vertex_count(); ++i) {
    for (int j : poly.neighbours(i)) {
      if (j > i) best = std::min(best, distance_to_segment(p, v[i], v[j]));
    }
  }
  return best;
}

// Flat convex polygon (a ring): inside its outline the distance is the offset from its plane.
double distance_to_flat_polygon(const ConvexPolytope& poly, const Eigen::Vector3d& p) {
  const auto v = poly.vertices();
  const int n = poly.vertex_count();
  // Walk the ring to get the vertices in cyclic order.
  std::vector<int> order{0};
  int prev = -1;
  int cur = 0;
  while (static_cast<int>(order.size()) < n) {
    int next = -1;
    for (int j : poly.neighbours(cur)) {
      if (j != prev) {
        next = j;
        break;
      }
    }
    if (next < 0 || next == 0) break;
    order.push_back(next);
    prev = cur;
    cur = next;
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's method
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Eigen::Vector3d& a = v[order[k]];
    const Eigen::Vector3d& b = v[order[(k + 1) % order.size()]];
    normal += (a - b).cross(a + b) * 0.5;
  }
  if (static_cast<int>(order.size()) != n || !(normal.norm() > 0.0)) return distance_to_edges(poly, p);
  normal.normalize();
  bool inside = true;
  for (std::size_t k = 0; k < order.size() && inside; ++k) {
    const Eigen::Vector3d& a = v[order[k]];
    const Eigen::Vector3d& b = v[order[(k + 1) % order.size()]];
    inside = (b - a).cross(p - a).dot(normal) >= 0.0;
  }
  if (inside) return std::abs((p - v[0]).dot(normal));
  return distance_to_edges(poly, p);
}

}  // namespace

double distance_to_shape(const Sphere& shape, const Eigen::Vector3d& p_S) {
  return std::max(0.0, p_S.norm() - shape.radius);
}

double distance_to_shape(const Capsule& shape, const Eigen::Vector3d& p_S) {
  const double h = 0.5 * shape.length;
  const Eigen::Vector3d axis_point(0.0, 0.0, std::clamp(p_S.z(), -h, h));
  return std::max(0.0, (p_S - axis_point).norm() - shape.radius);
}

double distance_to_shape(const Cylinder& shape, const Eigen::Vector3d& p_S) {
  const double radial = std::hypot(p_S.x(), p_S.y()) - shape.radius;
  const double axial = std::abs(p_S.z()) - 0.5 * shape.length;
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
}

double distance_to_shape(const Box& shape, const Eigen::Vector3d& p_S) {
  return (p_S.cwiseAbs() - shape.half_extents).cwiseMax(0.0).norm();
}

double distance_to_shape(const ConvexPolytope& shape, const Eigen::Vector3d& p_S) {
  const auto v = shape.vertices();
  const auto triangles = shape.triangles();
  if (triangles.empty()) {
    if (shape.vertex_count() == 1) return (p_S - v[0]).norm();
    if (shape.vertex_count() == 2) return distance_to_segment(p_S, v[0], v[1]);
    return distance_to_flat_polygon(shape, p_S);
  }
  // Inside every face plane means inside the solid; otherwise the nearest boundary point lies on
  // some face triangle.
  bool inside = true;
  for (const auto& t : triangles) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (n.dot(p_S - v[t[0]]) > 0.0) {
      inside = false;
      break;
    }
  }
  if (inside) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : triangles)
    best = std::min(best, (p_S - detail::closest_point_of_triangle(p_S, v[t[0]], v[t[1]], v[t[2]]).point).norm());
  return best;
}

double distance_to_shape(const Shape& shape, const Eigen::Vector3d& p_S) {
  return std::visit([&](const auto& s) { return distance_to_shape(s, p_S); }, shape);
}

bool contains_point(const PlacedShape& placed, const Eigen::Vector3d& p_W, double padding) {
  const Eigen::Vector3d p_S = placed.X_WS.inverse(Eigen::Isometry) * p_W;
  return distance_to_shape(placed.shape, p_S) <= padding;
}

}  // namespace veer::geometry
