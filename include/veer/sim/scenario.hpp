#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "veer/avoidance/controller_config.hpp"
#include "veer/perception/camera_model.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/robot_model.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/plant_limits.hpp"
#include "veer/sim/scene.hpp"

namespace veer::sim {

/// Where a scenario's robot comes from (as written in the file; the model itself is Scenario::robot).
struct RobotSource {
  std::string builtin;         ///< "baxter_left" or "baxter_right"; empty when the robot is a URDF chain
  std::filesystem::path urdf;  ///< the URDF file (resolved against the scenario's directory), when builtin is empty
  std::string base;            ///< URDF chain's base link (the world frame)
  std::string tip;             ///< URDF chain's tip link

  /// "baxter_left", or "urdf FILE base->tip".
  [[nodiscard]] std::string describe() const;
};

/// The simulated depth camera of a scenario: where it is, how often it delivers and how noisy it is.
struct ScenarioCamera {
  Eigen::Vector3d position{Eigen::Vector3d(1.8, 0.3, 0.6)};  ///< centre of projection, world, m
  Eigen::Vector3d look_at{Eigen::Vector3d(0.6, 0.3, 0.0)};   ///< point on the optical axis, world, m
  double rate_hz{30.0};                                      ///< frames per second, > 0
  int width{512};   ///< pixels; the field of view stays Kinect V2's (70.6 x 60 degrees) at any size
  int height{424};  ///< pixels
  DepthNoise noise{DepthNoise::kinect_v2()};  ///< depth noise and dropout

  /// Pinhole model: Kinect V2's fields of view and depth range (0.5 - 4.5 m) at width x height pixels.
  [[nodiscard]] perception::CameraModel model() const;
  /// Pose X_WC of the optical frame (z towards look_at, image up as close to world +z as possible).
  /// Throws veer::InputError when look_at == position or the axis is vertical.
  [[nodiscard]] Eigen::Isometry3d pose() const;
};

/// How the closed loop accounts for the time the pipeline and the decision take.
enum class DelayMode {
  kNone,      ///< decisions act at the instant of the frame they answer (deterministic)
  kFixed,     ///< every camera cycle takes ProcessingDelay::fixed_s (deterministic)
  kMeasured,  ///< every cycle takes the wall-clock time it measured (realistic, not reproducible bit for bit)
};

/// Simulated processing latency: the decision of a cycle acts only once its compute time has passed,
/// and frames that arrive meanwhile wait (only the newest is kept, like a driver with a queue of one).
struct ProcessingDelay {
  DelayMode mode{DelayMode::kNone};  ///< see DelayMode
  double fixed_s{0.0};               ///< seconds per camera cycle for kFixed, >= 0
};

/// Latencies of the loop, s: a camera frame reaches the pipeline `camera_s` after its exposure, and a decision
/// starts acting `command_s` after it was made (a joint controller's command latency). Kinect V2-class cameras
/// deliver 50-100 ms after exposure; joint controllers start 10-30 ms after a command.
struct Latency {
  double camera_s{0.06};
  double command_s{0.02};
};

/// What a scenario is meant to show; the suite checks runs against it.
struct ScenarioExpectation {
  /// The goal can be reached without collision (false: e.g. an obstacle that stays on the goal, where the
  /// right outcome is to stop and wait).
  bool feasible{true};
  /// Following the path without avoidance (policy "none") hits the obstacle: the scenario needs avoidance.
  bool baseline_collides{true};
};

/// A scenario's request to plan its global path against its static shapes instead of the straight line
/// (`plan:` in the file; see sim::prepare_scenario).
struct GlobalPlanRequest {
  planning::PlannerOptions options{planning::global_planner_options()};  ///< planner and budget
  double clearance_m{0.02};                                              ///< kept from the static shapes, >= 0
  std::uint32_t seed{1};                                                 ///< same seed, same path
};

/// A closed-loop simulation set-up, as read from a scenario file (io/scenario_file.hpp, format in
/// data/scenarios/README.md): the robot, its global path, the world, the camera and the run's settings.
/// Immutable description; SI units; the world frame is the robot's base frame.
struct Scenario {
  /// A scenario for `robot` with every other field at its default (no path, empty scene).
  explicit Scenario(robot::RobotModel model) : robot(std::move(model)) {}

  std::string name;         ///< e.g. "crossing-arm"
  std::string description;  ///< one line for tables; may be empty
  std::string source;       ///< where it was read from (file name, or "built-in default"), for messages

  RobotSource robot_source;  ///< how the robot was named in the file
  robot::RobotModel robot;   ///< kinematic chain and true (unpadded) link shapes
  /// Global path in joint space (rad): the start configuration first, then the goal or the given waypoints.
  /// Every waypoint has robot.chain.dof() values within the joint limits.
  std::vector<Eigen::VectorXd> waypoints;
  double speed_scale{0.5};           ///< fraction of the joint velocity limits, (0, 1]
  Eigen::VectorXd max_acceleration;  ///< rad/s^2 per joint, each > 0
  Eigen::VectorXd max_jerk;          ///< rad/s^3 per joint, each > 0
  /// Servo lag of the simulated joints behind their command (first-order time constant, s, >= 0; 0 = none).
  double tracking_time_constant_s{0.0};
  Latency latency;  ///< camera and command latency

  Scene scene;                    ///< static shapes and moving obstacles
  ScenarioCamera camera;          ///< the only way the pipeline sees the obstacles
  double safe_distance{0.10};     ///< m, > 0: clearance the method must keep (reference of reports and plots)
  double duration_s{20.0};        ///< simulated time, s, > 0
  std::uint64_t seed{1};          ///< drives the camera noise; same scenario and seed, same run
  double control_rate_hz{100.0};  ///< control steps per second, >= camera.rate_hz
  ProcessingDelay delay;          ///< see ProcessingDelay
  /// Perception settings; crop_W is the monitored workspace box (appear / clear latency refer to it).
  perception::PipelineParams perception;
  /// The scenario's `controller:` block, read over scenario_controller_defaults() when the file was read; empty
  /// when the file has none (then the controller gets those defaults).
  std::optional<avoidance::ControllerConfig> controller;
  /// The scenario's `plan:` block: the global path is still to be planned (sim::prepare_scenario) from the start
  /// to the goal; empty once planned, or when the path is given.
  std::optional<GlobalPlanRequest> plan;
  ScenarioExpectation expect;  ///< what the scenario is meant to show

  /// The global path's goal configuration (the last waypoint).
  [[nodiscard]] const Eigen::VectorXd& goal() const { return waypoints.back(); }
};

/// Acceleration limit (rad/s^2) given to every joint when a scenario does not set one: a moderate value for
/// Baxter-class arms (Rethink's MoveIt configuration allows more), so that braking from full scaled speed takes
/// well under half a second.
inline constexpr double kDefaultMaxAcceleration = 4.0;

/// Jerk limit (rad/s^3) given to every joint when a scenario does not set one: the acceleration limit is reached in
/// 40 ms, as smooth as a position-controlled Baxter-class joint (Baxter's own limit is not published).
inline constexpr double kDefaultMaxJerk = 100.0;

/// Velocity, acceleration and jerk limits of the scenario's simulated arm: the chain's velocity limits (the URDF's,
/// or Baxter's published ones for the built-in arms) and the scenario's max_acceleration, max_jerk and tracking
/// time constant (the defaults above where a vector is empty).
[[nodiscard]] PlantLimits plant_limits(const Scenario& scenario);

}  // namespace veer::sim
