#include "stage_statistics.hpp"

#include <algorithm>
#include <ctime>
#include <string>

namespace veer::sim {

double seconds_since(StageClock::time_point start) {
  return std::chrono::duration<double>(StageClock::now() - start).count();
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void StageStatistics::record_perception(const perception::StageTimings& t) {
  stage_s_[kFilter].push_back(t.filter_s);
  stage_s_[kVoxelize].push_back(t.voxelize_s);
  stage_s_[kCluster].push_back(t.cluster_s);
  stage_s_[kInnerDeletion].push_back(t.inner_deletion_s);
  stage_s_[kHull].push_back(t.hull_s);
  stage_s_[kPerceptionTotal].push_back(t.total_s);
}

void StageStatistics::record_policy_stages(const avoidance::StageTimes& t) {
  stage_s_[kMonitor].push_back(t.monitor_s);
  stage_s_[kPathCheck].push_back(t.path_check_s);
  stage_s_[kLocalGoal].push_back(t.local_goal_s);
  stage_s_[kReplan].push_back(t.replan_s);
}

void StageStatistics::record_policy_step(double seconds) { stage_s_[kPolicyStep].push_back(seconds); }

void StageStatistics::record_cycle(double wall_s, double cpu_s) {
  cycle_s_.push_back(wall_s);
  cycle_cpu_s_.push_back(cpu_s);
}

void StageStatistics::record_render(double seconds) { render_s_.push_back(seconds); }

void StageStatistics::write(Report& r) const {
  r.cycle_ms = TimingStats::of_seconds(cycle_s_);
  r.cycle_cpu_ms = TimingStats::of_seconds(cycle_cpu_s_);
  r.render_ms = TimingStats::of_seconds(render_s_);
  r.stages.clear();
  for (std::size_t i = 0; i < kStageCount; ++i) {
    if (!stage_s_[i].empty()) r.stages.push_back({kStageNames[i], TimingStats::of_seconds(stage_s_[i])});
  }
  std::sort(r.stages.begin(), r.stages.end(), [](const StageStats& a, const StageStats& b) { return a.name < b.name; });
}

}  // namespace veer::sim
