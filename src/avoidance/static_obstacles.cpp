#include "veer/avoidance/static_obstacles.hpp"

#include <array>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "veer/geometry/shape_bounds.hpp"

namespace veer::avoidance {
namespace {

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
  return geometry::box_polytope(Eigen::Isometry3d(Eigen::Translation3d(box.center())),
                                0.5 * box.sizes() + Eigen::Vector3d::Constant(margin));
}

}  // namespace

perception::ObstacleSet static_obstacle_set(std::span<const geometry::PlacedShape> shapes) {
  perception::ObstacleSet set;
  set.status = perception::FrameStatus::kOk;
  set.obstacles.reserve(shapes.size());
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const geometry::PlacedShape& placed = shapes[i];
    geometry::validate(placed, "static scene shape " + std::to_string(i));
    const auto* polytope = std::get_if<geometry::ConvexPolytope>(&placed.shape);
    perception::Obstacle o{
        .hull_W = polytope != nullptr
                      ? placed_polytope(*polytope, placed.X_WS, placed.margin)
                      : geometry::box_polytope(placed.X_WS, geometry::local_half_extents(placed.shape) +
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
