#pragma once

#include <Eigen/Core>
#include <optional>

#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/report.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// How far the arm travelled against how far its global path goes: in joint space (Euclidean, rad) and at the
/// hand (the chain's tip link origin, m). The executed lengths add up the distance between the arm's
/// configurations (and hand positions) of consecutive control steps; the planned ones follow the global path at
/// kPlannedStep. Writes the report's path-length fields.
class PathLengthRecorder {
 public:
  /// Joint-space spacing (rad) of the planned path's samples (the hand's chords then differ from its arc by a
  /// relative 1e-7 or so on the suite's paths).
  static constexpr double kPlannedStep = 1e-3;

  /// The planned lengths of the scenario's global path. The scenario must outlive the recorder.
  explicit PathLengthRecorder(const Scenario& scenario);

  /// The arm at configuration q with link poses `poses` (forward kinematics of q) at the next control step.
  void record(const Eigen::VectorXd& q, const robot::LinkPoses& poses);

  /// Writes the executed and planned lengths and their ratios into the report.
  void write(Report& report) const;

 private:
  double planned_joint_{0.0};
  double planned_hand_{0.0};
  double joint_{0.0};
  double hand_{0.0};
  std::optional<Eigen::VectorXd> previous_q_;
  Eigen::Vector3d previous_hand_{Eigen::Vector3d::Zero()};
};

}  // namespace veer::sim
