// veer robot-info: a robot model as JSON — joints with limits, link shapes, and the link poses
// (forward kinematics) at a configuration; with --to, the motion bounds of the segment to it.
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "cli_support.hpp"
#include "veer/error.hpp"
#include "veer/io/builtin_robot.hpp"
#include "veer/io/collision_override_file.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/robot/motion_bound.hpp"
#include "veer/robot/urdf.hpp"

namespace veer::cli {

namespace {

struct RobotInfoOptions {
  std::string urdf;
  std::string base;
  std::string tip;
  std::string builtin;
  bool coarse{false};
  std::string override_file;
  double padding{0.0};
  double segment_radius{robot::UrdfOptions{}.segment_radius};
  std::string q;
  std::string to;
};

// Infinite limits (continuous joints) print as null, which JSON can represent.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json pose_json(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond r(X.linear());
  const Eigen::Vector3d p = X.translation();
  return {{"xyz", {p.x(), p.y(), p.z()}}, {"quat_xyzw", {r.x(), r.y(), r.z(), r.w()}}};
}

nlohmann::json shape_json(const robot::LinkShape& s) {
  nlohmann::json j = pose_json(s.X_LS);
  j["type"] = geometry::shape_type_name(s.shape);
  j["padding"] = s.padding;
  j["source"] = robot::shape_source_name(s.source);
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, geometry::Sphere>) {
          j["radius"] = shape.radius;
        } else if constexpr (std::is_same_v<T, geometry::Capsule> || std::is_same_v<T, geometry::Cylinder>) {
          j["radius"] = shape.radius;
          j["length"] = shape.length;
        } else if constexpr (std::is_same_v<T, geometry::Box>) {
          const Eigen::Vector3d size = 2.0 * shape.half_extents;
          j["size"] = {size.x(), size.y(), size.z()};
        }
      },
      s.shape);
  return j;
}

// "0.1,0.2,..." -> values; an empty text means all zeros.
std::vector<double> parse_configuration(const std::string& text, int dof, const std::string& option) {
  if (text.empty()) return std::vector<double>(dof, 0.0);
  std::vector<double> q;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(v)) {
      throw InputError(option + ": '" + item + "' is not a finite number");
    }
    q.push_back(v);
  }
  if (static_cast<int>(q.size()) != dof) {
    throw InputError(option + ": " + std::to_string(q.size()) + " values, the chain has " + std::to_string(dof) +
                     " joints");
  }
  return q;
}

robot::RobotModel load_model(const RobotInfoOptions& o) {
  if (!o.urdf.empty() && !o.builtin.empty()) throw UsageError("--urdf and --builtin exclude each other");
  if (o.urdf.empty() && o.builtin.empty()) throw UsageError("robot-info needs --urdf FILE or --builtin NAME");
  robot::RobotModel model = [&] {
    if (!o.builtin.empty()) {
      if (!o.base.empty() || !o.tip.empty()) throw UsageError("--base/--tip only apply to --urdf");
      const auto collision = o.coarse ? robot::BaxterCollision::kCoarse : robot::BaxterCollision::kDetailed;
      if (auto found = io::builtin_robot(o.builtin, collision, o.padding)) return std::move(*found);
      throw UsageError("--builtin: unknown model '" + o.builtin + "' (" + io::builtin_robot_names() + ")");
    }
    if (o.base.empty() || o.tip.empty()) throw UsageError("--urdf needs --base LINK and --tip LINK");
    if (o.coarse) throw UsageError("--coarse only applies to --builtin");
    robot::UrdfOptions options;
    options.padding = o.padding;
    options.segment_radius = o.segment_radius;
    return robot::load_urdf(o.urdf, o.base, o.tip, options);
  }();
  if (!o.override_file.empty()) {
    model.collision = io::apply_collision_override(model.chain, model.collision, o.override_file);
  }
  return model;
}

void run(const RobotInfoOptions& o) {
  const robot::RobotModel model = load_model(o);
  const auto& chain = model.chain;
  const auto q = parse_configuration(o.q, chain.dof(), "--q");
  robot::LinkPoses poses(chain);
  if (robot::forward_kinematics(chain, q, poses) != robot::KinematicsStatus::kOk) {
    throw InputError("--q: forward kinematics failed");
  }
  nlohmann::json out;
  out["name"] = chain.name();
  out["dof"] = chain.dof();
  out["q"] = q;
  out["within_limits"] = chain.within_limits(q);
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < chain.joint_count(); ++i) {
    const auto& j = chain.joints()[i];
    nlohmann::json jj = {{"name", j.name},
                         {"type", robot::joint_type_name(j.type)},
                         {"parent", chain.link_names()[i]},
                         {"child", chain.link_names()[i + 1]}};
    if (j.moves()) {
      jj["lower"] = number(j.lower);
      jj["upper"] = number(j.upper);
      jj["velocity"] = j.velocity_limit;
      jj["axis"] = {j.axis_J.x(), j.axis_J.y(), j.axis_J.z()};
    }
    joints.push_back(jj);
  }
  out["joints"] = joints;
  nlohmann::json links = nlohmann::json::array();
  for (int k = 0; k < chain.link_count(); ++k) {
    nlohmann::json lj = {{"name", chain.link_names()[k]}, {"X_WL", pose_json(poses.X_WL[k])}};
    nlohmann::json shapes = nlohmann::json::array();
    for (const auto& s : model.collision.shapes) {
      if (s.link == k) shapes.push_back(shape_json(s));
    }
    lj["shapes"] = shapes;
    links.push_back(lj);
  }
  if (!o.to.empty()) {
    const auto q_b = parse_configuration(o.to, chain.dof(), "--to");
    const robot::MotionBound bound(chain, model.collision);
    for (int k = 0; k < chain.link_count(); ++k) {
      if (model.collision.count_on_link(k) == 0) continue;
      links[k]["motion_bound"] = {{"uniform", bound.link_bound(k, q, q_b)},
                                  {"at_q", bound.link_bound(k, poses, q, q_b)}};
    }
  }
  out["links"] = links;
  std::cout << out.dump(2) << '\n';
}

}  // namespace

void register_robot_info(CLI::App& app, Context& /*context*/) {
  auto* cmd = app.add_subcommand("robot-info", "Print a robot model (joints, limits, link shapes, link poses) as JSON");
  auto o = std::make_shared<RobotInfoOptions>();
  cmd->add_option("--urdf", o->urdf, "URDF file of the robot");
  cmd->add_option("--base", o->base, "base link of the chain (its frame is the world frame)");
  cmd->add_option("--tip", o->tip, "tip link of the chain");
  cmd->add_option("--builtin", o->builtin, "built-in model: baxter_left or baxter_right");
  cmd->add_flag("--coarse", o->coarse, "built-in Baxter: the coarse three-cylinder collision model");
  cmd->add_option("--override", o->override_file, "YAML file overriding link shapes and padding");
  cmd->add_option("--padding", o->padding, "padding of every link shape, m")->check(CLI::NonNegativeNumber);
  cmd->add_option("--segment-radius", o->segment_radius, "URDF: radius of the stand-in cylinders, m")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--q", o->q, "configuration, comma-separated (rad or m, in joint order); default all zeros");
  cmd->add_option("--to", o->to, "second configuration: print each link's motion bound (m) from --q to it");
  cmd->callback([o] { run(*o); });
}

}  // namespace veer::cli
