#include "veer/geometry/shape_bounds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace veer::geometry {

double bounding_radius(const Shape& shape) {
  struct Visitor {
    double operator()(const Sphere& s) const { return s.radius; }
    double operator()(const Capsule& s) const { return s.radius + 0.5 * s.length; }
    double operator()(const Cylinder& s) const { return std::hypot(s.radius, 0.5 * s.length); }
    double operator()(const Box& s) const { return s.half_extents.norm(); }
    double operator()(const ConvexPolytope& s) const {
      double r = 0.0;
      for (const auto& v : s.vertices()) r = std::max(r, v.norm());
      return r;
    }
  };
  return std::visit(Visitor{}, shape);
}

Eigen::Vector3d local_half_extents(const Shape& shape) {
  struct Visitor {
    Eigen::Vector3d operator()(const Sphere& s) const { return Eigen::Vector3d::Constant(s.radius); }
    Eigen::Vector3d operator()(const Capsule& s) const { return {s.radius, s.radius, 0.5 * s.length + s.radius}; }
    Eigen::Vector3d operator()(const Cylinder& s) const { return {s.radius, s.radius, 0.5 * s.length}; }
    Eigen::Vector3d operator()(const Box& s) const { return s.half_extents; }
    Eigen::Vector3d operator()(const ConvexPolytope& s) const {
      Eigen::Vector3d h = Eigen::Vector3d::Zero();
      for (const auto& v : s.vertices()) h = h.cwiseMax(v.cwiseAbs());
      return h;
    }
  };
  return std::visit(Visitor{}, shape);
}

namespace {

// The box of 8 corners, corner i having bit 0 set for +x, bit 1 for +y, bit 2 for +z.
ConvexPolytope box_of_corners(std::vector<Eigen::Vector3d> corners) {
  // Two counter-clockwise triangles per face, seen from outside.
  std::vector<std::array<int, 3>> triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                               {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return ConvexPolytope(std::move(corners), std::move(triangles));
}

}  // namespace

ConvexPolytope box_polytope(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_extents) {
  const Eigen::Vector3d& h = half_extents;
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_B((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    corners.push_back(X_WB * p_B);
  }
  return box_of_corners(std::move(corners));
}

ConvexPolytope box_polytope(const Eigen::AlignedBox3d& box) {
  // The box's own corners, exactly (Eigen's corner k has the same bit order).
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(8);
  for (int i = 0; i < 8; ++i) corners.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  return box_of_corners(std::move(corners));
}

}  // namespace veer::geometry
