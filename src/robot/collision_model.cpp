#include "veer/robot/collision_model.hpp"

#include <cmath>

#include "veer/error.hpp"

namespace veer::robot {

int CollisionModel::count_on_link(int link) const {
  int n = 0;
  for (const auto& s : shapes) n += s.link == link ? 1 : 0;
  return n;
}

void CollisionModel::validate(const KinematicChain& chain, const std::string& where) const {
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    const LinkShape& s = shapes[i];
    const std::string what = where + ": link shape " + std::to_string(i);
    if (s.link < 0 || s.link >= chain.link_count()) throw InputError(what + ": link index out of range");
    const std::string named = where + ": shape " + std::to_string(i) + " of link '" + chain.link_names()[s.link] + "'";
    if (!(std::isfinite(s.padding) && s.padding >= 0.0)) throw InputError(named + ": padding must be >= 0");
    if (!s.X_LS.matrix().allFinite()) throw InputError(named + ": pose is not finite");
    const bool ok = !std::holds_alternative<geometry::ConvexPolytope>(s.shape) && !geometry::dimension_problem(s.shape);
    if (!ok) {
      throw InputError(named + ": " + geometry::shape_type_name(s.shape) +
                       (std::holds_alternative<geometry::ConvexPolytope>(s.shape) ? " is not a link shape type"
                                                                                  : " has a non-positive size"));
    }
  }
}

KinematicsStatus shape_poses(const CollisionModel& model, const LinkPoses& poses, std::span<Eigen::Isometry3d> X_WS) {
  if (X_WS.size() != model.shapes.size()) return KinematicsStatus::kWrongSize;
  for (std::size_t i = 0; i < model.shapes.size(); ++i) {
    const LinkShape& s = model.shapes[i];
    if (s.link < 0 || s.link >= static_cast<int>(poses.X_WL.size())) return KinematicsStatus::kWrongSize;
  }
  for (std::size_t i = 0; i < model.shapes.size(); ++i) {
    const LinkShape& s = model.shapes[i];
    const Eigen::Isometry3d& X_WL = poses.X_WL[s.link];
    X_WS[i].linear() = X_WL.linear() * s.X_LS.linear();
    X_WS[i].translation() = X_WL.linear() * s.X_LS.translation() + X_WL.translation();
  }
  return KinematicsStatus::kOk;
}

std::vector<geometry::PlacedShape> placed_shapes(const CollisionModel& model, const LinkPoses& poses) {
  std::vector<geometry::PlacedShape> out;
  for (const auto& s : model.shapes) out.push_back({s.shape, poses.X_WL.at(s.link) * s.X_LS});
  return out;
}

geometry::Shape padded_enclosure(const geometry::Shape& shape, double padding) {
  if (!(std::isfinite(padding) && padding >= 0.0)) throw InputError("padded_enclosure: padding must be >= 0");
  return std::visit(
      [padding](const auto& s) -> geometry::Shape {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, geometry::Sphere>) {
          return geometry::Sphere{s.radius + padding};
        } else if constexpr (std::is_same_v<T, geometry::Capsule>) {
          return geometry::Capsule{s.radius + padding, s.length};
        } else if constexpr (std::is_same_v<T, geometry::Cylinder>) {
          return geometry::Cylinder{s.radius + padding, s.length + 2.0 * padding};
        } else if constexpr (std::is_same_v<T, geometry::Box>) {
          return geometry::Box{s.half_extents.array() + padding};
        } else {
          throw InputError("padded_enclosure: convex polytopes are not link shapes");
        }
      },
      shape);
}

const char* shape_source_name(ShapeSource source) {
  switch (source) {
    case ShapeSource::kUrdfCollision:
      return "urdf";
    case ShapeSource::kJointSegment:
      return "joint_segment";
    case ShapeSource::kBuiltIn:
      return "built_in";
    case ShapeSource::kOverride:
      return "override";
  }
  return "unknown";
}

}  // namespace veer::robot
