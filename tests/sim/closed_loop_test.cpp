#include "veer/sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "joint_plant.hpp"
#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/sim/follow_path_policy.hpp"

namespace veer::sim {
namespace {

// Tests render at a low resolution and simulate a few seconds; the suite uses Kinect V2 resolution.
RunOptions quick(bool replay = false) {
  RunOptions o;
  o.camera_width = 128;
  o.camera_height = 106;
  o.record_replay = replay;
  return o;
}

Scenario crossing(double duration) {
  Scenario s = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  s.duration_s = duration;
  return s;
}

const PolicyInfo& baseline() { return *find_policy("none"); }

TEST(ClosedLoop, IsDeterministicForTheSameScenarioAndSeed) {
  const Scenario s = crossing(2.0);
  const RunResult a = run_closed_loop(s, baseline(), quick(true));
  const RunResult b = run_closed_loop(s, baseline(), quick(true));
  const ReportJsonOptions no_timing{.timing = false};
  EXPECT_EQ(report_json(a.report, no_timing), report_json(b.report, no_timing));
  EXPECT_EQ(replay_json(s, a.report, a.frames, no_timing), replay_json(s, b.report, b.frames, no_timing));
  // The wall-clock fields are the only difference the timing option hides.
  EXPECT_NE(report_json(a.report).find("cycle_ms"), std::string::npos);
  EXPECT_EQ(report_json(a.report, no_timing).find("cycle_ms"), std::string::npos);
  // Another seed draws other camera noise, so the perceived hulls differ.
  Scenario other = s;
  other.seed = s.seed + 1;
  const RunResult c = run_closed_loop(other, baseline(), quick(true));
  EXPECT_NE(replay_json(s, a.report, a.frames, no_timing), replay_json(s, c.report, c.frames, no_timing));
}

TEST(ClosedLoop, TheBaselineWithoutAvoidanceCollidesInTheCrossingScenario) {
  const Scenario s = crossing(3.5);
  const RunResult r = run_closed_loop(s, baseline(), quick(true));
  EXPECT_EQ(r.report.policy, "none");
  EXPECT_FALSE(r.report.avoidance);
  EXPECT_TRUE(r.report.collided);
  EXPECT_LT(r.report.min_clearance, 0.0);
  EXPECT_GT(r.report.first_collision_s, 0.5);
  EXPECT_LT(r.report.first_collision_s, 3.0);
  EXPECT_EQ(r.report.stops, 0);
  EXPECT_EQ(r.report.replans, 0);
  // Frames exposed at 30 Hz from t = 0 that arrived (camera latency later) within the 3.5 s.
  const int arrived = static_cast<int>(std::floor((3.5 - s.latency.camera_s) * 30.0 + 1e-9)) + 1;
  EXPECT_EQ(r.report.frames, arrived);
  EXPECT_EQ(r.frames.size(), static_cast<std::size_t>(arrived));
  // The pipeline saw the forearm enter: a measured appear latency of a few frames at most.
  EXPECT_FALSE(std::isnan(r.report.appear_latency_s));
  EXPECT_LT(r.report.appear_latency_s, 0.5);
  EXPECT_GT(r.report.max_obstacles, 0);
  // Some frame shows a perceived hull near the true obstacle, and ground truth per frame matches the report.
  double min_frame_clearance = INFINITY;
  for (const auto& f : r.frames) min_frame_clearance = std::min(min_frame_clearance, f.clearance_true);
  EXPECT_GE(min_frame_clearance, r.report.min_clearance);
  EXPECT_LT(min_frame_clearance, 0.02);
}

// A scripted policy: follows, then from `t_stop` on asks for a protective stop.
class StopAt final : public Policy {
 public:
  explicit StopAt(double t) : t_(t) {}
  Decision step(const PolicyInput& in) override {
    Decision d;
    if (in.t_s >= t_ && in.new_frame) stopped_ = true;
    d.action = stopped_ ? Action::kStop : Action::kFollow;
    return d;
  }

 private:
  double t_;
  bool stopped_{false};
};

// Where the arm comes to rest when it brakes at t_apply on the undisturbed path (independent of the loop): the
// plant tracks the scenario's motion until then and brakes itself from there.
Eigen::VectorXd rest_after_stop(const Scenario& s, double t_apply) {
  const planning::JointMotionLimits limits{
      Eigen::Map<const Eigen::VectorXd>(s.robot.chain.velocity_limits().data(), s.robot.chain.dof()),
      plant_limits(s).max_acceleration};
  const planning::TimeParameterization tp(planning::JointPath(s.waypoints), limits, s.speed_scale);
  JointPlant plant(plant_limits(s), s.waypoints.front());
  plant.advance(tp, 0.0, t_apply);
  plant.set_braking(true);
  plant.advance(tp, t_apply, 3.0);
  return plant.q();
}

TEST(ClosedLoop, ExecutesAStopDecisionAtTheFrameItAnswers) {
  // The arm tracks its command until the stop acts, then brakes itself to rest (within the plant's settling).
  constexpr double kSettled = 1e-5;
  Scenario s = crossing(2.0);
  s.latency = {0.0, 0.0};
  StopAt policy(0.5);
  const RunResult r = run_closed_loop(s, policy, baseline(), quick(true));
  EXPECT_EQ(r.report.stops, 1);
  EXPECT_FALSE(r.report.reached_goal);
  EXPECT_FALSE(r.report.collided);  // the forearm arrives where the arm would have been
  // The frame captured at 0.5 s (frame 15 of 30 Hz) is the first the stop answers.
  const Eigen::VectorXd expected = rest_after_stop(s, 0.5);
  EXPECT_NEAR(r.report.final_goal_distance, (expected - s.goal()).cwiseAbs().maxCoeff(), kSettled);
  // With a fixed processing delay the same decision acts 0.1 s later: the arm gets farther.
  s.delay = {DelayMode::kFixed, 0.1};
  StopAt late(0.5);
  const RunResult d = run_closed_loop(s, late, baseline(), quick());
  const Eigen::VectorXd later = rest_after_stop(s, 0.6);
  EXPECT_NEAR(d.report.final_goal_distance, (later - s.goal()).cwiseAbs().maxCoeff(), kSettled);
  EXPECT_LT(d.report.final_goal_distance, r.report.final_goal_distance);
  // With the camera and command latencies: the frame exposed at 0.44 s (frame 13, at the first control step after
  // 13 / 30 s) arrives at 0.50 s; the stop it answers reaches the arm the command latency later, at 0.52 s.
  s.delay = {};
  s.latency = {0.06, 0.02};
  StopAt delayed(0.5);
  const RunResult e = run_closed_loop(s, delayed, baseline(), quick());
  EXPECT_NEAR(e.report.final_goal_distance, (rest_after_stop(s, 0.52) - s.goal()).cwiseAbs().maxCoeff(), kSettled);
}

// A scripted policy: at the first frame after `t`, sends the arm back to its start with a new path (or, with
// `wrong_start`, with a path that does not begin at the arm).
class ReturnHome final : public Policy {
 public:
  // `command_latency_s`: the path starts where the arm will be when it takes it (its velocity held).
  ReturnHome(double t, Eigen::VectorXd home, bool wrong_start, double command_latency_s)
      : t_(t), home_(std::move(home)), wrong_(wrong_start), latency_(command_latency_s) {}
  Decision step(const PolicyInput& in) override {
    Decision d;
    if (in.t_s >= t_ && in.new_frame && !sent_) {
      sent_ = true;
      const auto n = static_cast<Eigen::Index>(in.q.size());
      Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(in.q.data(), n) +
                          latency_ * Eigen::Map<const Eigen::VectorXd>(in.qdot.data(), n);
      if (wrong_) q[0] += 0.1;
      d.action = Action::kNewPath;
      d.path = planning::JointPath({q, home_});
    }
    return d;
  }

 private:
  double t_;
  Eigen::VectorXd home_;
  bool wrong_;
  double latency_;
  bool sent_{false};
};

TEST(ClosedLoop, FollowsANewPathAndRefusesOneThatDoesNotStartAtTheArm) {
  const Scenario s = crossing(3.0);
  ReturnHome home(0.5, s.waypoints.front(), false, s.latency.command_s);
  const RunResult r = run_closed_loop(s, home, baseline(), quick());
  EXPECT_EQ(r.report.replans, 1);
  EXPECT_EQ(r.report.rejected_decisions, 0);
  EXPECT_FALSE(r.report.reached_goal);
  // Back at the start: as far from the goal as the start is.
  EXPECT_NEAR(r.report.final_goal_distance, (s.waypoints.front() - s.goal()).cwiseAbs().maxCoeff(), 1e-5);

  ReturnHome wrong(0.5, s.waypoints.front(), true, s.latency.command_s);
  const RunResult w = run_closed_loop(crossing(4.0), wrong, baseline(), quick());
  EXPECT_EQ(w.report.replans, 0);
  EXPECT_EQ(w.report.rejected_decisions, 1);
  EXPECT_EQ(w.report.stops, 1);  // fail safe: the refused path stops the arm ...
  EXPECT_GT(w.report.time_stopped_s, 0.0);
  // ... until the policy says follow again (its next step), when the arm resumes.
  EXPECT_TRUE(w.report.reached_goal);
}

// A scripted policy that follows and reports fixed stage times of its own.
class TimedFollow final : public Policy {
 public:
  Decision step(const PolicyInput& /*in*/) override {
    Decision d;
    d.times.monitor_s = 0.001;
    return d;
  }
  [[nodiscard]] bool reports_stage_times() const override { return true; }
};

std::vector<std::string> stage_names(const Report& r) {
  std::vector<std::string> names;
  for (const auto& s : r.stages) names.push_back(s.name);
  return names;
}

TEST(ClosedLoop, SummarisesThePolicysOwnStagesOnlyWhenItReportsThem) {
  const Scenario s = crossing(0.5);
  const std::vector<std::string> pipeline = {"perception.cluster",        "perception.filter", "perception.hull",
                                             "perception.inner_deletion", "perception.total",  "perception.voxelize"};
  const RunResult baseline_run = run_closed_loop(s, baseline(), quick());
  std::vector<std::string> expected = pipeline;
  expected.push_back("policy.step");
  EXPECT_EQ(stage_names(baseline_run.report), expected);
  EXPECT_EQ(baseline_run.report.stages.back().ms.samples, baseline_run.report.frames);

  TimedFollow timed;
  const RunResult r = run_closed_loop(s, timed, baseline(), quick());
  expected = pipeline;
  for (const char* name :
       {"policy.local_goal", "policy.monitor", "policy.path_check", "policy.replan", "policy.step"}) {
    expected.push_back(name);
  }
  ASSERT_EQ(stage_names(r.report), expected);
  // The policy's own stages are sampled every control step (0.5 s at 100 Hz, both ends), its step per frame.
  const StageStats& monitor = r.report.stages[7];
  EXPECT_EQ(monitor.ms.samples, 51);
  EXPECT_DOUBLE_EQ(monitor.ms.median, 1.0);
  EXPECT_EQ(r.report.stages.back().ms.samples, r.report.frames);
  // Same run otherwise: the ground truth and frames agree with the baseline's.
  const ReportJsonOptions no_timing{.timing = false};
  EXPECT_EQ(report_json(baseline_run.report, no_timing), report_json(r.report, no_timing));
}

// A scene whose obstacle jumps into the workspace at 0.5 s and out again at 1.5 s, away from the arm.
Scenario jumping_ball(double duration) {
  Scenario base = crossing(duration);
  Scenario s = base;
  s.scene = Scene();
  for (const auto& st : base.scene.statics()) s.scene.add_static(st.name, st.shape);
  const Eigen::Vector3d out(0.0, 0.0, 1.5);
  s.scene.add_obstacle(
      "ball", {geometry::Sphere{0.08}, Eigen::Isometry3d(Eigen::Translation3d(1.1, 0.9, 0.3)), 0.0},
      Motion({{0.0, out}, {0.5, out}, {0.5001, Eigen::Vector3d::Zero()}, {1.5, Eigen::Vector3d::Zero()}, {1.5001, out}},
             "ball"));
  s.camera.noise = DepthNoise::none();
  return s;
}

TEST(ClosedLoop, MeasuresAppearAndClearLatencyOnAScriptedScene) {
  Scenario s = jumping_ball(2.2);
  FollowPathPolicy policy;
  const RunResult r = run_closed_loop(s, policy, baseline(), quick());
  ASSERT_EQ(r.report.obstacles.size(), 1u);
  const auto& o = r.report.obstacles[0];
  ASSERT_EQ(o.appear.size(), 1u);
  ASSERT_EQ(o.clear.size(), 1u);
  // Truth is sampled every control step: the first step after the jump.
  EXPECT_NEAR(o.appear[0].t_true_s, 0.51, 1e-9);
  EXPECT_NEAR(o.clear[0].t_true_s, 1.51, 1e-9);
  // Without processing delay the pipeline shows / drops the ball on the next camera frame: within the camera
  // latency plus one frame period plus one control step (frames are captured at control steps).
  const double frame = 1.0 / 30.0, step = 0.01, camera = s.latency.camera_s;
  EXPECT_GE(r.report.appear_latency_s, camera - 1e-9);
  EXPECT_LE(r.report.appear_latency_s, camera + frame + step + 1e-9);
  EXPECT_GE(r.report.clear_latency_s, camera - 1e-9);
  EXPECT_LE(r.report.clear_latency_s, camera + frame + step + 1e-9);
  EXPECT_EQ(r.report.appear_missed, 0);
  // A fixed processing delay of 0.05 s adds itself to both latencies, plus up to one busy cycle that a new
  // frame may have to wait for.
  s.delay = {DelayMode::kFixed, 0.05};
  const RunResult d = run_closed_loop(s, policy, baseline(), quick());
  EXPECT_GE(d.report.appear_latency_s, camera + 0.05 - 1e-9);
  EXPECT_LE(d.report.appear_latency_s, camera + 0.05 + 0.05 + frame + step + 1e-9);
  EXPECT_GE(d.report.clear_latency_s, camera + 0.05 - 1e-9);
  EXPECT_LE(d.report.clear_latency_s, camera + 0.05 + 0.05 + frame + step + 1e-9);
  EXPECT_GT(d.report.frames_skipped, 0);  // cycles of 0.05 s cannot keep up with 30 Hz
}

}  // namespace
}  // namespace veer::sim
