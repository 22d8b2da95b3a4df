#include "veer/sim/replay.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <variant>

#include "report_document.hpp"

namespace veer::sim {
namespace {

using nlohmann::json;

json vec3(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json pose_json(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"position", vec3(X.translation())}, {"rotation", json::array({q.x(), q.y(), q.z(), q.w()})}};
}

// A placed shape in the replay's shape format; a margin grows it (sphere and capsule exactly, cylinder and box
// by their enclosing shape of the same type). Polytopes have no replay shape and are left out (null).
json shape_json(const geometry::PlacedShape& s) {
  const double m = s.margin;
  return std::visit(
      [&](const auto& shape) -> json {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, geometry::Sphere>) {
          return {{"type", "sphere"}, {"radius", shape.radius + m}, {"pose", pose_json(s.X_WS)}};
        } else if constexpr (std::is_same_v<T, geometry::Capsule>) {
          return {
              {"type", "capsule"}, {"radius", shape.radius + m}, {"length", shape.length}, {"pose", pose_json(s.X_WS)}};
        } else if constexpr (std::is_same_v<T, geometry::Cylinder>) {
          return {{"type", "cylinder"},
                  {"radius", shape.radius + m},
                  {"length", shape.length + 2.0 * m},
                  {"pose", pose_json(s.X_WS)}};
        } else if constexpr (std::is_same_v<T, geometry::Box>) {
          return {{"type", "box"},
                  {"size", vec3(2.0 * shape.half_extents + Eigen::Vector3d::Constant(2.0 * m))},
                  {"pose", pose_json(s.X_WS)}};
        } else {
          return nullptr;
        }
      },
      s.shape);
}

json shapes_json(std::span<const geometry::PlacedShape> shapes) {
  json out = json::array();
  for (const auto& s : shapes) {
    json j = shape_json(s);
    if (!j.is_null()) out.push_back(std::move(j));
  }
  return out;
}

json hull_json(const geometry::ConvexPolytope& hull) {
  json vertices = json::array();
  for (const auto& v : hull.vertices()) vertices.push_back(vec3(v));
  json triangles = json::array();
  for (const auto& t : hull.triangles()) triangles.push_back(json::array({t[0], t[1], t[2]}));
  return {{"vertices", vertices}, {"triangles", triangles}};
}

}  // namespace

const char* action_name(Action action) { return avoidance::to_string(action); }

std::string replay_json(const Scenario& scenario, const Report& report, std::span<const ReplayFrame> frames,
                        const ReportJsonOptions& options) {
  json summary = detail::report_document(report, options);
  summary.erase("obstacles");  // per-event latencies: in the report file, too long for the page header
  std::vector<geometry::PlacedShape> statics;
  scenario.scene.static_shapes(statics);
  json out;
  out["format"] = "veer-replay";
  out["version"] = 1;
  out["scenario"] = scenario.name;
  out["summary"] = summary;
  out["safe_distance"] = scenario.safe_distance;
  out["static"] = shapes_json(statics);
  out["camera"] = {{"position", vec3(scenario.camera.position)}, {"look_at", vec3(scenario.camera.look_at)}};
  json list = json::array();
  for (const ReplayFrame& f : frames) {
    json j;
    j["t"] = f.t_s;
    j["links"] = shapes_json(f.links);
    j["obstacles"] = shapes_json(f.obstacles);
    json hulls = json::array();
    for (const auto& h : f.hulls) hulls.push_back(hull_json(h));
    j["hulls"] = hulls;
    if (f.closest) {
      j["closest"] = {
          {"a", vec3(f.closest->p_arm_W)}, {"b", vec3(f.closest->p_obstacle_W)}, {"distance", f.closest->distance}};
    } else {
      j["closest"] = nullptr;
    }
    if (std::isfinite(f.clearance_true)) j["clearance_true"] = f.clearance_true;
    j["decision"] = action_name(f.decision);
    j["reason"] = avoidance::to_string(f.reason);
    if (options.timing) j["cycle_ms"] = f.cycle_ms;
    list.push_back(std::move(j));
  }
  out["frames"] = list;
  return out.dump();
}

}  // namespace veer::sim
