#pragma once

#include <functional>
#include <vector>

#include "veer/sim/policy.hpp"
#include "veer/sim/replay.hpp"
#include "veer/sim/report.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// Settings of one run that are not part of the scenario.
struct RunOptions {
  bool record_replay{true};  ///< keep a ReplayFrame per processed camera frame
  /// > 0: render at this many pixels instead of the scenario camera's (same field of view), e.g. to keep tests
  /// short; the suite and benchmarks use the scenario's (Kinect V2) resolution.
  int camera_width{0};
  int camera_height{0};  ///< see camera_width
  /// Called after every control step with the simulated time and the scenario's duration (s), e.g. for a
  /// progress bar. May be empty.
  std::function<void(double t_s, double duration_s)> progress;
};

/// A run's report and, when recorded, its replay frames.
struct RunResult {
  Report report;                    ///< see Report
  std::vector<ReplayFrame> frames;  ///< one per processed camera frame (empty unless record_replay)
};

/// Runs `scenario` in closed loop with the policy `info` builds (info.make(scenario)).
///
/// Each control step k at t_k = k / control_rate (up to duration):
///  1. camera: when a frame is due (every 1 / camera rate), the depth camera renders the true scene at t_k: static
///     shapes, moving obstacles and the arm's own link shapes at q(t_k), with noise seeded by
///     frame_seed(scenario.seed, frame index). Only the newest undelivered frame is kept.
///  2. cycle: unless the previous cycle is still running (see ProcessingDelay), a waiting frame is processed by
///     the obstacle pipeline (self filter: the arm's link shapes at the frame's q; known static scene: the static
///     shapes) and the policy is stepped on the newest obstacle set. Its decision acts at t_k plus the cycle's
///     delay (0, the fixed delay or the measured compute time); until then the previous decision holds.
///  3. arm: executes the time-parameterised path (planning::TimeParameterization) under the decisions: follow
///     (scenario speed), scale speed, stop (brake to rest at full deceleration) or a new path (started with the
///     arm's speed along it; a path that does not start at the arm is refused and the arm stops).
///  4. ground truth, independent of the pipeline: true signed distance between the arm's true link shapes and
///     the true obstacle shapes (and the static shapes), collisions, goal reached, appear / clear latency.
/// Deterministic: same scenario (seed included) and policy, same report bit for bit except the wall-clock
/// fields, unless the delay is "measured". Throws veer::InputError when the scenario cannot be run (invalid
/// camera pose, path not parameterisable, the policy refusing its settings).
[[nodiscard]] RunResult run_closed_loop(const Scenario& scenario, const PolicyInfo& info,
                                        const RunOptions& options = {});

/// As above with a policy built by the caller; `label` names it in the report (label.make is not used).
[[nodiscard]] RunResult run_closed_loop(const Scenario& scenario, Policy& policy, const PolicyInfo& label,
                                        const RunOptions& options = {});

}  // namespace veer::sim
