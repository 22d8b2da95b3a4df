// The closed loop: each control step drives the stages in order and the run's report is assembled from them at
// the end. One file per stage:
//   arm_executor           the commanded motion under the decisions (follow, scale speed, stop, new path) and
//                          the arm that tracks it within its velocity, acceleration and jerk limits (joint_plant)
//   ground_truth_recorder  true clearance, collisions, goal, appear / clear latency
//   path_length_recorder   joint-space and hand path lengths, executed and planned
//   frame_scheduler        when the camera exposes a frame, when it arrives (camera latency), and the newest one
//                          waiting for the pipeline
//   (command queue)        decisions in flight to the arm (command latency)
//   (perception)           ObstaclePipeline::process on the waiting frame, then the policy's step
//   stage_statistics       compute times in fixed slots per stage
//   replay_recorder        the replay frames
//   report_header          what ran, before the first step
#include "veer/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "arm_executor.hpp"
#include "frame_scheduler.hpp"
#include "ground_truth_recorder.hpp"
#include "path_length_recorder.hpp"
#include "replay_recorder.hpp"
#include "report_header.hpp"
#include "stage_statistics.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/empty_cell.hpp"

namespace veer::sim {
namespace {

ScenarioCamera rendered_camera(const Scenario& scenario, const RunOptions& options) {
  ScenarioCamera c = scenario.camera;
  if (options.camera_width > 0 && options.camera_height > 0) {
    c.width = options.camera_width;
    c.height = options.camera_height;
  }
  return c;
}

// One run of run_closed_loop(): the stages and what passes between them.
class ClosedLoop {
 public:
  ClosedLoop(const Scenario& scenario, Policy& policy, const PolicyInfo& label, const RunOptions& options)
      : sc_(scenario),
        policy_(policy),
        options_(options),
        dt_(1.0 / scenario.control_rate_hz),
        steps_(static_cast<long>(std::floor(scenario.duration_s * scenario.control_rate_hz + kTimeEpsilon))),
        arm_(scenario.robot.chain, planning::JointPath(scenario.waypoints), plant_limits(scenario),
             scenario.speed_scale),
        camera_(rendered_camera(scenario, options), scenario.seed, scenario.latency.camera_s),
        pipeline_(scenario.perception),
        poses_(scenario.robot.chain),
        truth_(scenario),
        lengths_(scenario),
        replay_(scenario.robot.collision),
        report_(report_header(scenario, label, camera_.settings(), arm_.trajectory())),
        policy_stage_times_(policy.reports_stage_times()) {
    scenario.scene.static_shapes(statics_W_);
    pipeline_.add_static_shapes(statics_W_);
    learn_empty_cell(pipeline_, statics_W_, camera_.model(), camera_.X_WC());
  }

  RunResult run() {
    for (long k = 0; k <= steps_; ++k) {
      const double t = static_cast<double>(k) * dt_;
      if (pending_ && pending_->t_apply <= t + kTimeEpsilon) finish_pending();
      apply_commands_due(t);
      arm_.advance_to(t);
      const planning::TrajectoryPoint point = arm_.state();
      place_arm(point.q);
      lengths_.record(point.q, poses_);
      sc_.scene.obstacle_shapes_at(t, obstacles_W_);
      const double clearance = truth_.record(t, dt_, point.q, arm_W_, obstacles_W_, statics_W_, report_);
      if (camera_.due(t)) timings_.record_render(camera_.capture(t, statics_W_, obstacles_W_, arm_W_, clearance));
      if (!pending_) cycle(t, point);
      if (arm_.stopping()) report_.time_stopped_s += dt_;
      if (options_.progress) options_.progress(t, sc_.duration_s);
    }
    finish();
    return RunResult{std::move(report_), replay_.take()};
  }

 private:
  // A decision (and the frame it answered) waiting for its cycle's compute time to pass.
  struct Pending {
    double t_apply{0.0};
    Decision decision;
    bool frame{false};
    std::vector<char> seen;  // per true obstacle: represented in the set the decision saw
  };
  // A decision on its way to the arm.
  struct Command {
    double t_apply{0.0};
    Decision decision;
  };

  // The arm's true link shapes (unpadded) at q, into arm_W_.
  void place_arm(const Eigen::VectorXd& q) {
    robot::forward_kinematics(sc_.robot.chain, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())),
                              poses_);
    arm_W_ = robot::placed_shapes(sc_.robot.collision, poses_);
  }

  // One cycle at t: process the waiting frame (if any), step the policy, then schedule or apply its decision.
  void cycle(double t, const planning::TrajectoryPoint& point) {
    const double cpu_start = thread_cpu_s();
    double cycle_s = 0.0;
    const CapturedFrame* frame = camera_.take(t);
    if (frame) cycle_s += perceive(*frame);
    PolicyInput input;
    input.t_s = t;
    input.q = std::span<const double>(point.q.data(), static_cast<std::size_t>(point.q.size()));
    input.qdot = std::span<const double>(point.qdot.data(), static_cast<std::size_t>(point.qdot.size()));
    input.trajectory = &arm_.trajectory();
    input.obstacles = report_.frames > 0 ? &set_ : nullptr;
    input.new_frame = frame != nullptr;
    input.nominal_path_speed = arm_.nominal_path_speed();
    const auto start = StageClock::now();
    Decision decision = policy_.step(input);
    const double policy_s = seconds_since(start);
    cycle_s += policy_s;
    if (policy_stage_times_) timings_.record_policy_stages(decision.times);
    if (decision.predicted) ++report_.predicted_collisions;
    if (decision.escalated) ++report_.escalations;
    if (decision.closest && !(decision.closest->distance >= report_.separation_clearance_m)) {
      report_.separation_clearance_m = decision.closest->distance;
      report_.separation_at_closest = decision.separation;
    }

    std::vector<char> seen;
    if (frame) {
      timings_.record_cycle(cycle_s, thread_cpu_s() - cpu_start);
      timings_.record_policy_step(policy_s);
      truth_.represented_in(set_, frame->obstacles_W, seen);
      if (options_.record_replay) replay_.record(*frame, set_, decision, cycle_s);
    }
    const double delay = delay_s(cycle_s, frame != nullptr);
    if (delay > 0.0) {
      pending_ = Pending{t + delay, std::move(decision), frame != nullptr, std::move(seen)};
      return;
    }
    if (frame) truth_.observe_perception(t, seen);
    send(std::move(decision), t);
  }

  // The decision made (or finished) at t starts acting the command latency later.
  void send(Decision decision, double t) {
    if (sc_.latency.command_s <= 0.0) {
      arm_.apply(decision, t);
      return;
    }
    commands_.push_back(Command{t + sc_.latency.command_s, std::move(decision)});
  }

  // Applies, in order and each at its own time, the commands that have reached the arm by t.
  void apply_commands_due(double t) {
    while (!commands_.empty() && commands_.front().t_apply <= t + kTimeEpsilon) {
      arm_.advance_to(commands_.front().t_apply);
      arm_.apply(commands_.front().decision, commands_.front().t_apply);
      commands_.pop_front();
    }
  }

  // Runs the pipeline on a frame into set_; returns its wall-clock time, s.
  double perceive(const CapturedFrame& frame) {
    const auto start = StageClock::now();
    pipeline_.process(frame.image, camera_.model(), camera_.X_WC(), frame.arm_W, frame.t_s, set_);
    const double seconds = seconds_since(start);
    ++report_.frames;
    timings_.record_perception(set_.timings);
    if (set_.status != perception::FrameStatus::kOk && set_.status != perception::FrameStatus::kHullFallback) {
      ++report_.frames_unusable;
    }
    report_.frames_blind += set_.status == perception::FrameStatus::kBlind ? 1 : 0;
    report_.frames_rejected += set_.status == perception::FrameStatus::kRejectedTimestamp ? 1 : 0;
    report_.max_blind_fraction = std::fmax(report_.max_blind_fraction, set_.blind_fraction);  // fmax skips NaN
    report_.max_obstacles = std::max(report_.max_obstacles, static_cast<int>(set_.obstacles.size()));
    return seconds;
  }

  // How long after its step a cycle's decision acts (ProcessingDelay).
  double delay_s(double cycle_s, bool new_frame) const {
    switch (sc_.delay.mode) {
      case DelayMode::kNone:
        return 0.0;
      case DelayMode::kMeasured:
        return cycle_s;
      case DelayMode::kFixed:
        return new_frame ? sc_.delay.fixed_s : 0.0;
    }
    return 0.0;
  }

  void finish_pending() {
    Pending p = std::move(*pending_);
    pending_.reset();
    if (p.frame) truth_.observe_perception(p.t_apply, p.seen);
    send(std::move(p.decision), p.t_apply);
  }

  void finish() {
    Report& r = report_;
    const double t_end = static_cast<double>(steps_) * dt_;
    arm_.advance_to(t_end);
    r.final_goal_distance = (arm_.plant().q() - sc_.goal()).cwiseAbs().maxCoeff();
    r.max_joint_acceleration_rad_s2 = arm_.plant().max_abs_acceleration();
    r.max_joint_jerk_rad_s3 = arm_.plant().max_abs_jerk();
    r.max_tracking_error_rad = arm_.plant().max_tracking_error();
    if (r.reached_goal && r.planned_time_to_goal > 0.0) r.time_ratio = r.time_to_goal / r.planned_time_to_goal;
    const ExecutionCounts& counts = arm_.counts();
    r.replans = counts.replans;
    r.stops = counts.stops;
    r.slowdowns = counts.slowdowns;
    r.rejected_decisions = counts.rejected_decisions;
    r.frames_skipped = camera_.skipped();
    timings_.write(r);
    truth_.write_latencies(r);
    lengths_.write(r);
  }

  const Scenario& sc_;
  Policy& policy_;
  const RunOptions& options_;
  double dt_;   // control period, s
  long steps_;  // control steps after the first (at t = 0)
  ArmExecutor arm_;
  FrameScheduler camera_;
  perception::ObstaclePipeline pipeline_;
  robot::LinkPoses poses_;
  GroundTruthRecorder truth_;
  PathLengthRecorder lengths_;
  ReplayRecorder replay_;
  StageStatistics timings_;
  Report report_;
  bool policy_stage_times_;

  std::vector<geometry::PlacedShape> statics_W_;
  std::vector<geometry::PlacedShape> obstacles_W_;
  std::vector<geometry::PlacedShape> arm_W_;
  perception::ObstacleSet set_;  // the newest set the pipeline delivered (valid once report_.frames > 0)
  std::optional<Pending> pending_;
  std::deque<Command> commands_;  // in flight, oldest first
};

}  // namespace

RunResult run_closed_loop(const Scenario& scenario, const PolicyInfo& info, const RunOptions& options) {
  const std::unique_ptr<Policy> policy = info.make(scenario);
  return run_closed_loop(scenario, *policy, info, options);
}

RunResult run_closed_loop(const Scenario& scenario, Policy& policy, const PolicyInfo& label,
                          const RunOptions& options) {
  ClosedLoop loop(scenario, policy, label, options);
  return loop.run();
}

}  // namespace veer::sim
