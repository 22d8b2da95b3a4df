#include "veer/io/path_check_file.hpp"

#include <cmath>
#include <limits>

#include "readers.hpp"
#include "veer/error.hpp"
#include "veer/io/point_cloud_file.hpp"

namespace veer::io {
namespace {

using detail::Fields;

std::filesystem::path relative_to(const std::filesystem::path& dir, const std::string& file) {
  const std::filesystem::path p(file);
  return p.is_absolute() ? p : dir / p;
}

std::vector<Eigen::VectorXd> read_path(const Fields& f, const YAML::Node& node, int dof) {
  if (!node.IsSequence() || node.size() == 0) f.fail("path", "must be a non-empty list of joint waypoints");
  std::vector<Eigen::VectorXd> path;
  for (std::size_t k = 0; k < node.size(); ++k) path.push_back(f.vector(node[k], Fields::item("path", k), dof));
  return path;
}

collision::PathPosition read_start(const Fields& f, const YAML::Node& node, std::size_t waypoints) {
  collision::PathPosition start;
  f.only_keys(node, "start", {"segment", "t"});
  const std::int64_t segments = std::max<std::int64_t>(1, static_cast<std::int64_t>(waypoints) - 1);
  if (node["segment"]) {
    start.segment = static_cast<int>(f.integer(node["segment"], "start.segment", 0, segments - 1,
                                               "a whole number in [0, " + std::to_string(segments - 1) + "]"));
  }
  if (node["t"]) start.t = f.number(node["t"], "start.t");
  if (start.t < 0.0 || start.t > 1.0) f.fail("start.t", "must be in [0, 1]");
  return start;
}

collision::PathCheckOptions read_check(const Fields& f, const YAML::Node& check) {
  collision::PathCheckOptions o;
  o.record_profile = false;
  if (!check) return o;
  f.only_keys(check, "check", {"method", "safe_distance", "min_step", "fixed_step", "octree", "max_checks"});
  if (check["method"]) {
    const std::string method = f.string(check["method"], "check.method");
    if (method == "adaptive") {
      o.method = collision::StepMethod::kAdaptive;
    } else if (method == "fixed") {
      o.method = collision::StepMethod::kFixedStep;
    } else {
      f.fail("check.method", "must be 'adaptive' or 'fixed', got '" + method + "'");
    }
  }
  if (check["safe_distance"]) o.required_clearance_m = f.non_negative(check["safe_distance"], "check.safe_distance");
  if (check["min_step"]) o.min_step = f.positive(check["min_step"], "check.min_step");
  if (check["fixed_step"]) o.fixed_step = f.positive(check["fixed_step"], "check.fixed_step");
  if (check["octree"]) o.use_octree = f.boolean(check["octree"], "check.octree");
  if (check["max_checks"]) {
    o.max_checks = static_cast<int>(
        f.integer(check["max_checks"], "check.max_checks", 1, std::numeric_limits<int>::max(), "a positive integer"));
  }
  return o;
}

}  // namespace

PathCheckScene read_path_check_file(const std::filesystem::path& file) {
  const Fields f(file.string());
  const std::filesystem::path dir = file.parent_path();
  const YAML::Node root = detail::load_document(detail::read_file_text(file), f.where());
  if (!root.IsMap()) f.fail("top level", "must be a map with 'robot', 'path' and 'obstacles'");
  f.only_keys(root, "", {"robot", "padding", "path", "start", "obstacles", "check"});
  const double padding = root["padding"] ? f.non_negative(root["padding"], "padding") : 0.0;
  PathCheckScene scene(file.string(), detail::read_robot(f, f.required(root, "robot"), "robot", dir, padding).model);
  scene.path = read_path(f, f.required(root, "path"), scene.robot.chain.dof());
  if (const YAML::Node start = root["start"]) scene.start = read_start(f, start, scene.path.size());

  const YAML::Node obstacles = f.required(root, "obstacles");
  f.only_keys(obstacles, "obstacles", {"resolution", "shapes", "cloud"});
  if (!obstacles["shapes"] && !obstacles["cloud"]) f.fail("obstacles", "needs 'shapes' or 'cloud'");
  if (obstacles["resolution"]) {
    scene.perception.resolution_m = f.positive(obstacles["resolution"], "obstacles.resolution");
  }
  if (const YAML::Node cloud = obstacles["cloud"]) {
    f.only_keys(cloud, "obstacles.cloud", {"file", "pose", "min_cluster_voxels"});
    const std::string name = f.string(f.required(cloud, "file", "obstacles.cloud"), "obstacles.cloud.file");
    scene.cloud =
        PathCheckScene::Cloud{read_point_cloud(relative_to(dir, name)), f.pose(cloud["pose"], "obstacles.cloud.pose")};
    if (cloud["min_cluster_voxels"]) {
      scene.perception.min_cluster_voxels =
          static_cast<int>(f.integer(cloud["min_cluster_voxels"], "obstacles.cloud.min_cluster_voxels", 1,
                                     std::numeric_limits<int>::max(), "a positive integer"));
    }
  }
  try {
    scene.perception.validate();
  } catch (const InputError& e) {
    f.fail("obstacles", e.what());
  }
  if (const YAML::Node shapes = obstacles["shapes"]) {
    if (!shapes.IsSequence()) f.fail("obstacles.shapes", "must be a list of shapes");
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const std::string field = Fields::item("obstacles.shapes", k);
      scene.shapes.push_back({field, detail::placed_shape(f, shapes[k], field)});
    }
  }
  scene.options = read_check(f, root["check"]);
  return scene;
}

}  // namespace veer::io
