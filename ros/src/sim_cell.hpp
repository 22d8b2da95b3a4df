// The simulated cell behind veer_sim_node: a scenario's closed loop (sim::run_closed_loop, with its arm executor
// and ground truth) whose decisions come over ROS. Each control step renders the camera frame when one is due,
// hands it and the arm's joint state to a CellLink (the ROS side), and executes the answer. This header includes
// neither ROS nor veer (see plain_messages.hpp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plain_messages.hpp"

namespace veer::rosnode {

/// The simulator's settings (docs/ros.md).
struct SimParams {
  std::string scenario;    ///< scenario file; "" for the built-in demo
  int width{0};            ///< > 0: camera resolution instead of the scenario's (same field of view)
  int height{0};           ///< ...
  double duration_s{0.0};  ///< > 0: instead of the scenario's duration
};

/// A controller's answer to one joint state.
struct SimAnswer {
  plain::JointTrajectory command;
  plain::Diagnostics diagnostics;
};

/// The ROS side of the loop: publishes and waits for the controller.
class CellLink {
 public:
  virtual ~CellLink() = default;
  /// Called once, at the first step: true once the controller is connected and answers.
  virtual bool connect() = 0;
  /// Publishes the arm's joint state, then a depth frame and its CameraInfo of the same stamp; the controller's
  /// answer to the frame (after its answer to the state), or none (timeout).
  virtual std::optional<SimAnswer> state_and_frame(const plain::JointState& state, const plain::Image& image,
                                                   const plain::CameraInfo& info) = 0;
  /// Publishes the arm's joint state; the controller's answer to it, or none (timeout).
  virtual std::optional<SimAnswer> state(const plain::JointState& state) = 0;
};

/// What the ROS side publishes once: the camera's pose, the start configuration and the task.
struct CellInfo {
  std::vector<std::string> joint_names;
  std::vector<double> start;      ///< the arm's configuration at t = 0
  plain::Transform camera_pose;   ///< base <- optical frame
  plain::CameraInfo camera_info;  ///< the camera's intrinsics (published before the first frame too)
  plain::JointTrajectory task;    ///< the global path (positions only)
  double duration_s{0.0};         ///< simulated time
};

/// One scenario, run in closed loop against a controller over a CellLink.
class SimulatedCell {
 public:
  /// Throws veer::InputError when the scenario cannot be read or run.
  explicit SimulatedCell(const SimParams& params);
  ~SimulatedCell();
  SimulatedCell(const SimulatedCell&) = delete;
  SimulatedCell& operator=(const SimulatedCell&) = delete;

  [[nodiscard]] const CellInfo& info() const;

  /// Runs the loop paced to the wall clock (stamps: the system clock at the first step plus t); returns the
  /// ground-truth report (JSON, as `veer simulate --report` writes it). `timeouts` counts steps the controller did not
  /// answer (the arm stopped).
  std::string run(CellLink& link, int& timeouts, bool& collided, bool& reached_goal);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace veer::rosnode
