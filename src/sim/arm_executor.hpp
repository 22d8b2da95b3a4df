#pragma once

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

/// The simulated arm executing a policy's decisions: a time-parameterised path that a decision retimes (follow,
/// scale speed, stop) or replaces (new path), continuous in position and path speed.
class ArmExecutor {
 public:
  /// Follows `path` at `speed_scale` of the chain's velocity limits (joint accelerations up to
  /// `max_acceleration`, rad/s^2 per joint) from t = 0. `chain` must outlive the executor. Throws veer::InputError when
  /// the path cannot be parameterised.
  ArmExecutor(const robot::KinematicChain& chain, planning::JointPath path, const Eigen::VectorXd& max_acceleration,
              double speed_scale);

  /// The arm's state at t (s), on the motion being executed.
  [[nodiscard]] planning::TrajectoryPoint state_at(double t) const { return trajectory_.state_at(t); }
  /// The motion being executed.
  [[nodiscard]] const planning::TimeParameterization& trajectory() const { return trajectory_; }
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
  bool take_path(const Decision& decision, double t_apply);

  const robot::KinematicChain& chain_;
  planning::JointMotionLimits limits_;
  double scenario_scale_;  // the speed scale a new path gets unless its decision asks for another
  planning::TimeParameterization trajectory_;
  Mode mode_{Mode::kNominal};
  double factor_{1.0};      // speed factor under kScaled
  double path_scale_{0.0};  // speed scale of the path being followed
  ExecutionCounts counts_;
};

}  // namespace veer::sim
