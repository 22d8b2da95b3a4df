// The avoidance node's state and steps (see avoidance_node.hpp).
#include "avoidance_node.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <span>
#include <sstream>

#include "command_stream.hpp"
#include "messages.hpp"
#include "node_setup.hpp"
#include "veer/avoidance/controller.hpp"
#include "veer/error.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/planning/joint_path.hpp"
#include "veer/planning/time_parameterization.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/empty_cell.hpp"
#include "veer/sim/replay.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::rosnode {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string number(double x) {
  if (std::isnan(x)) return "none";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::pair<std::string, std::string> value(const std::string& key, const std::string& text) { return {key, text}; }

double seconds_between(const plain::Time& later, const plain::Time& earlier) {
  return static_cast<double>(static_cast<std::int64_t>(later.sec) - static_cast<std::int64_t>(earlier.sec)) +
         1e-9 * (static_cast<double>(later.nsec) - static_cast<double>(earlier.nsec));
}

std::span<const double> as_span(const Eigen::VectorXd& v) { return {v.data(), static_cast<std::size_t>(v.size())}; }

// Time (s) at which the parameterisation reaches arc length s: bisection on the monotone s(t).
double time_at_arc_length(const planning::TimeParameterization& tp, double s) {
  double lo = tp.start_time(), hi = tp.end_time();
  for (int i = 0; i < 60 && hi - lo > 1e-9; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tp.path_state_at(mid).s < s ? lo : hi) = mid;
  }
  return hi - tp.start_time();
}

}  // namespace

struct AvoidanceNode::Impl {
  explicit Impl(NodeSetup s)
      : setup(std::move(s)),
        pipeline(setup.perception),
        controller(setup.robot, setup.static_scene, setup.controller),
        poses(setup.robot.chain),
        marker_poses(setup.robot.chain),
        names(setup.robot.chain.dof_names()) {
    pipeline.add_static_shapes(setup.static_scene);
    if (setup.max_acceleration.size() != setup.robot.chain.dof()) {
      setup.max_acceleration = Eigen::VectorXd::Constant(setup.robot.chain.dof(), sim::kDefaultMaxAcceleration);
    }
    const auto v = setup.robot.chain.velocity_limits();
    limits.max_velocity = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    limits.max_acceleration = setup.max_acceleration;
  }

  // The arm's own link shapes at the newest joint state, for the pipeline's self filter.
  std::vector<geometry::PlacedShape> arm_shapes() {
    robot::forward_kinematics(setup.robot.chain, as_span(q), poses);
    return robot::placed_shapes(setup.robot.collision, poses);
  }

  std::string frame_checks(int width, int height, const std::string& what) {
    if (!camera) return "waiting for a CameraInfo before using the " + what;
    if (camera->width != width || camera->height != height) {
      return what + " is " + std::to_string(width) + "x" + std::to_string(height) + " but its CameraInfo says " +
             std::to_string(camera->width) + "x" + std::to_string(camera->height);
    }
    if (!have_state) return "waiting for a joint state before using the " + what;
    return "";
  }

  void finish_frame(const plain::Time& stamp, double seconds) {
    new_frame = true;
    have_frame = true;
    frame_stamp = stamp;
    frame_cycle_s = seconds;
    faults.erase("camera");
  }

  // The step on a new frame: the command follows the frame at once, with the frame's outcome in the status.
  StepAnswer frame_step(const plain::Time& stamp) {
    StepAnswer a = step(stamp, "frame");
    a.diagnostics.values.emplace_back("frame_status", perception::frame_status_name(set.status));
    a.diagnostics.values.emplace_back("pipeline_ms", number(frame_cycle_s * 1e3));
    return a;
  }

  // The motion a decision commands from the arm's configuration: the waypoints to follow and the speed scale;
  // none for a stop.
  struct Motion {
    std::vector<Eigen::VectorXd> waypoints;
    double scale{1.0};
  };
  std::optional<Motion> motion_of(const avoidance::Decision& d) const {
    if (d.action == avoidance::Action::kStop || !path) return std::nullopt;
    Motion m;
    m.scale = setup.speed_scale;
    if (d.action == avoidance::Action::kNewPath && d.path) {
      m.waypoints = d.path->waypoints();
      if (d.path_speed_scale > 0.0) m.scale = d.path_speed_scale;
    } else {
      m.waypoints.push_back(q);
      const planning::PathPosition at = path->closest_position(q);
      for (int i = at.segment + 1; i < path->waypoint_count(); ++i) m.waypoints.push_back(path->waypoint(i));
      if (d.action == avoidance::Action::kScaleSpeed) m.scale *= d.speed_factor;
    }
    return m;
  }

  plain::JointTrajectory command(const std::optional<Motion>& motion, const plain::Time& stamp) const {
    plain::JointTrajectory msg;
    msg.header.stamp = stamp;
    msg.joint_names = names;
    const auto point = [&](const Eigen::VectorXd& p, double t) {
      plain::TrajectoryPoint pt;
      pt.positions.assign(p.data(), p.data() + p.size());
      pt.velocities.assign(static_cast<std::size_t>(p.size()), 0.0);
      pt.time_from_start = t;
      msg.points.push_back(pt);
    };
    const Eigen::VectorXd hold = have_state ? q : Eigen::VectorXd::Zero(setup.robot.chain.dof());
    if (!motion) {
      point(hold, 0.0);  // hold where the arm is: the robot's controller brakes at its limits
      return msg;
    }
    try {
      const planning::JointPath timed(motion->waypoints);
      const planning::TimeParameterization tp(timed, limits, std::clamp(motion->scale, 1e-3, 1.0));
      for (int i = 0; i < timed.waypoint_count(); ++i) {
        point(timed.waypoint(i), time_at_arc_length(tp, timed.arc_length_at_waypoint(i)));
      }
    } catch (const InputError&) {
      msg.points.clear();
      point(hold, 0.0);
    }
    return msg;
  }

  // The streams' setpoint. A period is the joint state's (a frame's step replaces the setpoint of the state's
  // step); without a usable new state (a bad one, the watchdog) the stream goes on from its last setpoint.
  void stream_setpoint(const std::optional<Motion>& motion, const plain::Time& stamp, bool state_known, StepAnswer& a) {
    const auto dof = static_cast<std::size_t>(setup.robot.chain.dof());
    if (!have_state) {
      a.stream_velocity.assign(dof, 0.0);
      return;
    }
    const plain::Time& period = state_known ? state_stamp : stamp;
    const StreamSetpoint sp =
        stream->next((static_cast<std::uint64_t>(period.sec) << 32) | period.nsec, q,
                     motion ? &motion->waypoints : nullptr, motion ? motion->scale : 0.0, !state_known);
    a.stream_position.assign(sp.position.data(), sp.position.data() + sp.position.size());
    a.stream_velocity.assign(sp.velocity.data(), sp.velocity.data() + sp.velocity.size());
  }

  // `state_known`: the step is on the newest joint state (false for a bad joint state and the watchdog).
  StepAnswer answer(avoidance::Decision d, const plain::Time& stamp, const std::string& trigger, double step_s,
                    bool state_known = true) {
    StepAnswer a;
    a.used_new_frame = new_frame && trigger != "watchdog";
    a.frame_stamp = have_frame ? frame_stamp : plain::Time{};
    a.cycle_s = a.used_new_frame ? frame_cycle_s + step_s : step_s;
    const std::optional<Motion> motion = motion_of(d);
    a.command = command(motion, stamp);
    if (stream) stream_setpoint(motion, stamp, state_known, a);
    a.diagnostics.header.stamp = stamp;
    plain::Diagnostics& status = a.diagnostics;
    status.name = "veer: avoidance";
    status.hardware_id = setup.robot.chain.name();
    switch (d.action) {
      case avoidance::Action::kFollow:
        status.level = 0;
        break;
      case avoidance::Action::kNewPath:
      case avoidance::Action::kScaleSpeed:
        status.level = 1;
        break;
      case avoidance::Action::kStop:
        status.level = 2;
        break;
    }
    status.message = std::string(avoidance::to_string(d.action)) + " (" + avoidance::to_string(d.reason) + ")";
    std::string fault_text;
    for (const auto& [input, problem] : faults) fault_text += (fault_text.empty() ? "" : "; ") + input + ": " + problem;
    status.values = {value("trigger", trigger),
                     value("action", avoidance::to_string(d.action)),
                     value("reason", avoidance::to_string(d.reason)),
                     value("speed_factor", number(d.speed_factor)),
                     value("path_speed_scale", number(d.path_speed_scale)),
                     value("clearance_m", d.closest ? number(d.closest->distance) : "none"),
                     value("frame_stamp", have_frame ? number(frame_stamp.seconds()) : "none"),
                     value("frame_age_ms", have_frame ? number(seconds_between(stamp, frame_stamp) * 1e3) : "none"),
                     value("cycle_ms", number(a.cycle_s * 1e3)),
                     value("obstacles", have_frame ? std::to_string(set.obstacles.size()) : "0"),
                     value("faults", fault_text.empty() ? "none" : fault_text)};
    if (markers_on) a.markers = markers_of(d);
    if (replay != nullptr && trigger == "frame") record(d, stamp, a);
    a.action = avoidance::to_string(d.action);
    a.reason = avoidance::to_string(d.reason);
    if (trigger != "watchdog") new_frame = false;
    return a;
  }

  // One controller step at the newest joint state, answered under `stamp` (a fail-safe stop when an input is
  // faulty, missing or stale).
  StepAnswer step(const plain::Time& stamp, const std::string& trigger) {
    if (!faults.empty() || !path) {
      const bool camera_fault = faults.count("camera") > 0;
      return answer(stop_decision(camera_fault ? avoidance::Reason::kUnusableFrame : avoidance::Reason::kInvalidState),
                    stamp, trigger, 0.0);
    }
    if (have_frame && seconds_between(state_stamp, frame_stamp) > setup.camera_timeout_s) {
      return answer(stop_decision(avoidance::Reason::kStaleData), stamp, trigger, 0.0);
    }
    avoidance::ControllerInput in;
    in.t_s = state_stamp.seconds();
    in.q = as_span(q);
    in.qdot = as_span(qdot);
    in.path = &*path;
    in.path_s = std::numeric_limits<double>::quiet_NaN();
    in.obstacles = have_frame ? &set : nullptr;
    in.new_frame = new_frame;
    const auto start = Clock::now();
    avoidance::Decision d = controller.step(in);
    const double step_s = seconds_since(start);
    if (d.action == avoidance::Action::kNewPath && d.path) path = *d.path;
    return answer(std::move(d), stamp, trigger, step_s);
  }

  // The tip's position (base frame) at configuration q, appended to `out`.
  void tip_at(const Eigen::VectorXd& config, std::vector<double>& out) {
    robot::forward_kinematics(setup.robot.chain, as_span(config), marker_poses);
    const Eigen::Vector3d p = marker_poses.X_WL.back().translation();
    out.insert(out.end(), {p.x(), p.y(), p.z()});
  }

  StepMarkers markers_of(const avoidance::Decision& d) {
    StepMarkers m;
    if (have_frame) {
      for (const auto& obstacle : set.obstacles) {
        const auto v = obstacle.hull_W.vertices();
        for (const auto& tri : obstacle.hull_W.triangles()) {
          for (int i : tri) m.hull_triangles.insert(m.hull_triangles.end(), {v[i].x(), v[i].y(), v[i].z()});
        }
      }
    }
    if (d.closest) {
      const Eigen::Vector3d& a = d.closest->p_arm_W;
      const Eigen::Vector3d& b = d.closest->p_obstacle_W;
      m.closest_pair = {a.x(), a.y(), a.z(), b.x(), b.y(), b.z()};
    }
    if (path) {
      for (const auto& w : path->waypoints()) tip_at(w, m.tip_path);
    }
    if (d.replan) tip_at(d.replan->local_goal, m.local_goal);
    return m;
  }

  // One replay frame of a step on a frame (the hulls only when the frame was used).
  void record(const avoidance::Decision& d, const plain::Time& stamp, const StepAnswer& a) {
    sim::ReplayFrame f;
    f.t_s = stamp.seconds();
    if (have_state) f.links = arm_shapes();
    if (a.used_new_frame) {
      for (const auto& obstacle : set.obstacles) f.hulls.push_back(obstacle.hull_W);
    }
    f.closest = d.closest;
    f.clearance_true = std::numeric_limits<double>::infinity();  // no ground truth in a bag
    f.decision = d.action;
    f.reason = d.reason;
    f.cycle_ms = a.cycle_s * 1e3;
    replay->push_back(std::move(f));
  }

  static avoidance::Decision stop_decision(avoidance::Reason reason) {
    avoidance::Decision d;
    d.action = avoidance::Action::kStop;
    d.reason = reason;
    d.speed_factor = 0.0;
    return d;
  }

  NodeSetup setup;
  perception::ObstaclePipeline pipeline;
  avoidance::Controller controller;
  robot::LinkPoses poses;
  robot::LinkPoses marker_poses;
  bool markers_on{false};
  std::vector<std::string> names;
  planning::JointMotionLimits limits;
  bool learned{false};
  std::optional<CommandStream> stream;  // with NodeParams::stream
  std::vector<sim::ReplayFrame>* replay{nullptr};

  std::optional<perception::CameraModel> camera;
  perception::DepthImage image;
  perception::PointCloud cloud;
  perception::ObstacleSet set;
  bool have_frame{false};
  bool new_frame{false};
  plain::Time frame_stamp;
  double frame_cycle_s{0.0};

  std::optional<planning::JointPath> path;
  std::optional<Eigen::VectorXd> goal;
  Eigen::VectorXd q, qdot;
  bool have_state{false};
  plain::Time state_stamp;
  std::map<std::string, std::string> faults;  // input -> its latched problem
};

AvoidanceNode::AvoidanceNode(const NodeParams& params) : impl_(std::make_unique<Impl>(load_setup(params))) {
  if (params.stream) impl_->stream.emplace(impl_->limits, params.control_period_s);
  if (params.goal.empty()) return;
  const robot::KinematicChain& chain = impl_->setup.robot.chain;
  const Eigen::VectorXd goal =
      Eigen::Map<const Eigen::VectorXd>(params.goal.data(), static_cast<Eigen::Index>(params.goal.size()));
  if (goal.size() != chain.dof()) {
    throw InputError("~goal: " + std::to_string(goal.size()) + " values instead of " + std::to_string(chain.dof()));
  }
  if (!goal.allFinite() || !chain.within_limits(as_span(goal)))
    throw InputError("~goal: not finite or outside the joint limits");
  impl_->goal = goal;  // the task becomes the straight line from the first joint state to it
}
AvoidanceNode::~AvoidanceNode() = default;

const std::vector<std::string>& AvoidanceNode::joint_names() const { return impl_->names; }

plain::Time AvoidanceNode::last_state_stamp() const { return impl_->state_stamp; }

void AvoidanceNode::set_markers(bool on) { impl_->markers_on = on; }

void AvoidanceNode::record_replay(std::vector<sim::ReplayFrame>* frames) { impl_->replay = frames; }

void AvoidanceNode::input_fault(const std::string& input, const std::string& problem) {
  impl_->faults[input] = problem;
}

std::string AvoidanceNode::on_camera_info(const plain::CameraInfo& msg) {
  Impl& s = *impl_;
  perception::CameraModel camera;
  std::string problem = read_camera_info(msg, s.setup.min_depth_m, s.setup.max_depth_m, camera);
  if (problem.empty()) {
    try {
      camera.validate("camera_info");
    } catch (const InputError& e) {
      problem = e.what();
    }
  }
  if (!problem.empty()) {
    s.faults["camera"] = problem;
    s.camera.reset();
    return problem;
  }
  s.camera = camera;
  return "";
}

std::string AvoidanceNode::on_depth_image(const plain::Image& msg, const plain::Transform& pose, StepAnswer& answer) {
  Impl& s = *impl_;
  Eigen::Isometry3d X_WC;
  std::string problem = read_transform(pose, X_WC);
  if (problem.empty()) problem = read_depth_image(msg, s.image);
  if (problem.empty()) problem = s.frame_checks(s.image.width, s.image.height, "image");
  if (!problem.empty()) {
    s.faults["camera"] = problem;
    answer = s.step(msg.header.stamp, "frame");
    return problem;
  }
  if (s.setup.learn_static_shapes && !s.learned) {
    sim::learn_empty_cell(s.pipeline, s.setup.static_scene, *s.camera, X_WC);
    s.learned = true;
  }
  const std::vector<geometry::PlacedShape> arm = s.arm_shapes();
  const auto start = Clock::now();
  s.pipeline.process(s.image, *s.camera, X_WC, arm, msg.header.stamp.seconds(), s.set);
  s.finish_frame(msg.header.stamp, seconds_since(start));
  answer = s.frame_step(msg.header.stamp);
  return "";
}

std::string AvoidanceNode::on_point_cloud(const plain::PointCloud2& msg, const plain::Transform& pose,
                                          StepAnswer& answer) {
  Impl& s = *impl_;
  Eigen::Isometry3d X_WS;
  std::string problem = read_transform(pose, X_WS);
  if (problem.empty()) problem = read_point_cloud(msg, s.cloud);
  if (problem.empty() && !s.have_state) problem = "waiting for a joint state before using the cloud";
  if (!problem.empty()) {
    s.faults["camera"] = problem;
    answer = s.step(msg.header.stamp, "frame");
    return problem;
  }
  const std::vector<geometry::PlacedShape> arm = s.arm_shapes();
  const auto start = Clock::now();
  s.pipeline.process(s.cloud, X_WS, arm, msg.header.stamp.seconds(), s.set);
  s.finish_frame(msg.header.stamp, seconds_since(start));
  answer = s.frame_step(msg.header.stamp);
  return "";
}

std::string AvoidanceNode::on_task(const plain::JointTrajectory& msg) {
  Impl& s = *impl_;
  std::vector<Eigen::VectorXd> waypoints;
  std::string problem = read_task(msg, s.setup.robot.chain, waypoints);
  s.goal.reset();
  s.path.reset();
  if (!problem.empty()) {
    s.faults["task"] = problem;
    return problem;
  }
  s.faults.erase("task");
  s.path.emplace(std::move(waypoints));
  return "";
}

std::string AvoidanceNode::on_joint_state(const plain::JointState& msg, StepAnswer& answer) {
  Impl& s = *impl_;
  Eigen::VectorXd q, qdot;
  const std::string problem = read_joint_state(msg, s.setup.robot.chain, q, qdot);
  if (!problem.empty()) {
    s.faults["joint_states"] = problem;
    answer =
        s.answer(Impl::stop_decision(avoidance::Reason::kInvalidState), msg.header.stamp, "joint_states", 0.0, false);
    return problem;
  }
  s.faults.erase("joint_states");
  s.q = std::move(q);
  s.qdot = std::move(qdot);
  s.have_state = true;
  s.state_stamp = msg.header.stamp;
  if (s.goal) {
    s.path.emplace(std::vector<Eigen::VectorXd>{s.q, *s.goal});
    s.goal.reset();
  }
  answer = s.step(msg.header.stamp, "joint_states");
  return "";
}

StepAnswer AvoidanceNode::stop(const plain::Time& stamp, const std::string& why) {
  StepAnswer a = impl_->answer(Impl::stop_decision(avoidance::Reason::kStaleData), stamp, "watchdog", 0.0, false);
  a.diagnostics.values.push_back(value("watchdog", why));
  return a;
}

}  // namespace veer::rosnode
