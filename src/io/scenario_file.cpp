#include "veer/io/scenario_file.hpp"

#include <limits>

#include "readers.hpp"
#include "veer/error.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/motion.hpp"

namespace veer::io {
namespace {

// Reads one scenario document, naming `where` and the field in every error.
class Parser : private detail::Fields {
 public:
  Parser(std::string where, std::filesystem::path base_dir)
      : Fields(std::move(where)), base_dir_(std::move(base_dir)) {}

  sim::Scenario parse(std::string_view yaml) {
    const YAML::Node root = detail::load_document(std::string(yaml), where());
    if (!root.IsMap()) fail("top level", "must be a map of fields (name, robot, start, ...)");
    only_keys(root, "",
              {"name",
               "description",
               "robot",
               "start",
               "goal",
               "path",
               "speed_scale",
               "max_acceleration",
               "camera",
               "static",
               "obstacles",
               "safe_distance",
               "duration",
               "seed",
               "control_rate",
               "simulate_delay",
               "workspace",
               "perception",
               "controller",
               "expect",
               "plan",
               "max_jerk",
               "tracking_time_constant",
               "latency"});

    const std::string name = string(required(root, "name"), "name");
    if (name.empty()) fail("name", "must not be empty");
    detail::NamedRobot robot = detail::read_robot(*this, required(root, "robot"), "robot", base_dir_);
    sim::Scenario s(std::move(robot.model));
    s.name = name;
    s.robot_source = std::move(robot.source);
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
    s.max_acceleration =
        positive_per_joint(root["max_acceleration"], "max_acceleration", dof, sim::kDefaultMaxAcceleration);
    s.max_jerk = positive_per_joint(root["max_jerk"], "max_jerk", dof, sim::kDefaultMaxJerk);
    if (const YAML::Node tc = root["tracking_time_constant"]) {
      s.tracking_time_constant_s = number(tc, "tracking_time_constant");
      if (!(s.tracking_time_constant_s >= 0.0 && s.tracking_time_constant_s <= 1.0)) {
        fail("tracking_time_constant", "must be in [0, 1] s");
      }
    }
    if (const YAML::Node l = root["latency"]) {
      only_keys(l, "latency", {"camera", "command"});
      if (l["camera"]) s.latency.camera_s = latency_value(l["camera"], "latency.camera");
      if (l["command"]) s.latency.command_s = latency_value(l["command"], "latency.command");
    }

    s.camera = camera(required(root, "camera"));
    if (const YAML::Node st = root["static"]) {
      if (!st.IsSequence()) fail("static", "must be a list of shapes");
      for (std::size_t i = 0; i < st.size(); ++i) {
        const std::string field = "static[" + std::to_string(i) + "]";
        only_keys(st[i], field, {"name", "sphere", "capsule", "cylinder", "box"});
        const std::string shape_name = st[i]["name"] ? string(st[i]["name"], field + ".name") : field;
        s.scene.add_static(shape_name, detail::world_shape(*this, st[i], field));
      }
    }
    const YAML::Node obstacles = required(root, "obstacles");
    if (!obstacles.IsSequence()) fail("obstacles", "must be a list of shapes with motions");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const std::string field = item("obstacles", i);
      only_keys(obstacles[i], field, {"name", "sphere", "capsule", "cylinder", "box", "motion"});
      const std::string obstacle_name = obstacles[i]["name"] ? string(obstacles[i]["name"], field + ".name") : field;
      geometry::PlacedShape placed = detail::world_shape(*this, obstacles[i], field);
      sim::Motion motion;
      if (const YAML::Node m = obstacles[i]["motion"]) motion = this->motion(m, field + ".motion");
      s.scene.add_obstacle(obstacle_name, std::move(placed), std::move(motion));
    }

    if (const YAML::Node p = root["plan"]) s.plan = plan(p, root["goal"].IsDefined());

    if (root["safe_distance"]) {
      s.safe_distance = number(root["safe_distance"], "safe_distance");
      if (!(s.safe_distance > 0.0)) fail("safe_distance", "must be positive (m)");
    }
    s.duration_s = number(required(root, "duration"), "duration");
    if (!(s.duration_s > 0.0 && s.duration_s <= 3600.0)) fail("duration", "must be in (0, 3600] s");
    if (const YAML::Node seed = root["seed"]) s.seed = non_negative_integer(seed, "seed");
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
      s.controller =
          detail::read_controller_config(Fields(where() + ": controller"), c, sim::scenario_controller_defaults(s));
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
  // A number for every joint, or one per joint; each > 0; `fallback` for every joint when the node is absent.
  Eigen::VectorXd positive_per_joint(const YAML::Node& node, const std::string& field, int dof, double fallback) const {
    if (!node) return Eigen::VectorXd::Constant(dof, fallback);
    if (node.IsSequence()) {
      const Eigen::VectorXd v = vector(node, field, dof);
      for (int i = 0; i < dof; ++i) {
        if (!(v[i] > 0.0)) fail(field + "[" + std::to_string(i) + "]", "must be positive");
      }
      return v;
    }
    const double v = number(node, field);
    if (!(v > 0.0)) fail(field, "must be positive");
    return Eigen::VectorXd::Constant(dof, v);
  }

  // A latency, s: finite, >= 0 and at most a second.
  double latency_value(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (!(v >= 0.0 && v <= 1.0)) fail(field, "must be in [0, 1] s");
    return v;
  }

  // `plan`: the global path from start to goal is to be planned against the static shapes (sim::prepare_scenario).
  sim::GlobalPlanRequest plan(const YAML::Node& node, bool has_goal) const {
    if (!has_goal) fail("plan", "needs 'goal' (a given 'path' is followed as it is)");
    only_keys(node, "plan", {"planner", "clearance", "budget", "seed"});
    sim::GlobalPlanRequest r;
    if (node["planner"]) r.options.planner = string(node["planner"], "plan.planner");
    if (node["clearance"]) {
      r.clearance_m = number(node["clearance"], "plan.clearance");
      if (!(r.clearance_m >= 0.0)) fail("plan.clearance", "must be >= 0 (m)");
    }
    if (node["budget"]) {
      r.options.time_budget_s = number(node["budget"], "plan.budget");
      if (!(r.options.time_budget_s > 0.0 && r.options.time_budget_s <= 60.0))
        fail("plan.budget", "must be in (0, 60] s");
    }
    if (node["seed"]) {
      r.seed = static_cast<std::uint32_t>(
          integer(node["seed"], "plan.seed", 0, 0xffffffffLL, "a non-negative integer below 2^32"));
    }
    return r;
  }

  std::uint64_t non_negative_integer(const YAML::Node& node, const std::string& field) const {
    return static_cast<std::uint64_t>(
        integer(node, field, 0, std::numeric_limits<std::int64_t>::max(), "a non-negative integer"));
  }

  int positive_int(const YAML::Node& node, const std::string& field, int max) const {
    return static_cast<int>(integer(node, field, 1, max, "an integer in [1, " + std::to_string(max) + "]"));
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
  return parse_scenario(detail::read_file_text(path), path.string(), path.parent_path());
}

sim::Scenario parse_scenario(std::string_view yaml, const std::string& where, const std::filesystem::path& base_dir) {
  return Parser(where, base_dir).parse(yaml);
}

}  // namespace veer::io
