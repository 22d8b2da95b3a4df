#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <vector>

#include "veer/avoidance/decision.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/sim/report.hpp"

namespace veer::sim {

/// The clock the run times its stages with.
using StageClock = std::chrono::steady_clock;

/// Wall-clock seconds from `start` until now.
[[nodiscard]] double seconds_since(StageClock::time_point start);

/// CPU time of the calling thread, s: unlike wall-clock time it does not grow when other processes preempt us.
[[nodiscard]] double thread_cpu_s();

/// The compute times of a run: per processed frame the pipeline's stages, the policy's step and the whole cycle;
/// per control step the policy's own stages; per captured frame the render. Every stage has a slot fixed at
/// compile time, so recording a sample is a push_back (no name building, no look-up); the names appear once, in
/// write().
class StageStatistics {
 public:
  /// The pipeline's stage times of one processed frame ("perception.filter" ... "perception.total").
  void record_perception(const perception::StageTimings& times);
  /// The policy's own stage times of one step ("policy.monitor", "policy.path_check", "policy.local_goal",
  /// "policy.replan"); only for a policy that reports them.
  void record_policy_stages(const avoidance::StageTimes& times);
  /// The wall-clock time of the policy's step on a new frame ("policy.step").
  void record_policy_step(double seconds);
  /// One frame's cycle (pipeline + policy step): wall-clock and thread CPU seconds.
  void record_cycle(double wall_s, double cpu_s);
  /// The time one frame took to render (simulator cost, not part of the cycle), s.
  void record_render(double seconds);

  /// Writes the statistics into the report: cycle_ms, cycle_cpu_ms, render_ms, and `stages` for every stage that
  /// recorded a sample, in name order.
  void write(Report& report) const;

 private:
  enum Stage : std::size_t {
    kFilter,
    kVoxelize,
    kCluster,
    kInnerDeletion,
    kHull,
    kPerceptionTotal,
    kMonitor,
    kPathCheck,
    kLocalGoal,
    kReplan,
    kPolicyStep,
    kStageCount
  };
  static constexpr std::array<const char*, kStageCount> kStageNames = {
      "perception.filter", "perception.voxelize", "perception.cluster", "perception.inner_deletion",
      "perception.hull",   "perception.total",    "policy.monitor",     "policy.path_check",
      "policy.local_goal", "policy.replan",       "policy.step"};

  std::array<std::vector<double>, kStageCount> stage_s_;
  std::vector<double> cycle_s_;      // wall-clock seconds per frame cycle
  std::vector<double> cycle_cpu_s_;  // thread CPU seconds per frame cycle
  std::vector<double> render_s_;     // wall-clock seconds per rendered frame
};

}  // namespace veer::sim
