#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/sim/ground_truth.hpp"
#include "veer/sim/report.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// The run's ground truth, independent of the pipeline. Every control step: the true clearance between the arm
/// and the obstacles and the static shapes, collisions, time below the safe distance, the goal reached, and
/// whether each obstacle is in the workspace box; per processed frame, which obstacles the pipeline showed. Writes
/// these into the report's ground-truth and latency fields.
class GroundTruthRecorder {
 public:
  /// Speed (m/s) above which the arm's motion counts as closing in on an obstacle (time_approaching_below_safe_s).
  static constexpr double kApproachSpeed = 1e-3;

  /// For `scenario`'s robot, obstacles (names, in scene order), goal, safe distance and workspace box. The
  /// scenario must outlive the recorder.
  explicit GroundTruthRecorder(const Scenario& scenario);

  /// The truth at control step t (s) of period dt (s): the arm at q with true link shapes arm_W (the robot's
  /// collision shapes, in order), the obstacles obstacles_W (one per scene obstacle, in scene order) and the static
  /// shapes statics_W.
  /// Updates the report's ground-truth fields; returns the true arm-obstacle clearance, m (+inf: no obstacle).
  double record(double t, double dt, const Eigen::VectorXd& q, std::span<const geometry::PlacedShape> arm_W,
                std::span<const geometry::PlacedShape> obstacles_W, std::span<const geometry::PlacedShape> statics_W,
                Report& report);

  /// Per obstacle (scene order; at their shapes obstacles_W when the frame was captured), 1 when `set` represents
  /// it (see represented()), else 0, into `seen`.
  void represented_in(const perception::ObstacleSet& set, std::span<const geometry::PlacedShape> obstacles_W,
                      std::vector<char>& seen) const;
  /// A processed frame reached the policy at t (s); `seen` as represented_in() gave it.
  void observe_perception(double t, const std::vector<char>& seen);

  /// Writes each obstacle's appear / clear events and the worst latencies and misses into the report.
  void write_latencies(Report& report) const;

 private:
  const Scenario& scenario_;
  double represented_tolerance_m_;
  ClearanceMeter obstacle_meter_;
  ClearanceMeter static_meter_;
  ClearanceMeter approach_meter_;                      // the arm of the previous step against today's obstacles
  std::vector<geometry::PlacedShape> previous_arm_W_;  // the arm's shapes at the previous step
  std::vector<LatencyTracker> trackers_;               // one per obstacle
};

}  // namespace veer::sim
