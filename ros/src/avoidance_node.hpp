// The avoidance node without its ROS plumbing: plain messages in, the command and the status out. veer_node feeds
// it from topics and tf; `veer replay-bag` feeds it from a bag, so both take the same decisions on the same
// messages. This header includes neither ROS nor veer (it is used from C++17 and C++20 code; see plain_messages.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plain_messages.hpp"

namespace veer::sim {
struct ReplayFrame;
}

namespace veer::rosnode {

/// The node's parameters (docs/ros.md). A scenario gives the robot, static shapes, perception and controller
/// settings of a simulated cell; otherwise the robot is a built-in one or a URDF chain.
struct NodeParams {
  std::string scenario;               ///< scenario file, "builtin" for the default demo, "" for none
  std::string robot;                  ///< built-in robot name (when no scenario and no URDF), default baxter_left
  std::string urdf_text;              ///< robot_description, with base_link and tip_link
  std::string base_link;              ///< chain base (the world frame)
  std::string tip_link;               ///< chain tip
  std::string controller_config;      ///< file with a `controller:` block's fields, read over the defaults; "" for none
  std::vector<double> crop_min;       ///< workspace crop box corner (3 values, base frame), empty for the default
  std::vector<double> crop_max;       ///< ...
  std::vector<double> goal;           ///< goal configuration (chain order), empty when the task comes on a topic
  std::optional<double> speed_scale;  ///< fraction of the velocity limits for the command's timing
  std::optional<double> camera_timeout_s;  ///< no frame for this long before a joint state's stamp: stop
  bool stream{false};                      ///< fill StepAnswer's position and velocity streams
  double control_period_s{0.01};           ///< the streams' period (s, > 0)
};

/// What RViz shows of a step (base frame, metres; flat x, y, z triples), filled when markers are on.
struct StepMarkers {
  std::vector<double> hull_triangles;  ///< the perceived obstacle hulls, three vertices per triangle
  std::vector<double> closest_pair;    ///< arm point, obstacle point (empty: no obstacle)
  std::vector<double> tip_path;        ///< the tip along the path being followed, one point per waypoint
  std::vector<double> local_goal;      ///< the tip at the local goal of a re-plan (empty: none)
};

/// What the node publishes for one controller step.
struct StepAnswer {
  std::string action;              ///< "follow", "replan", "slow", "stop"
  std::string reason;              ///< e.g. "clear", "stale_data"
  plain::JointTrajectory command;  ///< for a joint_trajectory_controller
  plain::Diagnostics diagnostics;  ///< decision, clearance, cycle time, frame age
  bool used_new_frame{false};      ///< the step saw a frame no earlier step had seen
  plain::Time frame_stamp;         ///< stamp of the newest frame (zero when none)
  double cycle_s{0.0};             ///< wall time of the pipeline on that frame plus this step, when used_new_frame
  StepMarkers markers;             ///< see set_markers
  /// With NodeParams::stream: the setpoint of the period (command_stream.hpp). The position is empty before the
  /// first joint state (no configuration to hold); the velocity is then zero.
  std::vector<double> stream_position;
  std::vector<double> stream_velocity;
};

/// The avoidance node's state: the robot, the newest frame's obstacles, the task and the controller.
class AvoidanceNode {
 public:
  /// Throws veer::InputError naming the parameter or file when the set-up is invalid.
  explicit AvoidanceNode(const NodeParams& params);
  ~AvoidanceNode();
  AvoidanceNode(const AvoidanceNode&) = delete;
  AvoidanceNode& operator=(const AvoidanceNode&) = delete;

  /// The chain's joint names, in order.
  [[nodiscard]] const std::vector<std::string>& joint_names() const;

  /// Each input returns its problem ("" when the message was used); a problem latches a fault that makes every
  /// step a stop until the same input delivers a usable message again. A frame that comes before the first
  /// CameraInfo or joint state is not used either; its problem starts with "waiting for" (not a bad message).
  std::string on_camera_info(const plain::CameraInfo& msg);
  /// Runs the obstacle pipeline on a depth frame seen from X_WC (base <- optical frame) and steps the controller on
  /// it at once with the newest joint state: `answer` (stamped with the frame's stamp) is always filled.
  std::string on_depth_image(const plain::Image& msg, const plain::Transform& X_WC, StepAnswer& answer);
  /// As on_depth_image for a point cloud in sensor frame S at X_WS.
  std::string on_point_cloud(const plain::PointCloud2& msg, const plain::Transform& X_WS, StepAnswer& answer);
  /// A new task replaces the old one (a bad one leaves none: stop).
  std::string on_task(const plain::JointTrajectory& msg);
  /// A problem of an input the node cannot read itself (e.g. tf): latched like the others under `input`.
  void input_fault(const std::string& input, const std::string& problem);

  /// Steps the controller at the joint state's stamp with the newest frame; `answer` is always filled (a stop
  /// when anything is wrong).
  std::string on_joint_state(const plain::JointState& msg, StepAnswer& answer);
  /// A fail-safe stop at `stamp` (the watchdog: no joint states), holding the last known configuration.
  [[nodiscard]] StepAnswer stop(const plain::Time& stamp, const std::string& why);

  /// Fill StepAnswer::markers from now on (costs forward kinematics per waypoint and a copy of the hulls).
  void set_markers(bool on);

  /// From now on append to `frames` one replay frame (veer/sim/replay.hpp) per step on a frame: the arm's link
  /// shapes at the joint state used, the frame's hulls, the closest pair and the decision (t_s: the frame's stamp;
  /// no ground truth). nullptr stops it. For `veer replay-bag --html`.
  void record_replay(std::vector<sim::ReplayFrame>* frames);

  /// Stamp of the newest joint state used (zero before the first).
  [[nodiscard]] plain::Time last_state_stamp() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace veer::rosnode
