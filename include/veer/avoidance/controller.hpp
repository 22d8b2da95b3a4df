#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "veer/avoidance/controller_config.hpp"
#include "veer/avoidance/decision.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/joint_path.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::avoidance {

/// Everything one step sees. References are used during the step() call only.
struct ControllerInput {
  double t_s{0.0};               ///< time of the robot state, s (the clock of ObstacleSet::timestamp_s)
  std::span<const double> q;     ///< joint positions, rad (chain order)
  std::span<const double> qdot;  ///< joint velocities, rad/s
  /// The path the arm is executing: the global path, or the last Decision::path it switched to. Required.
  const planning::JointPath* path{nullptr};
  /// Arc length (rad) of the arm along `path`, from its executor; NaN: the point of `path` nearest to q.
  double path_s{0.0};
  /// The newest obstacle set (nullptr before the first frame). Frames are told apart by ObstacleSet::frame_id(),
  /// which every writer of a new frame renews; a set refilled by hand (fields written directly) needs new_frame.
  const perception::ObstacleSet* obstacles{nullptr};
  bool new_frame{false};  ///< `obstacles` holds a frame no earlier step has seen
  /// Arc-length speed (rad/s) the arm has on `path` at its position at speed factor 1 (the task's speed there);
  /// NaN: not known, taken as the fastest the joint velocity limits allow (speed and separation then assume the
  /// worst).
  double nominal_path_speed{std::numeric_limits<double>::quiet_NaN()};
};

/// Monotonic seconds, used only to time the stages and, in real time, to enforce ControllerConfig::deadline_s.
using StepClock = std::function<double()>;

/// The system's steady clock in seconds (the default StepClock).
[[nodiscard]] double steady_seconds();

/// The method, one step at a time: stage 1 measures the closest distance between every padded link shape and
/// every perceived obstacle hull (GJK, warm-started across steps); within the check distance, stage 2 checks
/// the rest of the executed path with the adaptive, tunnelling-free DCD (hulls, confirmed against the octree);
/// when it predicts a collision, stage 3 picks the local goal beyond it on the path, re-plans a local path to
/// it (OMPL, every edge proven by the DCD, against the obstacles and the static scene) and splices it in, so
/// that the arm rejoins its path at the local goal. Everything else fails safe (see Reason): missing, unusable
/// or stale data, no way around, an overrun. The rules, thresholds and their defaults are in docs/avoidance.md.
///
/// A deterministic state machine: each step's decision is a function of its input and of the memory earlier steps
/// left (the frame being measured, the obstacles' tracked velocities, the protective-stop latch, the step aside under
/// way, the last issued path, a failed re-plan, an escalation under way; see src/avoidance/controller_state.hpp). No
/// I/O, time comes in with the input; the one thread is an escalation's global re-plan, on its own copies, taken up a
/// fixed number of steps after its request out of real time. Decisions depend on the clock only through the
/// wall-clock limits, the deadline and the re-plans' budgets (ControllerConfig::real_time off makes them depend on the
/// inputs and the seed alone). One robot description is shared by all its collision queries. Not thread-safe.
class Controller {
 public:
  /// Takes the robot (its collision model's padding is the arm's safety margin), the known static scene (what
  /// the global path was planned against; re-planned paths keep config.static_clearance_m from it) and the
  /// settings. Throws veer::InputError when the settings are invalid (ControllerConfig::validate), the model does
  /// not fit the chain, a static shape is invalid or a joint has no finite limits.
  Controller(robot::RobotModel robot, std::span<const geometry::PlacedShape> static_scene, ControllerConfig config,
             StepClock clock = steady_seconds);
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  /// The decision for this step. Never throws; faults become a stop with their reason.
  [[nodiscard]] Decision step(const ControllerInput& input);

  /// The settings used.
  [[nodiscard]] const ControllerConfig& config() const;
  /// The robot used.
  [[nodiscard]] const robot::RobotModel& robot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace veer::avoidance
