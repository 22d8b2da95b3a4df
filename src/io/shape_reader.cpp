// The one reader of shapes in veer's files: the typed form of shape files, check-path scenes and collision
// overrides, and the keyed world shapes of scenarios, from the same field reads.
#include "readers.hpp"
#include "veer/error.hpp"
#include "veer/perception/convex_hull.hpp"
#include "veer/sim/scene.hpp"

namespace veer::io::detail {
namespace {

Eigen::Vector3d box_size(const Fields& f, const YAML::Node& node, const std::string& field) {
  const Eigen::Vector3d size = f.vector3(node, field);
  for (int k = 0; k < 3; ++k) {
    if (!(size[k] > 0.0)) f.fail(Fields::item(field, k), "must be positive, got " + Fields::text(size[k]));
  }
  return size;
}

Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Eigen::Isometry3d segment_frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
  X.translation() = 0.5 * (a + b);
  return X;
}

geometry::Shape typed_shape(const Fields& f, const YAML::Node& node, const std::string& field, bool allow_convex,
                            bool strict) {
  if (!node.IsMap()) f.fail(field, "must be a map {type, ...}");
  const std::string type = f.string(f.required(node, "type", field), Fields::join(field, "type"));
  const auto require = [&](const char* key) {
    if (!node[key] || node[key].IsNull()) f.fail(Fields::join(field, key), "missing for a " + type);
    return node[key];
  };
  const auto forbid = [&](std::initializer_list<const char*> keys) {
    if (!strict) return;
    for (const char* key : keys) {
      if (node[key]) f.fail(Fields::join(field, key), "does not apply to a " + type);
    }
  };
  const std::string radius = Fields::join(field, "radius");
  const std::string length = Fields::join(field, "length");
  if (type == "sphere") {
    forbid({"length", "size", "points"});
    return geometry::Sphere{f.positive(require("radius"), radius)};
  }
  if (type == "capsule") {
    forbid({"size", "points"});
    const double r = f.positive(require("radius"), radius);
    return geometry::Capsule{r, f.non_negative(require("length"), length)};
  }
  if (type == "cylinder") {
    forbid({"size", "points"});
    const double r = f.positive(require("radius"), radius);
    return geometry::Cylinder{r, f.positive(require("length"), length)};
  }
  if (type == "box") {
    forbid({"radius", "length", "points"});
    return geometry::Box::from_size(box_size(f, require("size"), Fields::join(field, "size")));
  }
  if (type == "convex" && allow_convex) {
    forbid({"radius", "length", "size"});
    const YAML::Node points = require("points");
    const std::string list = Fields::join(field, "points");
    if (!points.IsSequence() || points.size() == 0) f.fail(list, "must be a non-empty list of [x, y, z]");
    std::vector<Eigen::Vector3d> p;
    for (std::size_t k = 0; k < points.size(); ++k) p.push_back(f.vector3(points[k], Fields::item(list, k)));
    try {
      return perception::convex_hull(p);
    } catch (const InputError& e) {
      f.fail(list, e.what());
    }
  }
  f.fail(Fields::join(field, "type"),
         "unknown shape type '" + type + "' (sphere, capsule, cylinder, box" + (allow_convex ? ", convex)" : ")"));
}

geometry::PlacedShape placed_shape(const Fields& f, const YAML::Node& node, const std::string& field) {
  geometry::PlacedShape placed{typed_shape(f, node, field, true, false), Eigen::Isometry3d::Identity(), 0.0};
  placed.X_WS = f.pose(node["pose"], Fields::join(field, "pose"));
  if (node["margin"]) placed.margin = f.non_negative(node["margin"], Fields::join(field, "margin"));
  geometry::validate(placed, field.empty() ? f.where() : f.where() + ": " + field);
  return placed;
}

geometry::PlacedShape world_shape(const Fields& f, const YAML::Node& entry, const std::string& field) {
  int count = 0;
  for (const char* type : {"sphere", "capsule", "cylinder", "box"}) count += entry[type] ? 1 : 0;
  if (count != 1) f.fail(field, "needs exactly one shape: sphere, capsule, cylinder or box");
  geometry::PlacedShape placed;
  if (const YAML::Node n = entry["sphere"]) {
    const std::string s = field + ".sphere";
    f.only_keys(n, s, {"radius", "center"});
    placed.shape = geometry::Sphere{f.positive(f.required(n, "radius", s), s + ".radius")};
    placed.X_WS.translation() = f.vector3(f.required(n, "center", s), s + ".center");
  } else if (const YAML::Node c = entry["capsule"]) {
    const std::string s = field + ".capsule";
    f.only_keys(c, s, {"radius", "a", "b"});
    const double r = f.positive(f.required(c, "radius", s), s + ".radius");
    placed = sim::capsule_between(f.vector3(f.required(c, "a", s), s + ".a"),
                                  f.vector3(f.required(c, "b", s), s + ".b"), r, f.where() + ": " + s);
  } else if (const YAML::Node y = entry["cylinder"]) {
    const std::string s = field + ".cylinder";
    f.only_keys(y, s, {"radius", "a", "b"});
    const double r = f.positive(f.required(y, "radius", s), s + ".radius");
    const Eigen::Vector3d a = f.vector3(f.required(y, "a", s), s + ".a");
    const Eigen::Vector3d b = f.vector3(f.required(y, "b", s), s + ".b");
    if (!((b - a).norm() > 0.0)) f.fail(s, "a and b must differ (the cylinder's end disc centres)");
    placed.shape = geometry::Cylinder{r, (b - a).norm()};
    placed.X_WS = segment_frame(a, b);
  } else {
    const YAML::Node b = entry["box"];
    const std::string s = field + ".box";
    f.only_keys(b, s, {"size", "position", "rotation"});
    const Eigen::Vector3d size = box_size(f, f.required(b, "size", s), s + ".size");
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = f.vector3(f.required(b, "position", s), s + ".position");
    if (b["rotation"]) X.linear() = f.rotation(b["rotation"], s + ".rotation").toRotationMatrix();
    placed = sim::box_at(size, X, f.where() + ": " + s);
  }
  return placed;
}

robot::LinkShape link_shape(const Fields& f, const YAML::Node& node, const std::string& field, int link,
                            double padding) {
  f.only_keys(node, field, {"type", "radius", "length", "size", "xyz", "rpy", "from", "to"});
  robot::LinkShape s;
  s.link = link;
  s.padding = padding;
  s.source = robot::ShapeSource::kOverride;
  if (node["from"] || node["to"]) {
    const std::string type = f.string(f.required(node, "type", field), Fields::join(field, "type"));
    if (type != "cylinder" && type != "capsule") f.fail(field, "'from'/'to' only apply to cylinders and capsules");
    if (!node["from"] || !node["to"]) f.fail(field, "needs both 'from' and 'to'");
    if (node["length"] || node["xyz"] || node["rpy"]) f.fail(field, "'from'/'to' replace 'length', 'xyz', 'rpy'");
    if (node["size"]) f.fail(field + ".size", "does not apply to a " + type);
    const Eigen::Vector3d a = f.vector3(node["from"], field + ".from");
    const Eigen::Vector3d b = f.vector3(node["to"], field + ".to");
    const double length = (b - a).norm();
    if (!(length > 1e-9)) f.fail(field, "'from' and 'to' coincide");
    s.X_LS = segment_frame(a, b);
    const double radius = f.positive(f.required(node, "radius", field), field + ".radius");
    if (type == "cylinder") {
      s.shape = geometry::Cylinder{radius, length};
    } else {
      s.shape = geometry::Capsule{radius, length};
    }
    return s;
  }
  s.shape = typed_shape(f, node, field, false, true);
  if (node["xyz"]) s.X_LS.translation() = f.vector3(node["xyz"], field + ".xyz");
  if (node["rpy"]) s.X_LS.linear() = rpy_rotation(f.vector3(node["rpy"], field + ".rpy"));
  return s;
}

}  // namespace veer::io::detail
