// The scenario suite as a test: every scenario in data/scenarios run in closed loop with the avoidance controller
// (the honest defaults: plant limits, latencies, the scenario's camera at its full resolution), judged by ground
// truth. The promise: no contact, never closing in on an obstacle inside the safe distance, every feasible goal
// reached, and the executed motion within the plant's limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/plant_limits.hpp"
#include "veer/sim/policy.hpp"

namespace veer::sim {
namespace {

std::vector<std::string> suite_files() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(test::source_file("data/scenarios"))) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Scenarios whose feasible goal the controller does not reach yet, and why. Safety is asserted for them as for
// every other; that the goal stays unreached is asserted too, so that the day it is reached this list must shrink.
const std::map<std::string, std::string> kGoalNotReachedYet = {};

// Scenarios in which the arm still touches the static scene (the table), and why. That it still does is asserted,
// so that the day it no longer does this list must shrink; every other scenario must keep off it.
const std::map<std::string, std::string> kTouchesTheStaticSceneYet = {};

// How far (rad, any joint) the arm may lag or overshoot the path it was given: new paths start from the arm's
// momentum, so the paths the controller checked are the ones the arm follows, up to the servo's lag and the stops'
// own braking (the old rule, which dropped the velocity a new path did not carry, let the arm run 0.32 rad off).
constexpr double kMaxTrackingError = 0.2;

class SuiteOutcome : public testing::TestWithParam<std::string> {};

TEST_P(SuiteOutcome, AvoidanceKeepsItsPromiseByGroundTruth) {
  const std::filesystem::path file = test::source_file("data/scenarios/" + GetParam());
  const Scenario s = io::read_scenario_file(file);
  const PolicyInfo* avoid = default_policy();
  ASSERT_NE(avoid, nullptr);
  RunOptions options;
  options.record_replay = false;
  const Report r = run_closed_loop(s, *avoid, options).report;
  EXPECT_FALSE(r.collided) << file << ": first contact at " << r.first_collision_s << " s";
  EXPECT_EQ(r.time_approaching_below_safe_s, 0.0) << file << ": the arm closed in inside the safe distance";
  if (const auto known = kGoalNotReachedYet.find(GetParam()); known != kGoalNotReachedYet.end()) {
    EXPECT_FALSE(r.reached_goal) << file << ": now reached; take it off kGoalNotReachedYet (" << known->second << ")";
  } else if (s.expect.feasible) {
    EXPECT_TRUE(r.reached_goal) << file << ": a feasible goal was not reached";
  }
  if (const auto known = kTouchesTheStaticSceneYet.find(GetParam()); known != kTouchesTheStaticSceneYet.end()) {
    EXPECT_LT(r.min_static_clearance, 0.0)
        << file << ": now off the static scene; take it off kTouchesTheStaticSceneYet (" << known->second << ")";
  } else {
    EXPECT_FALSE(r.min_static_clearance < 0.0)
        << file << ": the arm reached " << -r.min_static_clearance << " m into the static scene";
  }
  const PlantLimits limits = plant_limits(s);
  EXPECT_LE(r.max_joint_acceleration_rad_s2, limits.max_acceleration.maxCoeff() + 1e-9) << file;
  EXPECT_LE(r.max_joint_jerk_rad_s3, limits.max_jerk.maxCoeff() + 1e-9) << file;
  EXPECT_EQ(r.rejected_decisions, 0) << file << ": the controller issued a path the arm could not take";
  EXPECT_LE(r.max_tracking_error_rad, kMaxTrackingError) << file << ": the arm ran off the paths it was given";
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  std::replace_if(
      name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SuiteOutcome, testing::ValuesIn(suite_files()), test_name);

}  // namespace
}  // namespace veer::sim
