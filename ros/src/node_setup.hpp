// The avoidance node's set-up: its parameters (NodeParams) read into the robot, the static scene and the
// settings of the pipeline and the controller. C++20, internal to ros/src.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "avoidance_node.hpp"
#include "veer/avoidance/controller_config.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/perception/pipeline_params.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::rosnode {

// Everything the node is configured with.
struct NodeSetup {
  explicit NodeSetup(robot::RobotModel model) : robot(std::move(model)) {}

  robot::RobotModel robot;                          // chain and link shapes (padding included)
  std::vector<geometry::PlacedShape> static_scene;  // known static shapes, base frame
  // Learn the static shapes as the empty cell from the first frame's camera and pose (simulated cells: a real
  // cell's static scene is its crop box and known shapes).
  bool learn_static_shapes{false};
  perception::PipelineParams perception;
  avoidance::ControllerConfig controller;
  double speed_scale{0.5};
  Eigen::VectorXd max_acceleration;
  double min_depth_m{0.5};
  double max_depth_m{4.5};
  double camera_timeout_s{0.15};
};

/// The set-up from the parameters; throws veer::InputError naming the parameter or file when it is unusable.
[[nodiscard]] NodeSetup load_setup(const NodeParams& params);

}  // namespace veer::rosnode
