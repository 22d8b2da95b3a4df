// Drives veer_node through its fail-safe cases with real traffic: the first camera frame, tf and task of a bag
// recorded from the simulated loop, and joint states at the start configuration.
//   fault_driver camera BAG          publishes the camera (frames at 30 Hz, CameraInfo, static tf) until killed
//   fault_driver baxter BAG          publishes task and joint states; checks that the node commands the Baxter
//                                    SDK's topic: baxter_core_msgs/JointCommand in position mode, the chain's
//                                    joints, finite positions within a control period's travel of the state
//   fault_driver stream BAG A_MAX    a velocity-controlled arm: publishes task, clouds and joint states in lock-step
//                                    with two nodes, one in velocity and one in position mode, integrates the
//                                    velocity stream into its joint states and checks that the position stream is
//                                    where that takes the arm; then the clouds stop: a stop brakes the velocity to
//                                    zero in a ramp within the acceleration limit A_MAX (rad/s^2), not a jump
//   fault_driver check BAG READY     publishes task and joint states (100 Hz) and checks, in order:
//     1. the node follows the task;
//     2. joint states with NaN, an image with the wrong encoding, an image whose size is not its CameraInfo's,
//        joint states with an unknown joint name: each gives one logged error naming the topic and the problem,
//        a stop, and the node answers again (follows) once good messages return;
//     3. touches READY, and once the camera publisher has been killed: a stop within 0.2 s of its last frame.
// Exit code 0 when every check passed; each failure is printed.
#include <baxter_core_msgs/JointCommand.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Recorded {
  sensor_msgs::Image image;
  sensor_msgs::CameraInfo info;
  tf2_msgs::TFMessage tf;
  trajectory_msgs::JointTrajectory task;
  sensor_msgs::JointState state;
  int found{0};
};

Recorded read_bag(const std::string& path) {
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  Recorded r;
  bool image = false, info = false, tf = false, task = false, state = false;
  for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
    if (!image && (image = (m.getTopic() == "/depth/image"))) r.image = *m.instantiate<sensor_msgs::Image>();
    if (!info && (info = (m.getTopic() == "/depth/camera_info"))) r.info = *m.instantiate<sensor_msgs::CameraInfo>();
    if (!tf && (tf = (m.getTopic() == "/tf_static"))) r.tf = *m.instantiate<tf2_msgs::TFMessage>();
    if (!task && (task = (m.getTopic() == "/task"))) r.task = *m.instantiate<trajectory_msgs::JointTrajectory>();
    if (!state && (state = (m.getTopic() == "/joint_states"))) r.state = *m.instantiate<sensor_msgs::JointState>();
  }
  r.found = image + info + tf + task + state;
  return r;
}

int run_camera(const Recorded& r) {
  ros::NodeHandle nh;
  tf2_ros::StaticTransformBroadcaster tf;
  tf.sendTransform(r.tf.transforms);
  auto image_pub = nh.advertise<sensor_msgs::Image>("depth/image", 2);
  auto info_pub = nh.advertise<sensor_msgs::CameraInfo>("depth/camera_info", 2);
  ros::Rate rate(30.0);
  while (ros::ok()) {
    sensor_msgs::Image image = r.image;
    sensor_msgs::CameraInfo info = r.info;
    image.header.stamp = info.header.stamp = ros::Time::now();
    info_pub.publish(info);
    image_pub.publish(image);
    rate.sleep();
  }
  return 0;
}

int run_baxter(const Recorded& r) {
  ros::NodeHandle nh;
  auto state_pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  auto task_pub = nh.advertise<trajectory_msgs::JointTrajectory>("task", 1, true);
  task_pub.publish(r.task);
  int received = 0, good = 0;
  std::string problem;
  auto sub = nh.subscribe<baxter_core_msgs::JointCommand>(
      "/robot/limb/left/joint_command", 10, [&](const baxter_core_msgs::JointCommand::ConstPtr& m) {
        ++received;
        bool ok = m->mode == baxter_core_msgs::JointCommand::POSITION_MODE && m->names == r.task.joint_names &&
                  m->command.size() == m->names.size();
        for (std::size_t i = 0; ok && i < m->command.size(); ++i) {
          // The arm is at rest at the start: a position command moves at most a control period's travel.
          ok = std::isfinite(m->command[i]) && std::abs(m->command[i] - r.state.position[i]) < 0.05;
        }
        if (ok) ++good;
        if (!ok && problem.empty()) problem = "a command with the wrong mode, names or positions";
      });
  ros::Rate rate(100.0);
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(15.0);
  while (ros::ok() && good < 20 && problem.empty() && ros::WallTime::now() < end) {
    sensor_msgs::JointState js = r.state;
    js.header.stamp = ros::Time::now();
    state_pub.publish(js);
    ros::spinOnce();
    rate.sleep();
  }
  std::printf("%s: %d Baxter joint commands received, %d good%s%s\n", good >= 20 && problem.empty() ? "ok" : "FAIL",
              received, good, problem.empty() ? "" : "; ", problem.c_str());
  return good >= 20 && problem.empty() ? 0 : 1;
}

// One node of the stream check: its commands and the (trigger, stamp) of its diagnostics, in arrival order.
struct StreamNode {
  std::vector<std::vector<double>> commands;
  std::vector<std::pair<std::string, ros::Time>> answers;
  std::vector<std::string> actions;

  void on_command(const std_msgs::Float64MultiArray::ConstPtr& m) { commands.push_back(m->data); }
  void on_diagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    if (m->status.empty()) return;
    std::string trigger, action, why;
    for (const auto& kv : m->status.front().values) {
      if (kv.key == "trigger") trigger = kv.value;
      if (kv.key == "action") action = kv.value;
      if (kv.key == "reason" || kv.key == "faults") why += (why.empty() ? "" : ", ") + kv.value;
    }
    answers.emplace_back(trigger, m->header.stamp);
    actions.push_back(action + " (" + why + ")");
  }
  bool answered(const std::string& trigger, const ros::Time& stamp) const {
    return std::find(answers.begin(), answers.end(), std::make_pair(trigger, stamp)) != answers.end();
  }
  // Every answer since `start()` has its command too (they come on two connections; a position stream sends none
  // before the first joint state).
  void start() {
    commands_before = commands.size();
    answers_before = answers.size();
  }
  bool complete() const { return commands.size() - commands_before == answers.size() - answers_before; }
  std::size_t commands_before{0}, answers_before{0};
};

int run_stream(const Recorded& r, double a_max) {
  ros::NodeHandle nh;
  tf2_ros::StaticTransformBroadcaster tf;
  tf.sendTransform(r.tf.transforms);
  auto state_pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  auto cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("points", 2);
  auto task_pub = nh.advertise<trajectory_msgs::JointTrajectory>("task", 1, true);
  task_pub.publish(r.task);
  // The camera: a cloud of a 10 cm cube of points (2 cm apart) in the base frame, far from the arm's sweep.
  sensor_msgs::PointCloud2 cloud;
  cloud.header.frame_id = "base";
  for (const char* name : {"x", "y", "z"}) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = static_cast<std::uint32_t>(4 * cloud.fields.size());
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  cloud.point_step = 12;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      for (int l = 0; l < 6; ++l) {
        const float xyz[3] = {1.2f + 0.02f * i, -0.5f + 0.02f * j, 0.8f + 0.02f * l};
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(xyz);
        cloud.data.insert(cloud.data.end(), bytes, bytes + sizeof xyz);
      }
    }
  }
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(cloud.data.size() / cloud.point_step);
  cloud.row_step = static_cast<std::uint32_t>(cloud.data.size());
  cloud.is_dense = true;
  StreamNode velocity, position;
  std::vector<ros::Subscriber> subs{
      nh.subscribe("stream/velocity", 100, &StreamNode::on_command, &velocity),
      nh.subscribe("stream/velocity_diagnostics", 100, &StreamNode::on_diagnostics, &velocity),
      nh.subscribe("stream/position", 100, &StreamNode::on_command, &position),
      nh.subscribe("stream/position_diagnostics", 100, &StreamNode::on_diagnostics, &position)};
  const auto wait_for = [](const std::function<bool()>& done, double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.0005).sleep();
    }
    return false;
  };
  const auto frame = [&](const ros::Time& stamp) {
    cloud.header.stamp = stamp;
    cloud_pub.publish(cloud);
  };
  // Frames before any joint state, until both nodes answer one: their tf is in.
  const bool ready = wait_for(
      [&] {
        frame(ros::Time::now());
        return wait_for([&] { return !velocity.answers.empty() && !position.answers.empty(); }, 0.03);
      },
      10.0);
  if (!ready) {
    std::printf("FAIL: the stream nodes do not answer frames\n");
    return 1;
  }
  wait_for([] { return false; }, 0.1);  // the last answers of the warm-up
  velocity.start();
  position.start();

  // Lock-step at 100 Hz: a joint state (and at every third step a frame of its stamp), both nodes' answers, then
  // the arm moves one period at the commanded velocity. 40 steps with the camera, 60 without.
  constexpr double dt = 0.01;
  constexpr int kCameraSteps = 40, kSteps = 100;
  std::vector<double> q = r.state.position;
  const std::vector<double> q0 = q;
  std::vector<std::vector<double>> v_of_step;
  std::vector<std::string> action_of_step;
  int failures = 0;
  double worst_position = 0.0, peak_speed = 0.0;
  const auto fail = [&](const std::string& what) {
    if (failures++ < 10) std::printf("FAIL: %s\n", what.c_str());
  };
  ros::Rate rate(1.0 / dt);
  for (int k = 0; k < kSteps && ros::ok(); ++k) {
    sensor_msgs::JointState js = r.state;
    js.position = q;
    js.velocity.assign(q.size(), 0.0);
    if (!v_of_step.empty()) js.velocity = v_of_step.back();
    js.header.stamp = ros::Time::now();
    state_pub.publish(js);
    const bool with_frame = k < kCameraSteps && k % 3 == 0;
    if (with_frame) frame(js.header.stamp);
    const auto done = [&](const StreamNode& n) {
      return n.answered("joint_states", js.header.stamp) && (!with_frame || n.answered("frame", js.header.stamp)) &&
             n.complete();
    };
    if (!wait_for([&] { return done(velocity) && done(position); }, 1.0)) {
      fail("step " + std::to_string(k) + ": no answer from both nodes (commands, answers: " +
           std::to_string(velocity.commands.size()) + ", " + std::to_string(velocity.answers.size()) + "; " +
           std::to_string(position.commands.size()) + ", " + std::to_string(position.answers.size()) + ")");
      break;
    }
    const std::vector<double>& v = velocity.commands.back();
    const std::vector<double>& p = position.commands.back();
    if (v.size() != q.size() || p.size() != q.size()) {
      fail("step " + std::to_string(k) + ": a command of the wrong size");
      break;
    }
    double speed = 0.0;
    for (std::size_t j = 0; j < q.size(); ++j) {
      q[j] += dt * v[j];  // the arm holds the velocity for one period
      worst_position = std::max(worst_position, std::abs(q[j] - p[j]));
      speed = std::max(speed, std::abs(v[j]));
    }
    peak_speed = std::max(peak_speed, speed);
    v_of_step.push_back(v);
    action_of_step.push_back(velocity.actions.back());
    rate.sleep();
  }
  if (failures > 0) return 1;

  // Checks: the position stream is the integrated velocity stream; the velocity changes within the acceleration
  // limit at every step (with the reference joint-state speed zero at the start); the camera's loss stops the arm
  // in a ramp: not a jump to zero, and at rest within the braking time from the peak speed.
  double travel = 0.0;
  for (std::size_t j = 0; j < q.size(); ++j) travel = std::max(travel, std::abs(q[j] - q0[j]));
  std::printf(
      "stream: %zu steps, travel %.3f rad, peak speed %.3f rad/s, |position - integrated velocity| <= %.2e rad\n",
      v_of_step.size(), travel, peak_speed, worst_position);
  if (worst_position > 1e-9) fail("the position stream is not the integrated velocity stream");
  if (peak_speed < 0.3) fail("the arm did not get up to speed while following");
  const int last_frame = (kCameraSteps - 1) / 3 * 3;
  int first_stop = -1;
  for (std::size_t k = 0; k < v_of_step.size(); ++k) {
    const std::vector<double> before = k == 0 ? std::vector<double>(q.size(), 0.0) : v_of_step[k - 1];
    for (std::size_t j = 0; j < q.size(); ++j) {
      if (std::abs(v_of_step[k][j] - before[j]) > a_max * dt * (1.0 + 1e-9)) {
        fail("step " + std::to_string(k) + ", joint " + std::to_string(j) + ": velocity change " +
             std::to_string(v_of_step[k][j] - before[j]) + " rad/s above the acceleration limit");
      }
    }
  }
  // The stop the clouds' loss causes: the node's camera timeout (0.15 s) after the last one; every later step a
  // stop, the first of them where the ramp starts.
  const int stale = last_frame + 20;  // 0.2 s: the timeout and some jitter of the steps
  for (int k = stale; k < static_cast<int>(action_of_step.size()); ++k) {
    if (action_of_step[k].rfind("stop", 0) != 0)
      fail("step " + std::to_string(k) + ": '" + action_of_step[k] + "' after the clouds stopped");
  }
  for (int k = stale; k >= 0 && action_of_step[k].rfind("stop", 0) == 0; --k) first_stop = k;
  for (int k = 1; k < last_frame; ++k) {
    if (action_of_step[k].rfind("stop", 0) == 0) {
      fail("step " + std::to_string(k) + ": '" + action_of_step[k] + "' while the clouds show nothing near the arm");
      break;
    }
  }
  if (first_stop < 0) {
    fail("no stop after the last cloud");
    return 1;
  }
  const auto norm = [](const std::vector<double>& v) {
    double n = 0.0;
    for (double x : v) n = std::max(n, std::abs(x));
    return n;
  };
  const double speed_at_stop = norm(v_of_step[first_stop - 1]);
  const int braking_steps = static_cast<int>(std::ceil(speed_at_stop / (a_max * dt))) + 1;
  int at_rest = -1;
  for (int k = first_stop; k < static_cast<int>(v_of_step.size()); ++k) {
    if (norm(v_of_step[k]) > norm(v_of_step[k - 1]) + 1e-12)
      fail("step " + std::to_string(k) + ": faster while stopping");
    if (at_rest < 0 && norm(v_of_step[k]) == 0.0) at_rest = k;
    if (at_rest >= 0 && norm(v_of_step[k]) != 0.0) fail("step " + std::to_string(k) + ": moving again after rest");
  }
  std::printf("stop at step %d (%.3f s after the last frame) from %.3f rad/s: at rest after %d steps (bound %d)\n",
              first_stop, (first_stop - last_frame) * dt, speed_at_stop, at_rest < 0 ? -1 : at_rest - first_stop + 1,
              braking_steps);
  if (speed_at_stop > a_max * dt && norm(v_of_step[first_stop]) == 0.0) fail("the stop jumps to zero velocity");
  if (at_rest < 0 || at_rest - first_stop + 1 > braking_steps) fail("not at rest within the braking time");
  std::printf("%s: velocity and position streams\n", failures == 0 ? "ok" : "FAIL");
  return failures == 0 ? 0 : 1;
}

class Checker {
 public:
  explicit Checker(const Recorded& r) : r_(r) {
    state_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
    image_pub_ = nh_.advertise<sensor_msgs::Image>("depth/image", 2);
    task_pub_ = nh_.advertise<trajectory_msgs::JointTrajectory>("task", 1, true);
    diag_sub_ = nh_.subscribe("diagnostics", 100, &Checker::on_diagnostics, this);
    log_sub_ = nh_.subscribe("/rosout", 100, &Checker::on_log, this);
    image_sub_ = nh_.subscribe("depth/image", 5, &Checker::on_image, this);
    timer_ = nh_.createTimer(ros::Duration(0.01), &Checker::on_tick, this);
    task_pub_.publish(r_.task);
  }

  int run(const std::string& ready) {
    check(wait_for([&] { return following_; }, 15.0), "the node follows the task with good inputs");
    fault("joint_states with a NaN position", "/joint_states", "not finite",
          [&](sensor_msgs::JointState& js) { js.position[0] = std::numeric_limits<double>::quiet_NaN(); });
    fault_image("an image with the wrong encoding", "encoding 'rgb8'",
                [&](sensor_msgs::Image& im) { im.encoding = "rgb8"; });
    fault_image("an image whose size is not its CameraInfo's", "but its CameraInfo says", [&](sensor_msgs::Image& im) {
      im.height /= 2;
      im.data.resize(static_cast<std::size_t>(im.step) * im.height);
    });
    fault("joint_states with an unknown joint name", "/joint_states", "left_s9", [&](sensor_msgs::JointState& js) {
      for (auto& n : js.name) {
        if (n == "left_s0") n = "left_s9";
      }
    });
    std::ofstream(ready) << "ready\n";
    const bool lost =
        wait_for([&] { return !last_image_.isZero() && (ros::Time::now() - last_image_).toSec() > 0.1; }, 15.0);
    check(lost, "the camera publisher was killed");
    if (lost) {
      const ros::Time last = last_image_;
      stop_seen_ = ros::Time();
      following_ = false;
      watch_stop_after_ = last;
      wait_for([&] { return !stop_seen_.isZero(); }, 2.0);
      const double delay = stop_seen_.isZero() ? INFINITY : (stop_seen_ - last).toSec();
      std::printf("camera lost: first stop %.3f s after the last frame\n", delay);
      check(delay <= 0.2, "a stop within 0.2 s of the camera's last frame");
    }
    return failures_ == 0 ? 0 : 1;
  }

 private:
  void check(bool ok, const std::string& what) {
    std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
    std::fflush(stdout);
    if (!ok) ++failures_;
  }

  bool wait_for(const std::function<bool()>& done, double timeout_s) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < end) {
      ros::spinOnce();
      if (done()) return true;
      ros::WallDuration(0.002).sleep();
    }
    return false;
  }

  // Three bad messages in a row: one error, a stop; then good traffic again: the node follows again.
  void expect_after_fault(const std::string& what, const std::string& topic, const std::string& keyword,
                          const std::function<void()>& inject) {
    const std::size_t errors_before = errors_.size();
    stop_seen_ = ros::Time();
    watch_stop_after_ = ros::Time(0, 1);
    inject();
    const bool stopped = wait_for([&] { return !stop_seen_.isZero(); }, 1.0);
    wait_for([] { return false; }, 0.3);  // let the log catch up
    int matching = 0, on_topic = 0;
    for (std::size_t i = errors_before; i < errors_.size(); ++i) {
      if (errors_[i].rfind(topic + ":", 0) != 0) continue;
      ++on_topic;
      if (errors_[i].find(keyword) != std::string::npos) ++matching;
    }
    check(stopped, what + ": stop");
    check(matching == 1 && on_topic == 1, what + ": one error naming " + topic + " and '" + keyword + "' (" +
                                              std::to_string(on_topic) + " errors on the topic)");
    following_ = false;
    check(wait_for([&] { return following_; }, 3.0), what + ": the node follows again on good messages");
  }

  void fault(const std::string& what, const std::string& topic, const std::string& keyword,
             const std::function<void(sensor_msgs::JointState&)>& spoil) {
    expect_after_fault(what, topic, keyword, [&] {
      spoil_state_ = spoil;
      bad_left_ = 3;
    });
  }

  void fault_image(const std::string& what, const std::string& keyword,
                   const std::function<void(sensor_msgs::Image&)>& spoil) {
    // Back to back, between two frames of the camera publisher.
    expect_after_fault(what, "/depth/image", keyword, [&] {
      for (int i = 0; i < 2; ++i) {
        sensor_msgs::Image im = r_.image;
        im.header.stamp = ros::Time::now();
        spoil(im);
        image_pub_.publish(im);
      }
    });
  }

  void on_tick(const ros::TimerEvent&) {
    sensor_msgs::JointState js = r_.state;
    js.header.stamp = ros::Time::now();
    if (bad_left_ > 0) {
      spoil_state_(js);
      --bad_left_;
    }
    state_pub_.publish(js);
  }

  void on_diagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
    if (msg->status.empty()) return;
    std::string action;
    for (const auto& kv : msg->status.front().values) {
      if (kv.key == "action") action = kv.value;
    }
    if (action != "stop") following_ = true;
    if (action == "stop" && stop_seen_.isZero() && msg->header.stamp > watch_stop_after_)
      stop_seen_ = msg->header.stamp;
  }

  void on_log(const rosgraph_msgs::Log::ConstPtr& msg) {
    if (msg->name == "/veer_node" && msg->level >= rosgraph_msgs::Log::ERROR) errors_.push_back(msg->msg);
  }

  void on_image(const sensor_msgs::Image::ConstPtr& msg) {
    if (msg->encoding == r_.image.encoding && msg->height == r_.image.height) last_image_ = msg->header.stamp;
  }

  const Recorded& r_;
  ros::NodeHandle nh_;
  ros::Publisher state_pub_, image_pub_, task_pub_;
  ros::Subscriber diag_sub_, log_sub_, image_sub_;
  ros::Timer timer_;
  std::function<void(sensor_msgs::JointState&)> spoil_state_;
  int bad_left_{0};
  bool following_{false};
  ros::Time stop_seen_;
  ros::Time watch_stop_after_;
  ros::Time last_image_;
  std::vector<std::string> errors_;
  int failures_{0};
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fault_driver", ros::init_options::AnonymousName);
  if (argc < 3) {
    std::fprintf(stderr, "usage: fault_driver camera|baxter|stream|check BAG [READY|A_MAX]\n");
    return 2;
  }
  const std::string role = argv[1];
  const Recorded r = read_bag(argv[2]);
  if (r.found != 5) {
    std::fprintf(stderr, "%s: the bag lacks a frame, CameraInfo, tf, task or joint state\n", argv[2]);
    return 2;
  }
  if (role == "camera") return run_camera(r);
  if (role == "baxter") return run_baxter(r);
  if (role == "stream" && argc == 4) return run_stream(r, std::atof(argv[3]));
  if (role == "check" && argc == 4) return Checker(r).run(argv[3]);
  std::fprintf(stderr, "usage: fault_driver camera|baxter|stream|check BAG [READY|A_MAX]\n");
  return 2;
}
