#include "replay_json.hpp"

#include <nlohmann/json.hpp>
#include <type_traits>

#include "veer/error.hpp"
#include "veer/geometry/shape.hpp"

namespace veer::cli {
namespace {

using nlohmann::json;

json vector_json(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json pose_json(const Eigen::Isometry3d& X_WS) {
  const Eigen::Quaterniond q(X_WS.rotation());
  return {{"position", vector_json(X_WS.translation())}, {"rotation", json::array({q.x(), q.y(), q.z(), q.w()})}};
}

}  // namespace

json replay_shape(const geometry::PlacedShape& shape) {
  json out = std::visit(
      [](const auto& s) -> json {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, geometry::Sphere>) {
          return {{"type", "sphere"}, {"radius", s.radius}};
        } else if constexpr (std::is_same_v<S, geometry::Capsule>) {
          return {{"type", "capsule"}, {"radius", s.radius}, {"length", s.length}};
        } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
          return {{"type", "cylinder"}, {"radius", s.radius}, {"length", s.length}};
        } else if constexpr (std::is_same_v<S, geometry::Box>) {
          return {{"type", "box"}, {"size", vector_json(2.0 * s.half_extents)}};
        } else {
          throw InputError("replay: a convex polytope is not a replay shape (write it with replay_hull)");
        }
      },
      shape.shape);
  out["pose"] = pose_json(shape.X_WS);
  return out;
}

json replay_hull(const geometry::ConvexPolytope& hull, const Eigen::Isometry3d& X_WH) {
  json vertices = json::array();
  for (const auto& p_HV : hull.vertices()) vertices.push_back(vector_json(X_WH * p_HV));
  json triangles = json::array();
  for (const auto& t : hull.triangles()) triangles.push_back(json::array({t[0], t[1], t[2]}));
  return {{"vertices", std::move(vertices)}, {"triangles", std::move(triangles)}};
}

}  // namespace veer::cli
