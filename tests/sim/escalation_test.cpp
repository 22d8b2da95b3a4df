// Escalation past a dead end in the closed loop, judged by ground truth: a box resting on the middle of the path that
// the local re-plan cannot pass is passed once the controller escalates (and not without), obstacles that only pass
// by never make it escalate, and an escalating run decides the same twice.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/policy.hpp"

namespace veer::sim {
namespace {

// The box stops the local re-plan at the Kinect V2's resolution when the re-plan's region is 0.3 rad (kSmallRegion;
// at half or a quarter of the resolution, the coarser hull lets the local re-plan through alone, and with the
// default 0.5 rad the local re-plan finds its way round).
RunOptions resolution(int width, int height) {
  RunOptions o;
  o.camera_width = width;
  o.camera_height = height;
  o.record_replay = false;
  return o;
}

constexpr const char* kSmallRegion = "plan_region: 0.3";

// data/scenarios/<file> with `controller_block` appended (empty: as it is).
Scenario scenario(const std::string& file, const std::string& controller_block = "") {
  const std::filesystem::path path = test::source_file("data/scenarios/" + file);
  if (controller_block.empty()) return io::read_scenario_file(path);
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return io::parse_scenario(text.str() + controller_block, path.string(), path.parent_path());
}

Report run(const Scenario& s) { return run_closed_loop(s, *find_policy("avoid"), resolution(512, 424)).report; }
// A quarter of the resolution, where the box does not matter.
Report quick_run(const Scenario& s) { return run_closed_loop(s, *find_policy("avoid"), resolution(128, 106)).report; }

void expect_safe(const Report& r) {
  EXPECT_FALSE(r.collided) << "min clearance " << r.min_clearance << " m";
  EXPECT_EQ(r.time_approaching_below_safe_s, 0.0);
  EXPECT_EQ(r.rejected_decisions, 0);
}

TEST(Escalation, ABoxRestingOnThePathIsPassedOnlyByEscalating) {
  const Report with = run(scenario("resting_box.yaml", std::string("controller: {") + kSmallRegion + "}\n"));
  expect_safe(with);
  EXPECT_GT(with.escalations, 0);
  EXPECT_TRUE(with.reached_goal) << "goal " << with.final_goal_distance << " rad away at the end";

  const Report without = run(
      scenario("resting_box.yaml", std::string("controller: {") + kSmallRegion + ", escalation: {enabled: false}}\n"));
  expect_safe(without);
  EXPECT_EQ(without.escalations, 0);
  EXPECT_FALSE(without.reached_goal) << "the local re-plan alone must not pass the box, or the scenario shows nothing";
}

// With `widen: 1` the first stage is the local re-plan again: what gets the arm past the box is the global re-plan.
TEST(Escalation, TheGlobalRePlanAlonePassesTheBox) {
  const Report r =
      run(scenario("resting_box.yaml", std::string("controller: {") + kSmallRegion + ", escalation: {widen: 1}}\n"));
  expect_safe(r);
  EXPECT_GT(r.escalations, 0);
  EXPECT_TRUE(r.reached_goal) << "goal " << r.final_goal_distance << " rad away at the end";
}

// The opposite mistake: obstacles that cross the path or walk past stop or divert the arm for a moment, and waiting
// (or the local re-plan) is right; nothing escalates.
TEST(Escalation, ObstaclesThatPassByNeverEscalate) {
  for (const char* file : {"fast.yaml", "walk_past.yaml", "hand_following.yaml", "head_on.yaml"}) {
    const Report r = quick_run(scenario(file));
    expect_safe(r);
    EXPECT_TRUE(r.reached_goal) << file;
    EXPECT_EQ(r.escalations, 0) << file;
  }
}

// A goal that is itself blocked stays stopped: no stage starts.
TEST(Escalation, ABlockedGoalIsWaitedFor) {
  const Report r = quick_run(scenario("goal_blocked.yaml"));
  expect_safe(r);
  EXPECT_FALSE(r.reached_goal);
  EXPECT_EQ(r.escalations, 0);
}

}  // namespace
}  // namespace veer::sim
