#include "veer/sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "veer/error.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/empty_cell.hpp"
#include "veer/sim/ground_truth.hpp"

namespace veer::sim {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// CPU time of the calling thread, s: unlike wall-clock time it does not grow when other processes preempt us.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

constexpr double kInf = std::numeric_limits<double>::infinity();
// The arm has reached the goal when every joint is this close to it (rad).
constexpr double kGoalTolerance = 1e-3;
// Slack (s) when comparing times built from different sums of periods.
constexpr double kTimeEpsilon = 1e-9;

// How the arm is executing the current path.
enum class Mode { kNominal, kScaled, kStopping };

Eigen::VectorXd to_vector(std::span<const double> v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

double max_abs_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

std::string delay_name(const ProcessingDelay& delay) {
  switch (delay.mode) {
    case DelayMode::kNone:
      return "none";
    case DelayMode::kMeasured:
      return "measured";
    case DelayMode::kFixed: {
      std::ostringstream s;
      s << "fixed " << delay.fixed_s << " s";
      return s.str();
    }
  }
  return "none";
}

// The perceived closest pair between the arm and the hulls, for display when the policy reports none.
std::optional<ClosestPair> perceived_closest(std::span<const geometry::PlacedShape> arm_W,
                                             const perception::ObstacleSet& set) {
  std::optional<ClosestPair> best;
  for (std::size_t j = 0; j < set.obstacles.size(); ++j) {
    const auto& hull = set.obstacles[j].hull_W;
    if (hull.vertices().empty()) continue;
    const geometry::PlacedShape hull_W{hull, Eigen::Isometry3d::Identity(), set.hull_margin_m};
    for (std::size_t i = 0; i < arm_W.size(); ++i) {
      geometry::DistanceCache cache;
      const geometry::DistanceResult r = geometry::distance(arm_W[i], hull_W, geometry::DistanceOptions{}, cache);
      if (r.status == geometry::DistanceStatus::kInvalidInput) continue;
      if (!best || r.distance < best->distance) {
        best = ClosestPair{r.p_WA, r.p_WB, r.distance, static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  return best;
}

// The whole run's state; one instance per run_closed_loop() call.
class Run {
 public:
  Run(const Scenario& scenario, Policy& policy, const PolicyInfo& label, const RunOptions& options)
      : sc_(scenario),
        policy_(policy),
        options_(options),
        limits_{to_vector(scenario.robot.chain.velocity_limits()), scenario.max_acceleration},
        trajectory_(planning::JointPath(scenario.waypoints), limits_, scenario.speed_scale, 0.0),
        camera_settings_(camera_settings(scenario, options)),
        camera_model_(camera_settings_.model()),
        X_WC_(camera_settings_.pose()),
        camera_(camera_model_, camera_settings_.noise),
        pipeline_(scenario.perception),
        poses_(scenario.robot.chain),
        path_scale_(scenario.speed_scale) {
    scenario.scene.static_shapes(statics_W_);
    pipeline_.add_static_shapes(statics_W_);
    learn_empty_cell(pipeline_, statics_W_, camera_model_, X_WC_);
    trackers_.resize(scenario.scene.obstacles().size());
    represented_tolerance_ = 2.0 * scenario.perception.resolution_m;

    Report& r = report_;
    r.scenario = scenario.name;
    r.description = scenario.description;
    r.source = scenario.source;
    r.robot = scenario.robot_source.describe();
    r.policy = label.name;
    r.policy_summary = label.summary;
    r.avoidance = label.avoids;
    r.seed = scenario.seed;
    r.duration_s = scenario.duration_s;
    r.control_rate_hz = scenario.control_rate_hz;
    r.camera_rate_hz = camera_settings_.rate_hz;
    r.camera_width = camera_settings_.width;
    r.camera_height = camera_settings_.height;
    r.delay = delay_name(scenario.delay);
    r.safe_distance = scenario.safe_distance;
    r.expect_feasible = scenario.expect.feasible;
    r.expect_baseline_collides = scenario.expect.baseline_collides;
    r.planned_time_to_goal = trajectory_.reaches_goal() ? trajectory_.duration() : Report::kNaN;
  }

  RunResult run() {
    const double dt = 1.0 / sc_.control_rate_hz;
    const double frame_period = 1.0 / camera_settings_.rate_hz;
    const long steps = static_cast<long>(std::floor(sc_.duration_s * sc_.control_rate_hz + kTimeEpsilon));
    long next_frame = 0;
    for (long k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) * dt;
      if (pending_ && pending_->t_apply <= t + kTimeEpsilon) apply_pending();
      const planning::TrajectoryPoint point = trajectory_.state_at(t);
      arm_at(point.q);
      ground_truth(t, dt, point.q);
      if (static_cast<double>(next_frame) * frame_period <= t + kTimeEpsilon) {
        capture(t, next_frame);
        ++next_frame;
      }
      if (!pending_) cycle(t, point);
      if (mode_ == Mode::kStopping) report_.time_stopped_s += dt;
      if (options_.progress) options_.progress(t, sc_.duration_s);
    }
    finish(steps, dt);
    return RunResult{std::move(report_), std::move(frames_)};
  }

 private:
  // A decision (and the frame it answered) waiting for its cycle's compute time to pass.
  struct Pending {
    double t_apply{0.0};
    Decision decision;
    bool frame{false};
    std::vector<char> represented;  // per true obstacle, in the set the decision saw
  };

  static ScenarioCamera camera_settings(const Scenario& scenario, const RunOptions& options) {
    ScenarioCamera c = scenario.camera;
    if (options.camera_width > 0 && options.camera_height > 0) {
      c.width = options.camera_width;
      c.height = options.camera_height;
    }
    return c;
  }

  // The arm's true link shapes (unpadded) at q, into arm_W_.
  void arm_at(const Eigen::VectorXd& q) {
    robot::forward_kinematics(sc_.robot.chain, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())),
                              poses_);
    arm_W_ = robot::placed_shapes(sc_.robot.collision, poses_);
  }

  void ground_truth(double t, double dt, const Eigen::VectorXd& q) {
    Report& r = report_;
    sc_.scene.obstacle_shapes_at(t, obstacles_W_);
    const TrueClearance c = obstacle_meter_.measure(arm_W_, obstacles_W_);
    clearance_now_ = c.distance;
    if (!c.exact) r.inexact_ground_truth = true;
    if (c.arm_shape >= 0 && (std::isnan(r.min_clearance) || c.distance < r.min_clearance)) {
      r.min_clearance = c.distance;
      r.min_clearance_s = t;
      const int link = sc_.robot.collision.shapes[static_cast<std::size_t>(c.arm_shape)].link;
      r.min_clearance_link = sc_.robot.chain.link_names()[static_cast<std::size_t>(link)];
      r.min_clearance_obstacle = sc_.scene.obstacles()[static_cast<std::size_t>(c.other)].name;
    }
    if (c.distance <= 0.0) {
      if (!r.collided) r.first_collision_s = t;
      r.collided = true;
      r.collision_time_s += dt;
    }
    if (c.distance < sc_.safe_distance) r.time_below_safe_s += dt;
    const TrueClearance s = static_meter_.measure(arm_W_, statics_W_);
    if (s.arm_shape >= 0 && (std::isnan(r.min_static_clearance) || s.distance < r.min_static_clearance)) {
      r.min_static_clearance = s.distance;
    }
    if (!s.exact) r.inexact_ground_truth = true;
    if (!r.reached_goal && max_abs_difference(q, sc_.goal()) <= kGoalTolerance) {
      r.reached_goal = true;
      r.time_to_goal = t;
    }
    for (std::size_t i = 0; i < trackers_.size(); ++i) {
      trackers_[i].observe_truth(t, meets_box(obstacles_W_[i], sc_.perception.crop_W));
    }
  }

  // Renders the frame due at t; a frame still waiting is overwritten (the driver keeps the newest only).
  void capture(double t, long index) {
    if (frame_waiting_) ++report_.frames_skipped;
    render_shapes_ = statics_W_;
    render_shapes_.insert(render_shapes_.end(), obstacles_W_.begin(), obstacles_W_.end());
    render_shapes_.insert(render_shapes_.end(), arm_W_.begin(), arm_W_.end());
    const auto start = Clock::now();
    camera_.render(render_shapes_, X_WC_, frame_seed(sc_.seed, static_cast<std::uint64_t>(index)), image_);
    render_s_.push_back(seconds_since(start));
    frame_waiting_ = true;
    frame_t_ = t;
    frame_arm_W_ = arm_W_;
    frame_obstacles_W_ = obstacles_W_;
    frame_clearance_ = clearance_now_;
  }

  // One cycle at t: process the waiting frame (if any), step the policy, schedule or apply its decision.
  void cycle(double t, const planning::TrajectoryPoint& point) {
    const bool new_frame = frame_waiting_;
    double cycle_s = 0.0;
    const double cpu_start = thread_cpu_s();
    if (new_frame) {
      frame_waiting_ = false;
      const auto start = Clock::now();
      pipeline_.process(image_, camera_model_, X_WC_, frame_arm_W_, frame_t_, set_);
      cycle_s += seconds_since(start);
      have_set_ = true;
      ++report_.frames;
      record_stages(set_.timings);
      if (set_.status != perception::FrameStatus::kOk && set_.status != perception::FrameStatus::kHullFallback) {
        ++report_.frames_unusable;
      }
      report_.max_obstacles = std::max(report_.max_obstacles, static_cast<int>(set_.obstacles.size()));
    }
    PolicyInput input;
    input.t_s = t;
    input.q = std::span<const double>(point.q.data(), static_cast<std::size_t>(point.q.size()));
    input.qdot = std::span<const double>(point.qdot.data(), static_cast<std::size_t>(point.qdot.size()));
    input.trajectory = &trajectory_;
    input.obstacles = have_set_ ? &set_ : nullptr;
    input.new_frame = new_frame;
    const auto start = Clock::now();
    Decision decision = policy_.step(input);
    const double policy_s = seconds_since(start);
    cycle_s += policy_s;
    for (const StageTime& s : decision.stages) stage_s_["policy." + s.name].push_back(s.seconds);
    if (decision.collision_predicted) ++report_.predicted_collisions;

    double latency = 0.0;
    if (sc_.delay.mode == DelayMode::kMeasured) latency = cycle_s;
    if (sc_.delay.mode == DelayMode::kFixed && new_frame) latency = sc_.delay.fixed_s;

    std::vector<char> seen;
    if (new_frame) {
      cycle_s_.push_back(cycle_s);
      cycle_cpu_s_.push_back(thread_cpu_s() - cpu_start);
      stage_s_["policy.step"].push_back(policy_s);
      seen.resize(trackers_.size());
      for (std::size_t i = 0; i < trackers_.size(); ++i) {
        seen[i] = represented(set_, frame_obstacles_W_[i], represented_tolerance_) ? 1 : 0;
      }
      if (options_.record_replay) record_frame(decision, cycle_s);
    }
    if (latency > 0.0) {
      pending_ = Pending{t + latency, std::move(decision), new_frame, std::move(seen)};
      return;
    }
    if (new_frame) observe_perception(t, seen);
    apply(decision, t);
  }

  void apply_pending() {
    Pending p = std::move(*pending_);
    pending_.reset();
    if (p.frame) observe_perception(p.t_apply, p.represented);
    apply(p.decision, p.t_apply);
  }

  void observe_perception(double t, const std::vector<char>& seen) {
    for (std::size_t i = 0; i < trackers_.size(); ++i) trackers_[i].observe_perception(t, seen[i] != 0);
  }

  void record_stages(const perception::StageTimings& s) {
    stage_s_["perception.filter"].push_back(s.filter_s);
    stage_s_["perception.voxelize"].push_back(s.voxelize_s);
    stage_s_["perception.cluster"].push_back(s.cluster_s);
    stage_s_["perception.inner_deletion"].push_back(s.inner_deletion_s);
    stage_s_["perception.hull"].push_back(s.hull_s);
    stage_s_["perception.total"].push_back(s.total_s);
  }

  void record_frame(const Decision& decision, double cycle_s) {
    ReplayFrame f;
    f.t_s = frame_t_;
    f.links = frame_arm_W_;
    f.obstacles = frame_obstacles_W_;
    for (const auto& o : set_.obstacles) f.hulls.push_back(o.hull_W);
    f.closest = decision.closest ? decision.closest : perceived_closest(frame_arm_W_, set_);
    f.clearance_true = frame_clearance_;
    f.decision = decision.action;
    f.cycle_ms = 1e3 * cycle_s;
    frames_.push_back(std::move(f));
  }

  // Executes a decision from time ta on (continuous in position and path speed).
  void apply(const Decision& d, double ta) {
    switch (d.action) {
      case Action::kFollow:
        if (mode_ != Mode::kNominal) {
          trajectory_ = trajectory_.retimed(ta, path_scale_);
          mode_ = Mode::kNominal;
          factor_ = 1.0;
        }
        return;
      case Action::kScaleSpeed: {
        const double f = std::isfinite(d.speed_factor) ? std::clamp(d.speed_factor, 0.0, 1.0) : 0.0;
        if (mode_ == Mode::kScaled && f == factor_) return;
        if (mode_ == Mode::kNominal && f >= 1.0) return;
        if (f < 1.0 && (mode_ != Mode::kScaled || f < factor_)) ++report_.slowdowns;
        trajectory_ = trajectory_.retimed(ta, path_scale_ * f);
        mode_ = f >= 1.0 ? Mode::kNominal : Mode::kScaled;
        factor_ = f;
        return;
      }
      case Action::kStop:
        stop(ta);
        return;
      case Action::kNewPath:
        if (!take_path(d, ta)) {
          ++report_.rejected_decisions;
          stop(ta);
        }
        return;
    }
  }

  void stop(double ta) {
    if (mode_ == Mode::kStopping) return;
    trajectory_ = trajectory_.retimed(ta, 0.0);
    mode_ = Mode::kStopping;
    ++report_.stops;
  }

  // Switches to the decision's path; false when it cannot be followed from the arm's state at ta.
  bool take_path(const Decision& d, double ta) {
    if (!d.path || d.path->dimension() != sc_.robot.chain.dof()) return false;
    const planning::TrajectoryPoint now = trajectory_.state_at(ta);
    if (max_abs_difference(d.path->front(), now.q) > kPathStartTolerance) return false;
    for (const auto& w : d.path->waypoints()) {
      if (!sc_.robot.chain.within_limits(std::span<const double>(w.data(), static_cast<std::size_t>(w.size())))) {
        return false;
      }
    }
    std::vector<Eigen::VectorXd> waypoints = d.path->waypoints();
    waypoints.front() = now.q;  // exact continuity of position
    try {
      planning::JointPath path(std::move(waypoints));
      // Keep the arm's speed along the new path's first direction (the rest of its velocity is lost: a
      // policy should turn smoothly); never start faster than the path allows.
      double sdot = 0.0;
      for (int i = 0; i < path.segment_count(); ++i) {
        if (path.segment_length(i) > 0.0) {
          const Eigen::VectorXd u = (path.waypoint(i + 1) - path.waypoint(i)).normalized();
          sdot = std::max(0.0, now.qdot.dot(u));
          break;
        }
      }
      sdot = std::min(sdot, planning::TimeParameterization::max_start_speed(path, limits_, 0.0));
      // A policy may ask for another speed on its new path (a step aside as fast as the arm can); otherwise the
      // scenario's. It holds for this path, until the next one.
      const double scale = d.path_speed_scale > 0.0 ? std::min(1.0, d.path_speed_scale) : sc_.speed_scale;
      trajectory_ = planning::TimeParameterization(std::move(path), limits_, scale, ta, {0.0, sdot});
      path_scale_ = scale;
    } catch (const InputError&) {
      return false;
    }
    mode_ = Mode::kNominal;
    factor_ = 1.0;
    ++report_.replans;
    return true;
  }

  void finish(long steps, double dt) {
    Report& r = report_;
    const double t_end = static_cast<double>(steps) * dt;
    r.final_goal_distance = max_abs_difference(trajectory_.state_at(t_end).q, sc_.goal());
    r.cycle_ms = TimingStats::of_seconds(cycle_s_);
    r.cycle_cpu_ms = TimingStats::of_seconds(cycle_cpu_s_);
    r.render_ms = TimingStats::of_seconds(render_s_);
    for (auto& [name, samples] : stage_s_) r.stages.push_back({name, TimingStats::of_seconds(samples)});
    for (std::size_t i = 0; i < trackers_.size(); ++i) {
      ObstacleLatency o;
      o.name = sc_.scene.obstacles()[i].name;
      o.appear.assign(trackers_[i].appear_events().begin(), trackers_[i].appear_events().end());
      o.clear.assign(trackers_[i].clear_events().begin(), trackers_[i].clear_events().end());
      for (const auto& e : o.appear) {
        if (!std::isnan(e.t_perceived_s)) {
          r.appear_latency_s =
              std::isnan(r.appear_latency_s) ? e.latency_s() : std::max(r.appear_latency_s, e.latency_s());
        } else {
          ++r.appear_missed;
        }
      }
      for (std::size_t k = 0; k < o.clear.size(); ++k) {
        const auto& e = o.clear[k];
        if (!std::isnan(e.t_perceived_s)) {
          r.clear_latency_s =
              std::isnan(r.clear_latency_s) ? e.latency_s() : std::max(r.clear_latency_s, e.latency_s());
        } else if (!e.interrupted) {
          ++r.clear_missed;
        }
      }
      r.obstacles.push_back(std::move(o));
    }
  }

  const Scenario& sc_;
  Policy& policy_;
  const RunOptions& options_;
  planning::JointMotionLimits limits_;
  planning::TimeParameterization trajectory_;
  ScenarioCamera camera_settings_;
  perception::CameraModel camera_model_;
  Eigen::Isometry3d X_WC_;
  DepthCameraSim camera_;
  perception::ObstaclePipeline pipeline_;
  robot::LinkPoses poses_;

  Mode mode_{Mode::kNominal};
  double factor_{1.0};
  double path_scale_{0.0};  // speed scale of the path being followed (the scenario's unless a decision set one)
  std::optional<Pending> pending_;

  std::vector<geometry::PlacedShape> statics_W_;
  std::vector<geometry::PlacedShape> obstacles_W_;
  std::vector<geometry::PlacedShape> arm_W_;
  std::vector<geometry::PlacedShape> render_shapes_;
  ClearanceMeter obstacle_meter_;
  ClearanceMeter static_meter_;
  double clearance_now_{kInf};

  perception::DepthImage image_;
  bool frame_waiting_{false};
  double frame_t_{0.0};
  std::vector<geometry::PlacedShape> frame_arm_W_;
  std::vector<geometry::PlacedShape> frame_obstacles_W_;
  double frame_clearance_{kInf};
  perception::ObstacleSet set_;
  bool have_set_{false};

  std::vector<LatencyTracker> trackers_;
  double represented_tolerance_{0.0};
  std::vector<double> cycle_s_;      // wall-clock seconds per frame cycle
  std::vector<double> cycle_cpu_s_;  // thread CPU seconds per frame cycle
  std::vector<double> render_s_;
  std::map<std::string, std::vector<double>> stage_s_;
  std::vector<ReplayFrame> frames_;
  Report report_;
};

}  // namespace

RunResult run_closed_loop(const Scenario& scenario, const PolicyInfo& info, const RunOptions& options) {
  const std::unique_ptr<Policy> policy = info.make(scenario);
  return run_closed_loop(scenario, *policy, info, options);
}

RunResult run_closed_loop(const Scenario& scenario, Policy& policy, const PolicyInfo& label,
                          const RunOptions& options) {
  Run run(scenario, policy, label, options);
  return run.run();
}

}  // namespace veer::sim
