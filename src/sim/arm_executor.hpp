#pragma once

#include "joint_plant.hpp"
#include "veer/planning/time_parameterization.hpp"
#include "veer/robot/kinematic_chain.hpp"
#include "veer/sim/policy.hpp"

namespace veer::sim {

/// How often the executor changed the arm's motion, as the report counts it.
struct ExecutionCounts {
  int replans{0};             ///< new paths taken
  int stops{0};               ///< stop decisions taken while the arm was not stopping already
  int slowdowns{0};           ///< speed scaled below the current factor (or below full speed)
  int rejected_decisions{0};  ///< new paths refused (the arm stopped instead)
};

/// The simulated arm executing a policy's decisions. A decision retimes (follow, scale speed, stop) or replaces
/// (new path) the commanded motion, a time-parameterised path built from the arm's current state; the arm itself is
/// a JointPlant that tracks the commanded motion within its velocity, acceleration and jerk limits, so no command
/// makes it jump in velocity or acceleration: a stop is braking along the path.
class ArmExecutor {
 public:
  /// Follows `path` at `speed_scale` of the plant's velocity limits (the command's accelerations up to the plant's)
  /// from t = 0. `chain` must outlive the executor. Throws veer::InputError when the path cannot be parameterised
  /// or the limits are invalid.
  ArmExecutor(const robot::KinematicChain& chain, planning::JointPath path, const PlantLimits& limits,
              double speed_scale);

  /// Moves the arm on to time t (s, not before the last call's).
  void advance_to(double t);
  /// The arm's state at the time of the last advance_to(): q, qdot and qddot are the plant's; the path state is the
  /// command's.
  [[nodiscard]] planning::TrajectoryPoint state() const;
  /// The commanded motion.
  [[nodiscard]] const planning::TimeParameterization& trajectory() const { return trajectory_; }
  /// The arm.
  [[nodiscard]] const JointPlant& plant() const { return plant_; }
  /// Arc-length speed (rad/s) the command cruises at on its current segment at speed factor 1 (the path's speed
  /// scale of the velocity limits along the segment's direction).
  [[nodiscard]] double nominal_path_speed() const;
  /// True while the arm brakes to rest or holds there under a stop.
  [[nodiscard]] bool stopping() const { return mode_ == Mode::kStopping; }
  /// The changes counted so far.
  [[nodiscard]] const ExecutionCounts& counts() const { return counts_; }

  /// Executes `decision` from time t_apply (s) on. A new path that does not start at the arm (within
  /// kPathStartTolerance), leaves the joint limits or has another dimension is refused: the arm stops.
  void apply(const Decision& decision, double t_apply);

 private:
  enum class Mode { kNominal, kScaled, kStopping };

  void scale_speed(double factor, double t_apply);
  void stop(double t_apply);
  [[nodiscard]] planning::TimeParameterization braking_from_arm(double t) const;
  bool take_path(const Decision& decision, double t_apply);

  const robot::KinematicChain& chain_;
  planning::JointMotionLimits limits_;
  double scenario_scale_;  // the speed scale a new path gets unless its decision asks for another
  planning::TimeParameterization trajectory_;
  JointPlant plant_;
  double t_{0.0};  // time of the plant's state
  Mode mode_{Mode::kNominal};
  double factor_{1.0};      // speed factor under kScaled
  double path_scale_{0.0};  // speed scale of the path being followed
  ExecutionCounts counts_;
};

}  // namespace veer::sim
