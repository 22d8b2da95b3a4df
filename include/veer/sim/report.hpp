#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "veer/avoidance/decision.hpp"
#include "veer/sim/ground_truth.hpp"

namespace veer::sim {

/// Order statistics of a set of durations, in milliseconds (all 0 when there are no samples).
struct TimingStats {
  int samples{0};      ///< number of measurements
  double median{0.0};  ///< ms
  double p99{0.0};     ///< ms, nearest-rank 99th percentile
  double max{0.0};     ///< ms
  double mean{0.0};    ///< ms

  /// Statistics of `seconds` (wall-clock durations in s).
  [[nodiscard]] static TimingStats of_seconds(std::vector<double> seconds);
};

/// Statistics of one named stage of the cycle.
struct StageStats {
  std::string name;  ///< e.g. "perception.filter", "policy.monitor"
  TimingStats ms;    ///< per cycle that ran the stage
};

/// Appear / clear latencies of one true obstacle (see LatencyTracker).
struct ObstacleLatency {
  std::string name;                  ///< the obstacle's name in the scenario, e.g. "obstacles[0]"
  std::vector<LatencyEvent> appear;  ///< entering the workspace box until perceived
  std::vector<LatencyEvent> clear;   ///< leaving it until dropped
};

/// Outcome of one closed-loop run: ground truth, decisions, perception and compute time. Lengths in m, times in
/// s (cycle times in ms). Fields that have no value (e.g. time_to_goal when the goal was not reached) are NaN and
/// written as JSON null.
struct Report {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::string scenario;                 ///< scenario name
  std::string description;              ///< scenario description
  std::string source;                   ///< scenario file
  std::string robot;                    ///< RobotSource::describe()
  std::string policy;                   ///< policy name ("none" = no avoidance)
  std::string policy_summary;           ///< its one-line description
  bool avoidance{false};                ///< false when the policy does not avoid (the baseline)
  std::uint64_t seed{0};                ///< the scenario's seed
  double duration_s{0.0};               ///< simulated time
  double control_rate_hz{0.0};          ///< control steps per second
  double camera_rate_hz{0.0};           ///< camera frames per second
  int camera_width{0};                  ///< pixels
  int camera_height{0};                 ///< pixels
  std::string delay;                    ///< "none", "fixed <s>" or "measured"
  double safe_distance{0.0};            ///< m
  bool expect_feasible{true};           ///< ScenarioExpectation::feasible
  bool expect_baseline_collides{true};  ///< ScenarioExpectation::baseline_collides

  // Ground truth (every control step, true shapes without padding).
  bool collided{false};                ///< true distance <= 0 at some control step
  double first_collision_s{kNaN};      ///< time of the first such step
  double collision_time_s{0.0};        ///< total time in collision (steps x control period)
  double min_clearance{kNaN};          ///< m, smallest true arm-obstacle distance (negative: penetration depth)
  double min_clearance_s{kNaN};        ///< when it occurred
  std::string min_clearance_link;      ///< link carrying the arm shape of that pair
  std::string min_clearance_obstacle;  ///< obstacle of that pair
  double time_below_safe_s{0.0};       ///< total time with true clearance below safe_distance
  /// Total time with true clearance below safe_distance while the arm's own motion closed it faster than 1 mm/s
  /// (the clearance change of the arm's step, obstacles held where they are): the speed and separation promise is
  /// that this stays 0.
  double time_approaching_below_safe_s{0.0};
  double min_static_clearance{kNaN};  ///< m, smallest true distance between the arm and the static shapes
  bool reached_goal{false};           ///< the arm got within 1e-3 rad (max-norm) of the goal
  double time_to_goal{kNaN};          ///< s, first time it did
  double planned_time_to_goal{kNaN};  ///< s, the global path's duration at the scenario's speed, undisturbed
  double time_ratio{kNaN};            ///< time_to_goal / planned_time_to_goal (NaN: goal not reached)
  double final_goal_distance{kNaN};   ///< rad, max-norm distance to the goal at the end of the run
  bool inexact_ground_truth{false};   ///< some distance was only bounded (lower bound used)

  // Decisions (as executed).
  int replans{0};              ///< new paths taken
  int stops{0};                ///< times the arm was told to stop while it was not stopping already
  int slowdowns{0};            ///< times the speed was scaled down from the full scenario speed
  int rejected_decisions{0};   ///< decisions the simulator refused (e.g. a new path away from the arm): it stopped
  double time_stopped_s{0.0};  ///< total time under a stop decision
  double max_joint_acceleration_rad_s2{0.0};  ///< largest |joint acceleration| the simulated arm executed
  double max_joint_jerk_rad_s3{0.0};          ///< largest |joint jerk| the simulated arm executed
  double max_tracking_error_rad{0.0};         ///< largest |joint position - command| (the plant's lag)
  /// Speed and separation monitoring at the step where the controller measured its smallest clearance (the
  /// decision's terms; all 0 for a policy that does not monitor).
  double separation_clearance_m{kNaN};
  avoidance::Separation separation_at_closest;
  int predicted_collisions{0};  ///< steps whose decision reported a collision ahead
  int escalations{0};           ///< steps whose decision escalated past a dead end (Decision::escalated)

  // Productivity: how far the arm went (over the whole run) against its global path.
  double joint_path_length_rad{0.0};           ///< executed, joint space (Euclidean), rad
  double hand_path_length_m{0.0};              ///< executed by the hand (the chain's tip link origin), m
  double planned_joint_path_length_rad{kNaN};  ///< the global path's, rad
  double planned_hand_path_length_m{kNaN};     ///< the hand's along the global path, m
  double joint_path_length_ratio{kNaN};        ///< executed / planned, joint space (NaN: planned length 0)
  double hand_path_length_ratio{kNaN};         ///< executed / planned, hand

  // Perception and compute.
  int frames{0};                    ///< camera frames processed by the pipeline
  int frames_skipped{0};            ///< frames overwritten by a newer one while the previous cycle was still running
  int frames_unusable{0};           ///< processed frames whose status was neither ok nor hull fallback
  int frames_blind{0};              ///< of those, frames whose workspace was too hidden (FrameStatus::kBlind)
  int frames_rejected{0};           ///< of those, frames with a non-finite or backward timestamp (kRejectedTimestamp)
  double max_blind_fraction{kNaN};  ///< largest blind fraction of a processed frame (NaN: none computed)
  int max_obstacles{0};             ///< largest number of perceived obstacle clusters in a frame
  TimingStats cycle_ms;  ///< per processed frame: pipeline + the policy's step on it (depth image to decision)
  /// The same cycles in CPU time of the simulating thread: what the cycle costs without the preemption that
  /// wall-clock times include on a loaded machine.
  TimingStats cycle_cpu_ms;
  std::vector<StageStats> stages;          ///< pipeline stages ("perception.*") and the policy's ("policy.*")
  TimingStats render_ms;                   ///< simulator cost of rendering a depth frame (not part of the cycle)
  double appear_latency_s{kNaN};           ///< worst measured appear latency over all obstacles (NaN: none measured)
  double clear_latency_s{kNaN};            ///< worst measured clear latency over all obstacles (NaN: none measured)
  int appear_missed{0};                    ///< obstacle visits to the workspace that the pipeline never showed
  int clear_missed{0};                     ///< departures after which the pipeline still showed the obstacle at the end
  std::vector<ObstacleLatency> obstacles;  ///< per obstacle events
};

/// What report_json() writes.
struct ReportJsonOptions {
  /// Include wall-clock fields (cycle_ms, cycle_cpu_ms, stages, render_ms). Without them the JSON of a run is a pure
  /// function of the scenario and seed (for delay modes other than "measured"), bit for bit.
  bool timing{true};
};

/// The report as one JSON object (field names as in Report; NaN as null).
[[nodiscard]] std::string report_json(const Report& report, const ReportJsonOptions& options = {});

/// A short human summary (a few lines) of the report for the terminal.
[[nodiscard]] std::string report_summary(const Report& report);

}  // namespace veer::sim
