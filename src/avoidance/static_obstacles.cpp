#include "veer/avoidance/static_obstacles.hpp"

#include <array>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace veer::avoidance {
namespace {

// Half extents of the box around a shape in its own frame (local z is the axis of capsules and cylinders).
Eigen::Vector3d half_extents(const geometry::Shape& shape) {
  return std::visit(
      [](const auto& s) -> Eigen::Vector3d {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, geometry::Sphere>) {
          return Eigen::Vector3d::Constant(s.radius);
        } else if constexpr (std::is_same_v<T, geometry::Capsule>) {
          return {s.radius, s.radius, 0.5 * s.length + s.radius};
        } else if constexpr (std::is_same_v<T, geometry::Cylinder>) {
          return {s.radius, s.radius, 0.5 * s.length};
        } else if constexpr (std::is_same_v<T, geometry::Box>) {
          return s.half_extents;
        } else {
          return Eigen::Vector3d::Zero();  // polytopes keep their own vertices (placed_polytope)
        }
      },
      shape);
}

geometry::ConvexPolytope box_polytope(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& h) {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(8);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p_B((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    corners.push_back(X_WB * p_B);
  }
  // Two counter-clockwise triangles per face, seen from outside (corner bit 0 = +x, bit 1 = +y, bit 2 = +z).
  std::vector<std::array<int, 3>> triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                                               {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return geometry::ConvexPolytope(std::move(corners), std::move(triangles));
}

// A placed polytope's vertices in the world; its bounding box when a margin must be added (not exact otherwise).
geometry::ConvexPolytope placed_polytope(const geometry::ConvexPolytope& local, const Eigen::Isometry3d& X_WS,
                                         double margin) {
  std::vector<Eigen::Vector3d> vertices;
  vertices.reserve(local.vertices().size());
  for (const Eigen::Vector3d& v : local.vertices()) vertices.push_back(X_WS * v);
  std::vector<std::array<int, 3>> triangles(local.triangles().begin(), local.triangles().end());
  if (margin == 0.0 && !triangles.empty()) return geometry::ConvexPolytope(std::move(vertices), std::move(triangles));
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : vertices) box.extend(v);
  return box_polytope(Eigen::Isometry3d(Eigen::Translation3d(box.center())),
                      0.5 * box.sizes() + Eigen::Vector3d::Constant(margin));
}

}  // namespace

geometry::ConvexPolytope box_polytope(const Eigen::AlignedBox3d& box) {
  return box_polytope(Eigen::Isometry3d(Eigen::Translation3d(box.center())), 0.5 * box.sizes());
}

perception::ObstacleSet static_obstacle_set(std::span<const geometry::PlacedShape> shapes) {
  perception::ObstacleSet set;
  set.status = perception::FrameStatus::kOk;
  set.obstacles.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const geometry::PlacedShape& placed = shapes[i];
    geometry::validate(placed, "static scene shape " + std::to_string(i));
    const auto* polytope = std::get_if<geometry::ConvexPolytope>(&placed.shape);
    perception::Obstacle o{
        .hull_W = polytope != nullptr ? placed_polytope(*polytope, placed.X_WS, placed.margin)
                                      : box_polytope(placed.X_WS, half_extents(placed.shape) +
                                                                      Eigen::Vector3d::Constant(placed.margin)),
        .centroid_W = Eigen::Vector3d::Zero(),
        .aabb_W = {},
    };
    for (const Eigen::Vector3d& v : o.hull_W.vertices()) o.aabb_W.extend(v);
    o.centroid_W = o.aabb_W.center();
    set.obstacles.push_back(std::move(o));
  }
  return set;
}

}  // namespace veer::avoidance
