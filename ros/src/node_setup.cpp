// The avoidance node's set-up from its parameters (see node_setup.hpp).
#include "node_setup.hpp"

#include <fstream>
#include <optional>
#include <sstream>

#include "veer/error.hpp"
#include "veer/io/builtin_robot.hpp"
#include "veer/io/controller_config_file.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/robot/urdf.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/default_scenario.hpp"
#include "veer/sim/prepare_scenario.hpp"

namespace veer::rosnode {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

NodeSetup setup_from_scenario(const sim::Scenario& scenario) {
  NodeSetup setup(scenario.robot);
  scenario.scene.static_shapes(setup.static_scene);
  setup.learn_static_shapes = !setup.static_scene.empty();
  setup.perception = scenario.perception;
  setup.controller = sim::scenario_controller_config(scenario);
  setup.speed_scale = scenario.speed_scale;
  setup.max_acceleration = scenario.max_acceleration;
  const perception::CameraModel camera = scenario.camera.model();
  setup.min_depth_m = camera.min_depth;
  setup.max_depth_m = camera.max_depth;
  return setup;
}

}  // namespace

NodeSetup load_setup(const NodeParams& p) {
  std::optional<NodeSetup> setup;
  if (!p.scenario.empty()) {
    sim::Scenario s = p.scenario == "builtin" ? io::parse_scenario(sim::default_scenario_yaml(),
                                                                   std::string(sim::default_scenario_source()), ".")
                                              : io::read_scenario_file(p.scenario);
    setup.emplace(setup_from_scenario(sim::prepare_scenario(std::move(s))));
  } else {
    if (!p.urdf_text.empty()) {
      if (p.base_link.empty() || p.tip_link.empty()) {
        throw InputError("robot_description: ~base_link and ~tip_link name the chain to use");
      }
      setup.emplace(robot::parse_urdf(p.urdf_text, p.base_link, p.tip_link, {}, "robot_description"));
    } else {
      const std::string name = p.robot.empty() ? "baxter_left" : p.robot;
      auto model = io::builtin_robot(name);
      if (!model)
        throw InputError("~robot: unknown built-in robot '" + name + "' (known: " + io::builtin_robot_names() + ")");
      setup.emplace(std::move(*model));
    }
    if (!p.crop_min.empty() || !p.crop_max.empty()) {
      if (p.crop_min.size() != 3 || p.crop_max.size() != 3) throw InputError("~crop_min, ~crop_max: three values each");
      setup->perception.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(p.crop_min[0], p.crop_min[1], p.crop_min[2]),
                                                     Eigen::Vector3d(p.crop_max[0], p.crop_max[1], p.crop_max[2]));
    }
    try {
      setup->perception.validate();
    } catch (const InputError& e) {
      throw InputError(std::string("~crop_min/~crop_max: ") + e.what());
    }
  }
  if (!p.controller_config.empty()) {
    setup->controller =
        io::parse_controller_config(read_text(p.controller_config), p.controller_config, setup->controller);
  }
  if (p.speed_scale) setup->speed_scale = *p.speed_scale;
  if (p.camera_timeout_s) setup->camera_timeout_s = *p.camera_timeout_s;
  if (!(setup->speed_scale > 0.0 && setup->speed_scale <= 1.0)) throw InputError("~speed_scale: must be in (0, 1]");
  if (!(setup->camera_timeout_s > 0.0)) throw InputError("~camera_timeout: must be > 0");
  return std::move(*setup);
}

}  // namespace veer::rosnode
