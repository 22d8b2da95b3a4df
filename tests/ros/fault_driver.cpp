// Drives veer_node through its fail-safe cases with real traffic: the first camera frame, tf and task of a bag
// recorded from the simulated loop, and joint states at the start configuration.
//   fault_driver camera BAG          publishes the camera (frames at 30 Hz, CameraInfo, static tf) until killed
//   fault_driver baxter BAG          publishes task and joint states; checks that the node commands the Baxter
//                                    SDK's topic: baxter_core_msgs/JointCommand in position mode, the chain's
//                                    joints, finite positions within a control period's travel of the state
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
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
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
    std::fprintf(stderr, "usage: fault_driver camera|check BAG [READY]\n");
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
  if (role == "check" && argc == 4) return Checker(r).run(argv[3]);
  std::fprintf(stderr, "usage: fault_driver camera|baxter|check BAG [READY]\n");
  return 2;
}
