#include "veer/robot/collision_override.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "common/yaml_fields.hpp"
#include "veer/error.hpp"

namespace veer::robot {

namespace {

Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

LinkShape parse_shape(const YAML::Node& node, int link, double padding, const detail::YamlFields& f,
                      const std::string& field) {
  f.only_keys(node, field, {"type", "radius", "length", "size", "xyz", "rpy", "from", "to"});
  if (!node["type"]) f.fail(field + ".type", "missing");
  const std::string type = node["type"].as<std::string>();
  LinkShape s;
  s.link = link;
  s.padding = padding;
  s.source = ShapeSource::kOverride;
  const bool segment = node["from"] || node["to"];
  if (segment) {
    if (type != "cylinder" && type != "capsule") f.fail(field, "'from'/'to' only apply to cylinders and capsules");
    if (!node["from"] || !node["to"]) f.fail(field, "needs both 'from' and 'to'");
    if (node["length"] || node["xyz"] || node["rpy"]) f.fail(field, "'from'/'to' replace 'length', 'xyz', 'rpy'");
    const Eigen::Vector3d a = f.vector3(node["from"], field + ".from");
    const Eigen::Vector3d b = f.vector3(node["to"], field + ".to");
    const double length = (b - a).norm();
    if (!(length > 1e-9)) f.fail(field, "'from' and 'to' coincide");
    s.X_LS.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
    s.X_LS.translation() = 0.5 * (a + b);
    const double radius = f.positive(node["radius"], field + ".radius");
    if (type == "cylinder") {
      s.shape = geometry::Cylinder{radius, length};
    } else {
      s.shape = geometry::Capsule{radius, length};
    }
    return s;
  }
  if (node["xyz"]) s.X_LS.translation() = f.vector3(node["xyz"], field + ".xyz");
  if (node["rpy"]) s.X_LS.linear() = rpy_rotation(f.vector3(node["rpy"], field + ".rpy"));
  auto require = [&](const char* key) {
    if (!node[key]) f.fail(field + "." + key, "missing for a " + type);
    return node[key];
  };
  auto forbid = [&](std::initializer_list<const char*> keys) {
    for (const char* key : keys) {
      if (node[key]) f.fail(field + "." + key, "does not apply to a " + type);
    }
  };
  if (type == "sphere") {
    forbid({"length", "size"});
    s.shape = geometry::Sphere{f.positive(require("radius"), field + ".radius")};
  } else if (type == "capsule") {
    forbid({"size"});
    const double radius = f.positive(require("radius"), field + ".radius");
    s.shape = geometry::Capsule{radius, f.non_negative(require("length"), field + ".length")};
  } else if (type == "cylinder") {
    forbid({"size"});
    s.shape = geometry::Cylinder{f.positive(require("radius"), field + ".radius"),
                                 f.positive(require("length"), field + ".length")};
  } else if (type == "box") {
    forbid({"radius", "length"});
    const Eigen::Vector3d size = f.vector3(require("size"), field + ".size");
    for (int i = 0; i < 3; ++i) {
      if (!(size[i] > 0.0)) f.fail(field + ".size", "must be positive");
    }
    s.shape = geometry::Box::from_size(size);
  } else {
    f.fail(field + ".type", "unknown shape type '" + type + "' (sphere, capsule, cylinder, box)");
  }
  return s;
}

}  // namespace

CollisionModel apply_collision_override_text(const KinematicChain& chain, const CollisionModel& model,
                                             std::string_view yaml, const std::string& where) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": not valid YAML: " + e.what());
  }
  if (root.IsNull()) return model;
  CollisionModel out = model;
  const detail::YamlFields f(where);
  try {
    f.only_keys(root, "", {"padding", "links"});
    if (root["padding"]) {
      const double padding = f.non_negative(root["padding"], "padding");
      for (auto& s : out.shapes) s.padding = padding;
    }
    if (const YAML::Node links = root["links"]) {
      if (!links.IsMap()) f.fail("links", "must be a map of link names");
      for (const auto& kv : links) {
        const std::string name = kv.first.as<std::string>();
        const std::string field = "links." + name;
        const int link = chain.link_index(name);
        if (link < 0) f.fail(field, "no link '" + name + "' in chain '" + chain.name() + "'");
        if (chain.dofs_moving_link(link) == 0) {
          f.fail(field, "link is fixed to the base (static scene), it carries no shapes");
        }
        const YAML::Node entry = kv.second;
        f.only_keys(entry, field, {"padding", "shapes"});
        double padding = root["padding"] ? f.non_negative(root["padding"], "padding") : 0.0;
        for (const auto& s : out.shapes) {
          if (s.link == link) {
            padding = s.padding;
            break;
          }
        }
        if (entry["padding"]) padding = f.non_negative(entry["padding"], field + ".padding");
        if (const YAML::Node shapes = entry["shapes"]) {
          if (!shapes.IsSequence()) f.fail(field + ".shapes", "must be a list");
          // The new shapes take the place of the old ones, keeping the model in link order.
          std::vector<LinkShape> added;
          for (std::size_t i = 0; i < shapes.size(); ++i) {
            added.push_back(parse_shape(shapes[i], link, padding, f, field + ".shapes[" + std::to_string(i) + "]"));
          }
          std::vector<LinkShape> merged;
          bool placed = false;
          for (auto& s : out.shapes) {
            if (!placed && s.link >= link) {
              for (auto& a : added) merged.push_back(std::move(a));
              placed = true;
            }
            if (s.link != link) merged.push_back(std::move(s));
          }
          if (!placed) {
            for (auto& a : added) merged.push_back(std::move(a));
          }
          out.shapes = std::move(merged);
        } else {
          for (auto& s : out.shapes) {
            if (s.link == link) s.padding = padding;
          }
        }
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(where + ": " + e.what());
  }
  out.validate(chain, where);
  return out;
}

CollisionModel apply_collision_override(const KinematicChain& chain, const CollisionModel& model,
                                        const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open collision override file");
  std::ostringstream text;
  text << in.rdbuf();
  return apply_collision_override_text(chain, model, text.str(), path.string());
}

}  // namespace veer::robot
