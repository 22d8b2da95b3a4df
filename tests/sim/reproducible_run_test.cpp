// Same scenario and seed, same run: inside the simulator the avoidance controller's re-plans and path checks are
// bounded by work (planner iterations, shortcut attempts, path-check samples), not by the wall clock, so two runs of
// the default demo agree bit for bit, in every report field but the wall-clock ones and in every decision.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/closed_loop.hpp"
#include "veer/sim/default_scenario.hpp"

namespace veer::sim {
namespace {

// The built-in default demo (data/scenarios/crossing.yaml), rendered at a quarter of the camera's resolution to
// keep the test short; at this size the controller still re-plans around the forearm (checked below).
Scenario demo() {
  return io::parse_scenario(std::string(default_scenario_yaml()), std::string(default_scenario_source()), ".");
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

RunOptions quick() {
  RunOptions o;
  o.camera_width = 128;
  o.camera_height = 106;
  o.record_replay = true;
  return o;
}

// What one step of the controller answered, without its stage times (wall clock).
struct StepRecord {
  double t_s{0.0};
  avoidance::Decision decision;
};

// The avoidance policy as `veer simulate` builds it, keeping every decision it makes.
class RecordingPolicy final : public Policy {
 public:
  explicit RecordingPolicy(const Scenario& s) : policy_(s) {}
  Decision step(const PolicyInput& input) override {
    Decision d = policy_.step(input);
    steps.push_back({input.t_s, d});
    return d;
  }
  [[nodiscard]] bool reports_stage_times() const override { return policy_.reports_stage_times(); }
  std::vector<StepRecord> steps;

 private:
  AvoidancePolicy policy_;
};

struct RecordedRun {
  RunResult result;
  std::vector<StepRecord> steps;
};

// One run with its own policy instance, labelled as the registry's "avoid".
RecordedRun run_recorded(const Scenario& s, const RunOptions& options = quick()) {
  RecordingPolicy policy(s);
  RunResult result = run_closed_loop(s, policy, *find_policy("avoid"), options);
  return {std::move(result), std::move(policy.steps)};
}

// Bit for bit: NaN (a field without a value) equals NaN, 0.0 and -0.0 differ.
void expect_same(const std::string& field, double a, double b) {
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << field << ": " << a << " vs " << b;
}
template <class T>
void expect_same(const std::string& field, const T& a, const T& b) {
  EXPECT_EQ(a, b) << field;
}
void expect_same(const std::string& field, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  ASSERT_EQ(a.size(), b.size()) << field;
  for (Eigen::Index i = 0; i < a.size(); ++i) expect_same(field + "[" + std::to_string(i) + "]", a[i], b[i]);
}

void expect_same_events(const std::string& field, const std::vector<LatencyEvent>& a,
                        const std::vector<LatencyEvent>& b) {
  ASSERT_EQ(a.size(), b.size()) << field;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    expect_same(at + ".t_true_s", a[i].t_true_s, b[i].t_true_s);
    expect_same(at + ".t_perceived_s", a[i].t_perceived_s, b[i].t_perceived_s);
    expect_same(at + ".interrupted", a[i].interrupted, b[i].interrupted);
  }
}

// Every field of the report except the wall-clock ones: cycle_ms, cycle_cpu_ms, stages and render_ms.
void expect_same_report(const Report& a, const Report& b) {
#define VEER_SAME(field) expect_same(#field, a.field, b.field)
  VEER_SAME(scenario);
  VEER_SAME(description);
  VEER_SAME(source);
  VEER_SAME(robot);
  VEER_SAME(policy);
  VEER_SAME(policy_summary);
  VEER_SAME(avoidance);
  VEER_SAME(seed);
  VEER_SAME(duration_s);
  VEER_SAME(control_rate_hz);
  VEER_SAME(camera_rate_hz);
  VEER_SAME(camera_width);
  VEER_SAME(camera_height);
  VEER_SAME(delay);
  VEER_SAME(safe_distance);
  VEER_SAME(expect_feasible);
  VEER_SAME(expect_baseline_collides);
  VEER_SAME(collided);
  VEER_SAME(first_collision_s);
  VEER_SAME(collision_time_s);
  VEER_SAME(min_clearance);
  VEER_SAME(min_clearance_s);
  VEER_SAME(min_clearance_link);
  VEER_SAME(min_clearance_obstacle);
  VEER_SAME(time_below_safe_s);
  VEER_SAME(min_static_clearance);
  VEER_SAME(reached_goal);
  VEER_SAME(time_to_goal);
  VEER_SAME(planned_time_to_goal);
  VEER_SAME(final_goal_distance);
  VEER_SAME(inexact_ground_truth);
  VEER_SAME(replans);
  VEER_SAME(stops);
  VEER_SAME(slowdowns);
  VEER_SAME(rejected_decisions);
  VEER_SAME(time_stopped_s);
  VEER_SAME(predicted_collisions);
  VEER_SAME(frames);
  VEER_SAME(frames_skipped);
  VEER_SAME(frames_unusable);
  VEER_SAME(max_obstacles);
  VEER_SAME(appear_latency_s);
  VEER_SAME(clear_latency_s);
  VEER_SAME(appear_missed);
  VEER_SAME(clear_missed);
#undef VEER_SAME
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const std::string at = "obstacles[" + std::to_string(i) + "]";
    expect_same(at + ".name", a.obstacles[i].name, b.obstacles[i].name);
    expect_same_events(at + ".appear", a.obstacles[i].appear, b.obstacles[i].appear);
    expect_same_events(at + ".clear", a.obstacles[i].clear, b.obstacles[i].clear);
  }
  // Fields added to the report later are in its JSON, which leaves out exactly the wall-clock fields.
  const ReportJsonOptions no_timing{.timing = false};
  EXPECT_EQ(report_json(a, no_timing), report_json(b, no_timing));
}

// The replay frames: what was seen and decided per camera frame (cycle_ms, wall clock, left out).
void expect_same_frames(const std::vector<ReplayFrame>& a, const std::vector<ReplayFrame>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string at = "frames[" + std::to_string(i) + "]";
    expect_same(at + ".t_s", a[i].t_s, b[i].t_s);
    expect_same(at + ".decision", a[i].decision, b[i].decision);
    expect_same(at + ".clearance_true", a[i].clearance_true, b[i].clearance_true);
    expect_same(at + ".hulls", a[i].hulls.size(), b[i].hulls.size());
    ASSERT_EQ(a[i].closest.has_value(), b[i].closest.has_value()) << at;
    if (a[i].closest) {
      expect_same(at + ".closest.distance", a[i].closest->distance, b[i].closest->distance);
      expect_same(at + ".closest.link", a[i].closest->link, b[i].closest->link);
      expect_same(at + ".closest.obstacle", a[i].closest->obstacle, b[i].closest->obstacle);
    }
  }
}

// Every step's decision, its new path included (stage times, wall clock, left out).
void expect_same_decisions(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string at = "step " + std::to_string(i) + " at t = " + std::to_string(a[i].t_s) + " s: ";
    const avoidance::Decision& x = a[i].decision;
    const avoidance::Decision& y = b[i].decision;
    expect_same(at + "t_s", a[i].t_s, b[i].t_s);
    expect_same(at + "action", x.action, y.action);
    expect_same(at + "reason", std::string(avoidance::to_string(x.reason)),
                std::string(avoidance::to_string(y.reason)));
    expect_same(at + "speed_factor", x.speed_factor, y.speed_factor);
    expect_same(at + "path_speed_scale", x.path_speed_scale, y.path_speed_scale);
    expect_same(at + "path_checked", x.path_checked, y.path_checked);
    expect_same(at + "replan_attempted", x.replan_attempted, y.replan_attempted);
    expect_same(at + "faults_caught", x.faults_caught, y.faults_caught);
    expect_same(at + "escalated", x.escalated, y.escalated);
    ASSERT_EQ(x.closest.has_value(), y.closest.has_value()) << at;
    if (x.closest) expect_same(at + "closest.distance", x.closest->distance, y.closest->distance);
    ASSERT_EQ(x.path.has_value(), y.path.has_value()) << at << "path";
    if (x.path) {
      ASSERT_EQ(x.path->waypoint_count(), y.path->waypoint_count()) << at << "path";
      for (int k = 0; k < x.path->waypoint_count(); ++k) {
        expect_same(at + "path.waypoint(" + std::to_string(k) + ")", x.path->waypoint(k), y.path->waypoint(k));
      }
    }
    if (::testing::Test::HasFailure()) return;  // the first step that differs is the one to read
  }
}

TEST(ReproducibleRun, TheDefaultDemoGivesTheSameReportAndDecisionsTwice) {
  const Scenario s = demo();
  ASSERT_EQ(s.delay.mode, DelayMode::kNone);
  const RecordedRun a = run_recorded(s);
  const RecordedRun b = run_recorded(s);  // the same process, another policy instance, caches and OMPL generators warm
  // The run exercises what used to read the clock: local re-plans.
  int replans_attempted = 0;
  for (const StepRecord& r : a.steps) replans_attempted += r.decision.replan_attempted ? 1 : 0;
  ASSERT_GT(replans_attempted, 0);
  ASSERT_GT(a.result.report.replans, 0);
  ASSERT_FALSE(a.result.frames.empty());
  expect_same_report(a.result.report, b.result.report);
  expect_same_frames(a.result.frames, b.result.frames);
  expect_same_decisions(a.steps, b.steps);
}

// Escalation's global re-plan runs in a worker thread; out of real time its result is taken up a fixed number of
// steps after the request, so an escalating run (data/scenarios/resting_box.yaml at the camera's resolution with a
// 0.3 rad re-plan region, where the box stops the local re-plan) decides the same twice.
TEST(ReproducibleRun, AnEscalatingRunGivesTheSameReportAndDecisionsTwice) {
  RunOptions full = quick();
  full.camera_width = 0;  // the scenario's camera
  full.camera_height = 0;
  // `widen: 1` leaves the way past the box to the global re-plan (tests/sim/escalation_test.cpp).
  const Scenario s = io::parse_scenario(read_text(test::source_file("data/scenarios/resting_box.yaml")) +
                                            "controller: {plan_region: 0.3, escalation: {widen: 1}}\n",
                                        "resting_box.yaml", test::source_file("data/scenarios"));
  const RecordedRun a = run_recorded(s, full);
  const RecordedRun b = run_recorded(s, full);
  ASSERT_GT(a.result.report.escalations, 0);
  expect_same_report(a.result.report, b.result.report);
  expect_same_frames(a.result.frames, b.result.frames);
  expect_same_decisions(a.steps, b.steps);
}

// The controller the simulator builds bounds its steps by work: no wall-clock budget, no deadline, unless the
// scenario measures its compute time.
TEST(ReproducibleRun, TheSimulatorTurnsTheWallClockLimitsOffUnlessTheDelayIsMeasured) {
  Scenario s = demo();
  const avoidance::ControllerConfig reproducible = scenario_controller_config(s);
  EXPECT_FALSE(reproducible.real_time);
  EXPECT_GT(reproducible.plan_max_iterations, 0);
  s.delay.mode = DelayMode::kFixed;
  EXPECT_FALSE(scenario_controller_config(s).real_time);
  s.delay.mode = DelayMode::kMeasured;
  EXPECT_TRUE(scenario_controller_config(s).real_time);
  EXPECT_TRUE(avoidance::ControllerConfig{}.real_time) << "real use keeps the real-time limits by default";
  // Without a cap nothing but the wall clock would end a re-plan: refused, naming the field, unless measured.
  Scenario uncapped = io::parse_scenario(
      std::string(default_scenario_yaml()) + "controller: {plan_max_iterations: 0}\n", "x.yaml", ".");
  try {
    (void)scenario_controller_config(uncapped);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.yaml: controller: plan_max_iterations: must be > 0"), std::string::npos)
        << e.what();
  }
  uncapped.delay.mode = DelayMode::kMeasured;
  EXPECT_EQ(scenario_controller_config(uncapped).plan_max_iterations, 0);
}

}  // namespace
}  // namespace veer::sim
