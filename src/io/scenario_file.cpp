#include "veer/io/scenario_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "common/yaml_fields.hpp"
#include "veer/avoidance/global_path.hpp"
#include "veer/error.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/urdf.hpp"
#include "veer/sim/motion.hpp"

namespace veer::io {
namespace {

// Reads one scenario document, naming `where` and the field in every error.
class Parser : private detail::YamlFields {
 public:
  Parser(std::string where, std::filesystem::path base_dir)
      : YamlFields(std::move(where)), base_dir_(std::move(base_dir)) {}

  sim::Scenario parse(std::string_view yaml) {
    YAML::Node root;
    try {
      root = YAML::Load(std::string(yaml));
    } catch (const YAML::ParserException& e) {
      throw InputError(where() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                       ": YAML syntax error: " + e.msg);
    }
    if (!root.IsMap()) fail("top level", "must be a map of fields (name, robot, start, ...)");
    only_keys(root, "", {"name",      "description", "robot",        "start",
                         "goal",      "path",        "speed_scale",  "max_acceleration",
                         "camera",    "static",      "obstacles",    "safe_distance",
                         "duration",  "seed",        "control_rate", "simulate_delay",
                         "workspace", "perception",  "controller",   "expect",
                         "plan"});

    const std::string name = string(required(root, "name"), "name");
    if (name.empty()) fail("name", "must not be empty");
    const auto [source, model] = robot(required(root, "robot"));
    sim::Scenario s(model);
    s.name = name;
    s.robot_source = source;
    s.source = where();
    if (root["description"]) s.description = string(root["description"], "description");

    s.waypoints.push_back(joints(required(root, "start"), "start", s.robot));
    if (root["goal"] && root["path"]) fail("goal", "give either 'goal' or 'path', not both");
    if (root["goal"]) {
      s.waypoints.push_back(joints(root["goal"], "goal", s.robot));
    } else if (root["path"]) {
      const YAML::Node path = root["path"];
      if (!path.IsSequence() || path.size() == 0) fail("path", "must be a non-empty list of joint vectors");
      for (std::size_t i = 0; i < path.size(); ++i) {
        s.waypoints.push_back(joints(path[i], "path[" + std::to_string(i) + "]", s.robot));
      }
    } else {
      fail("goal", "missing (give 'goal' or 'path')");
    }
    double length = 0.0;
    for (std::size_t i = 1; i < s.waypoints.size(); ++i) length += (s.waypoints[i] - s.waypoints[i - 1]).norm();
    if (!(length > 0.0)) fail(root["goal"] ? "goal" : "path", "the path has zero length (goal equals start)");

    if (root["speed_scale"]) {
      s.speed_scale = number(root["speed_scale"], "speed_scale");
      if (!(s.speed_scale > 0.0 && s.speed_scale <= 1.0)) fail("speed_scale", "must be in (0, 1]");
    }
    const int dof = s.robot.chain.dof();
    s.max_acceleration = Eigen::VectorXd::Constant(dof, sim::kDefaultMaxAcceleration);
    if (const YAML::Node a = root["max_acceleration"]) {
      if (a.IsSequence()) {
        const Eigen::VectorXd v = vector(a, "max_acceleration", dof);
        for (int i = 0; i < dof; ++i) {
          if (!(v[i] > 0.0)) fail("max_acceleration[" + std::to_string(i) + "]", "must be positive");
        }
        s.max_acceleration = v;
      } else {
        const double v = number(a, "max_acceleration");
        if (!(v > 0.0)) fail("max_acceleration", "must be positive");
        s.max_acceleration.setConstant(v);
      }
    }

    s.camera = camera(required(root, "camera"));
    if (const YAML::Node st = root["static"]) {
      if (!st.IsSequence()) fail("static", "must be a list of shapes");
      for (std::size_t i = 0; i < st.size(); ++i) {
        const std::string field = "static[" + std::to_string(i) + "]";
        only_keys(st[i], field, {"name", "sphere", "capsule", "cylinder", "box"});
        const std::string shape_name = st[i]["name"] ? string(st[i]["name"], field + ".name") : field;
        s.scene.add_static(shape_name, shape(st[i], field));
      }
    }
    const YAML::Node obstacles = required(root, "obstacles");
    if (!obstacles.IsSequence()) fail("obstacles", "must be a list of shapes with motions");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const std::string field = "obstacles[" + std::to_string(i) + "]";
      only_keys(obstacles[i], field, {"name", "sphere", "capsule", "cylinder", "box", "motion"});
      const std::string obstacle_name = obstacles[i]["name"] ? string(obstacles[i]["name"], field + ".name") : field;
      geometry::PlacedShape placed = shape(obstacles[i], field);
      sim::Motion motion;
      if (const YAML::Node m = obstacles[i]["motion"]) motion = this->motion(m, field + ".motion");
      s.scene.add_obstacle(obstacle_name, std::move(placed), std::move(motion));
    }

    if (const YAML::Node p = root["plan"]) plan_global(p, s, root["goal"].IsDefined());

    if (root["safe_distance"]) {
      s.safe_distance = number(root["safe_distance"], "safe_distance");
      if (!(s.safe_distance > 0.0)) fail("safe_distance", "must be positive (m)");
    }
    s.duration_s = number(required(root, "duration"), "duration");
    if (!(s.duration_s > 0.0 && s.duration_s <= 3600.0)) fail("duration", "must be in (0, 3600] s");
    if (const YAML::Node seed = root["seed"]) s.seed = unsigned_integer(seed, "seed");
    if (root["control_rate"]) {
      s.control_rate_hz = number(root["control_rate"], "control_rate");
      if (!(s.control_rate_hz > 0.0 && s.control_rate_hz <= 10000.0)) fail("control_rate", "must be in (0, 10000] Hz");
    }
    if (s.control_rate_hz < s.camera.rate_hz) {
      fail("control_rate", "must be at least the camera rate (" + text(s.camera.rate_hz) + " Hz)");
    }
    if (const YAML::Node d = root["simulate_delay"]) s.delay = delay(d);
    s.perception = perception(root["perception"], root["workspace"]);
    if (const YAML::Node c = root["controller"]) {
      YAML::Emitter out;
      out << c;
      s.controller_yaml = out.c_str();
      s.controller_where = where() + ": controller";
    }
    if (const YAML::Node e = root["expect"]) {
      only_keys(e, "expect", {"feasible", "baseline_collides"});
      if (e["feasible"]) s.expect.feasible = boolean(e["feasible"], "expect.feasible");
      if (e["baseline_collides"])
        s.expect.baseline_collides = boolean(e["baseline_collides"], "expect.baseline_collides");
    }
    return s;
  }

 private:
  // `plan`: the global path from start to goal is planned against the static shapes instead of the straight line.
  void plan_global(const YAML::Node& node, sim::Scenario& s, bool has_goal) {
    if (!has_goal) fail("plan", "needs 'goal' (a given 'path' is followed as it is)");
    only_keys(node, "plan", {"planner", "clearance", "budget", "seed"});
    planning::PlannerOptions options = planning::global_planner_options();
    if (node["planner"]) options.planner = string(node["planner"], "plan.planner");
    double clearance = 0.02;
    if (node["clearance"]) {
      clearance = number(node["clearance"], "plan.clearance");
      if (!(clearance >= 0.0)) fail("plan.clearance", "must be >= 0 (m)");
    }
    if (node["budget"]) {
      options.time_budget_s = number(node["budget"], "plan.budget");
      if (!(options.time_budget_s > 0.0 && options.time_budget_s <= 60.0)) fail("plan.budget", "must be in (0, 60] s");
    }
    const std::uint64_t seed = node["seed"] ? unsigned_integer(node["seed"], "plan.seed") : 1;
    if (seed > 0xffffffffULL) fail("plan.seed", "must be below 2^32");
    std::vector<geometry::PlacedShape> statics;
    s.scene.static_shapes(statics);
    planning::PlanResult r;
    try {
      r = avoidance::plan_global_path(s.robot, statics, s.waypoints.front(), s.waypoints.back(), clearance, options,
                                      static_cast<std::uint32_t>(seed));
    } catch (const InputError& e) {
      fail("plan", e.what());
    }
    if (r.status != planning::PlanStatus::kSolved || !r.path) {
      fail("plan", std::string("no global path from start to goal clear of the static shapes: ") +
                       planning::to_string(r.status) + " within " + text(options.time_budget_s) + " s");
    }
    s.waypoints = r.path->waypoints();
  }

  std::uint64_t unsigned_integer(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(field, "must be a non-negative integer");
    const std::string& s = node.Scalar();
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19) {
      fail(field, "must be a non-negative integer, got '" + s + "'");
    }
    return std::stoull(s);
  }

  int positive_int(const YAML::Node& node, const std::string& field, int max) const {
    const std::uint64_t v = unsigned_integer(node, field);
    if (v < 1 || v > static_cast<std::uint64_t>(max))
      fail(field, "must be an integer in [1, " + std::to_string(max) + "]");
    return static_cast<int>(v);
  }

  // A joint vector of the robot's size, each value within its joint's limits.
  Eigen::VectorXd joints(const YAML::Node& node, const std::string& field, const robot::RobotModel& model) const {
    const auto& chain = model.chain;
    if (!node.IsSequence()) fail(field, "must be a list of " + std::to_string(chain.dof()) + " joint values (rad)");
    if (static_cast<int>(node.size()) != chain.dof()) {
      fail(field, std::to_string(node.size()) + " values, need " + std::to_string(chain.dof()) + " (the joints of " +
                      chain.name() + ")");
    }
    const Eigen::VectorXd q = vector(node, field, chain.dof());
    for (int i = 0; i < chain.dof(); ++i) {
      const double lo = chain.lower_limits()[static_cast<std::size_t>(i)];
      const double hi = chain.upper_limits()[static_cast<std::size_t>(i)];
      if (q[i] < lo || q[i] > hi) {
        fail(field + "[" + std::to_string(i) + "]", text(q[i]) + " is outside the limits [" + text(lo) + ", " +
                                                        text(hi) + "] of joint " + chain.dof_joint(i).name);
      }
    }
    return q;
  }

  std::pair<sim::RobotSource, robot::RobotModel> robot(const YAML::Node& node) const {
    sim::RobotSource source;
    if (node.IsScalar()) {
      source.builtin = node.Scalar();
      if (source.builtin == robot::baxter_arm_name(robot::BaxterArm::kLeft)) {
        return {source, robot::baxter_arm(robot::BaxterArm::kLeft)};
      }
      if (source.builtin == robot::baxter_arm_name(robot::BaxterArm::kRight)) {
        return {source, robot::baxter_arm(robot::BaxterArm::kRight)};
      }
      fail("robot", "unknown built-in robot '" + source.builtin + "' (known: baxter_left, baxter_right)");
    }
    only_keys(node, "robot", {"urdf", "base", "tip"});
    const std::filesystem::path file = string(required(node, "urdf", "robot"), "robot.urdf");
    source.urdf = file.is_absolute() ? file : base_dir_ / file;
    source.base = string(required(node, "base", "robot"), "robot.base");
    source.tip = string(required(node, "tip", "robot"), "robot.tip");
    try {
      return {source, robot::load_urdf(source.urdf, source.base, source.tip)};
    } catch (const InputError& e) {
      fail("robot", e.what());
    }
  }

  sim::ScenarioCamera camera(const YAML::Node& node) const {
    only_keys(node, "camera", {"position", "look_at", "rate", "noise", "resolution"});
    sim::ScenarioCamera c;
    c.position = vector3(required(node, "position", "camera"), "camera.position");
    c.look_at = vector3(required(node, "look_at", "camera"), "camera.look_at");
    if (node["rate"]) {
      c.rate_hz = number(node["rate"], "camera.rate");
      if (!(c.rate_hz > 0.0 && c.rate_hz <= 1000.0)) fail("camera.rate", "must be in (0, 1000] Hz");
    }
    if (const YAML::Node r = node["resolution"]) {
      if (!r.IsSequence() || r.size() != 2) fail("camera.resolution", "must be [width, height] in pixels");
      c.width = positive_int(r[0], "camera.resolution[0]", 4096);
      c.height = positive_int(r[1], "camera.resolution[1]", 4096);
    }
    if (const YAML::Node n = node["noise"]) c.noise = noise(n);
    try {
      (void)c.pose();
    } catch (const InputError& e) {
      fail("camera.look_at", std::string("no usable camera pose: ") + e.what());
    }
    const perception::CameraModel model = c.model();
    c.noise.validate(where() + ": camera.noise", model.min_depth, model.max_depth);
    return c;
  }

  sim::DepthNoise noise(const YAML::Node& node) const {
    if (node.IsScalar()) {
      return boolean(node, "camera.noise") ? sim::DepthNoise::kinect_v2() : sim::DepthNoise::none();
    }
    only_keys(node, "camera.noise", {"scale", "dropout", "edge_dropout"});
    sim::DepthNoise n = sim::DepthNoise::kinect_v2();
    if (node["scale"]) {
      const double k = number(node["scale"], "camera.noise.scale");
      if (!(k >= 0.0 && k <= 100.0)) fail("camera.noise.scale", "must be in [0, 100]");
      n.c0_mm *= k;
      n.c1_mm_per_m *= k;
      n.c2_mm_per_m2 *= k;
      n.c3_mm *= k;
      n.axial = k > 0.0;
    }
    if (node["dropout"]) {
      n.dropout_fraction = number(node["dropout"], "camera.noise.dropout");
      if (!(n.dropout_fraction >= 0.0 && n.dropout_fraction < 1.0)) fail("camera.noise.dropout", "must be in [0, 1)");
    }
    if (node["edge_dropout"]) n.edge_dropout = boolean(node["edge_dropout"], "camera.noise.edge_dropout");
    return n;
  }

  Eigen::Quaterniond rotation(const YAML::Node& node, const std::string& field) const {
    const Eigen::Vector4d v = vector(node, field, 4);
    const double norm = v.norm();
    // Files carry rounded quaternions (0.7071); anything farther from unit length is a mistake, not rounding.
    if (!(std::abs(norm - 1.0) <= 1e-3)) fail(field, "must be a unit quaternion [x, y, z, w], has norm " + text(norm));
    return Eigen::Quaterniond(v[3], v[0], v[1], v[2]).normalized();
  }

  // The one shape of a static or obstacle entry (world frame).
  geometry::PlacedShape shape(const YAML::Node& entry, const std::string& field) const {
    int count = 0;
    for (const char* type : {"sphere", "capsule", "cylinder", "box"}) count += entry[type] ? 1 : 0;
    if (count != 1) fail(field, "needs exactly one shape: sphere, capsule, cylinder or box");
    geometry::PlacedShape placed;
    if (const YAML::Node n = entry["sphere"]) {
      const std::string f = field + ".sphere";
      only_keys(n, f, {"radius", "center"});
      placed.shape = geometry::Sphere{positive(required(n, "radius", f), f + ".radius")};
      placed.X_WS.translation() = vector3(required(n, "center", f), f + ".center");
    } else if (const YAML::Node c = entry["capsule"]) {
      const std::string f = field + ".capsule";
      only_keys(c, f, {"radius", "a", "b"});
      const double r = positive(required(c, "radius", f), f + ".radius");
      placed = sim::capsule_between(vector3(required(c, "a", f), f + ".a"), vector3(required(c, "b", f), f + ".b"), r,
                                    where() + ": " + f);
    } else if (const YAML::Node y = entry["cylinder"]) {
      const std::string f = field + ".cylinder";
      only_keys(y, f, {"radius", "a", "b"});
      const double r = positive(required(y, "radius", f), f + ".radius");
      const Eigen::Vector3d a = vector3(required(y, "a", f), f + ".a");
      const Eigen::Vector3d b = vector3(required(y, "b", f), f + ".b");
      if (!((b - a).norm() > 0.0)) fail(f, "a and b must differ (the cylinder's end disc centres)");
      placed.shape = geometry::Cylinder{r, (b - a).norm()};
      placed.X_WS.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
      placed.X_WS.translation() = 0.5 * (a + b);
    } else {
      const YAML::Node b = entry["box"];
      const std::string f = field + ".box";
      only_keys(b, f, {"size", "position", "rotation"});
      const Eigen::Vector3d size = vector3(required(b, "size", f), f + ".size");
      for (int k = 0; k < 3; ++k) {
        if (!(size[k] > 0.0)) fail(f + ".size[" + std::to_string(k) + "]", "must be positive, got " + text(size[k]));
      }
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = vector3(required(b, "position", f), f + ".position");
      if (b["rotation"]) X.linear() = rotation(b["rotation"], f + ".rotation").toRotationMatrix();
      placed = sim::box_at(size, X, where() + ": " + f);
    }
    return placed;
  }

  sim::Motion motion(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) fail(field, "must be a list of {t, offset} keyframes");
    std::vector<sim::Keyframe> keys;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string f = field + "[" + std::to_string(i) + "]";
      only_keys(node[i], f, {"t", "offset"});
      keys.push_back(
          {number(required(node[i], "t", f), f + ".t"), vector3(required(node[i], "offset", f), f + ".offset")});
    }
    for (std::size_t i = 1; i < keys.size(); ++i) {
      if (!(keys[i].t > keys[i - 1].t)) fail(field + "[" + std::to_string(i) + "].t", "times must strictly increase");
    }
    return sim::Motion(std::move(keys), where() + ": " + field);
  }

  sim::ProcessingDelay delay(const YAML::Node& node) const {
    sim::ProcessingDelay d;
    if (!node.IsScalar()) fail("simulate_delay", "must be false, true (= measured), 'measured' or seconds");
    const std::string& s = node.Scalar();
    if (s == "measured") {
      d.mode = sim::DelayMode::kMeasured;
      return d;
    }
    bool flag = false;
    if (YAML::convert<bool>::decode(node, flag)) {
      d.mode = flag ? sim::DelayMode::kMeasured : sim::DelayMode::kNone;
      return d;
    }
    d.fixed_s = number(node, "simulate_delay");
    if (!(d.fixed_s >= 0.0 && d.fixed_s <= 1.0)) fail("simulate_delay", "fixed delay must be in [0, 1] s");
    d.mode = d.fixed_s > 0.0 ? sim::DelayMode::kFixed : sim::DelayMode::kNone;
    return d;
  }

  perception::PipelineParams perception(const YAML::Node& node, const YAML::Node& workspace) const {
    perception::PipelineParams p;
    if (workspace) {
      only_keys(workspace, "workspace", {"min", "max"});
      const Eigen::Vector3d lo = vector3(required(workspace, "min", "workspace"), "workspace.min");
      const Eigen::Vector3d hi = vector3(required(workspace, "max", "workspace"), "workspace.max");
      if (!(lo.array() < hi.array()).all()) fail("workspace", "min must be below max on every axis");
      p.crop_W = Eigen::AlignedBox3d(lo, hi);
    }
    if (node) {
      only_keys(node, "perception", {"resolution", "min_cluster_voxels", "self_padding", "static_padding"});
      if (node["resolution"]) p.resolution_m = positive(node["resolution"], "perception.resolution");
      if (node["min_cluster_voxels"]) {
        p.min_cluster_voxels = positive_int(node["min_cluster_voxels"], "perception.min_cluster_voxels", 1000000);
      }
      if (node["self_padding"]) p.self_padding_m = number(node["self_padding"], "perception.self_padding");
      if (node["static_padding"]) p.static_padding_m = number(node["static_padding"], "perception.static_padding");
    }
    try {
      p.validate();
    } catch (const InputError& e) {
      fail(node ? "perception" : "workspace", e.what());
    }
    return p;
  }

  std::filesystem::path base_dir_;
};

}  // namespace

sim::Scenario read_scenario_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read error");
  return parse_scenario(text.str(), path.string(), path.parent_path());
}

sim::Scenario parse_scenario(std::string_view yaml, const std::string& where, const std::filesystem::path& base_dir) {
  return Parser(where, base_dir).parse(yaml);
}

}  // namespace veer::io
