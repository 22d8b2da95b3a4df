#include "stage_statistics.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace veer::sim {
namespace {

std::vector<std::string> names(const Report& r) {
  std::vector<std::string> out;
  for (const auto& s : r.stages) out.push_back(s.name);
  return out;
}

TEST(StageStatistics, ListsOnlyTheStagesThatRanInNameOrder) {
  StageStatistics stats;
  perception::StageTimings frame;
  frame.filter_s = 0.001;
  frame.voxelize_s = 0.002;
  frame.cluster_s = 0.003;
  frame.inner_deletion_s = 0.004;
  frame.hull_s = 0.005;
  frame.total_s = 0.015;
  stats.record_perception(frame);
  stats.record_policy_step(0.0005);
  Report r;
  stats.write(r);
  // A baseline policy reports no stages of its own: only the pipeline's and its step.
  EXPECT_EQ(names(r), (std::vector<std::string>{"perception.cluster", "perception.filter", "perception.hull",
                                                "perception.inner_deletion", "perception.total", "perception.voxelize",
                                                "policy.step"}));
  EXPECT_DOUBLE_EQ(r.stages[0].ms.median, 3.0);  // cluster, ms
  EXPECT_DOUBLE_EQ(r.stages[4].ms.max, 15.0);    // total
  EXPECT_DOUBLE_EQ(r.stages[6].ms.mean, 0.5);    // policy.step

  avoidance::StageTimes step;
  step.monitor_s = 0.001;
  step.path_check_s = 0.002;
  stats.record_policy_stages(step);
  stats.record_policy_stages(avoidance::StageTimes{});
  stats.write(r);
  EXPECT_EQ(names(r), (std::vector<std::string>{"perception.cluster", "perception.filter", "perception.hull",
                                                "perception.inner_deletion", "perception.total", "perception.voxelize",
                                                "policy.local_goal", "policy.monitor", "policy.path_check",
                                                "policy.replan", "policy.step"}));
  const StageStats& monitor = r.stages[7];
  EXPECT_EQ(monitor.ms.samples, 2);
  EXPECT_DOUBLE_EQ(monitor.ms.median, 0.5);  // of 1 ms and a skipped stage's 0
  EXPECT_DOUBLE_EQ(monitor.ms.max, 1.0);
}

TEST(StageStatistics, SummarisesCyclesAndRendersApart) {
  StageStatistics stats;
  for (double s : {0.003, 0.001, 0.002}) stats.record_cycle(s, 0.5 * s);
  stats.record_render(0.02);
  Report r;
  stats.write(r);
  EXPECT_TRUE(r.stages.empty());
  EXPECT_EQ(r.cycle_ms.samples, 3);
  EXPECT_DOUBLE_EQ(r.cycle_ms.median, 2.0);
  EXPECT_DOUBLE_EQ(r.cycle_ms.max, 3.0);
  EXPECT_DOUBLE_EQ(r.cycle_cpu_ms.median, 1.0);
  EXPECT_EQ(r.render_ms.samples, 1);
  EXPECT_DOUBLE_EQ(r.render_ms.mean, 20.0);
}

TEST(StageStatistics, MeasuresWallClockAndThreadTime) {
  const auto start = StageClock::now();
  const double cpu_start = thread_cpu_s();
  volatile double x = 0.0;
  for (int i = 0; i < 2000000; ++i) x = x + 1e-9 * i;
  EXPECT_GT(seconds_since(start), 0.0);
  EXPECT_GT(thread_cpu_s(), cpu_start);
}

}  // namespace
}  // namespace veer::sim
