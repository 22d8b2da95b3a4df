// veer_node: the avoidance controller as a ROS 1 node. Depth images (with CameraInfo) or point clouds, the camera
// pose from tf, joint states and a task in; a command for the arm and the status out. Topics, parameters and the
// fail-safe rules: docs/ros.md.
#include <baxter_core_msgs/JointCommand.h>
#include <ros/ros.h>
#include <std_msgs/Float64MultiArray.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "avoidance_node.hpp"
#include "ros_convert.hpp"
#include "veer/error.hpp"

namespace veer::rosnode {
namespace {

// The node's parameters (docs/ros.md).
NodeParams load_params(ros::NodeHandle& pn) {
  NodeParams p;
  pn.getParam("scenario", p.scenario);
  pn.getParam("robot", p.robot);
  if (p.robot.empty()) ros::param::get("robot_description", p.urdf_text);
  pn.getParam("base_link", p.base_link);
  pn.getParam("tip_link", p.tip_link);
  pn.getParam("controller_config", p.controller_config);
  pn.getParam("crop_min", p.crop_min);
  pn.getParam("crop_max", p.crop_max);
  pn.getParam("goal", p.goal);
  double x = 0.0;
  if (pn.getParam("speed_scale", x)) p.speed_scale = x;
  if (pn.getParam("camera_timeout", x)) p.camera_timeout_s = x;
  const std::string output = pn.param<std::string>("output", "trajectory");
  p.stream = output == "position" || output == "velocity" || output == "baxter";
  p.control_period_s = 1.0 / pn.param("control_rate", 100.0);
  return p;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

class VeerNode {
 public:
  VeerNode(ros::NodeHandle& nh, ros::NodeHandle& pn, const NodeParams& params) : node_(params), listener_(tf_buffer_) {
    base_frame_ = pn.param<std::string>("base_frame", "base");
    state_timeout_s_ = pn.param("state_timeout", 0.2);
    frame_hold_s_ = pn.param("frame_hold", 0.02);
    stats_file_ = pn.param<std::string>("stats_file", "");
    const std::string output = pn.param<std::string>("output", "trajectory");
    if (output != "trajectory" && output != "position" && output != "velocity" && output != "baxter") {
      throw InputError("~output: '" + output + "' is not 'trajectory', 'position', 'velocity' or 'baxter'");
    }
    position_output_ = output == "position";
    velocity_output_ = output == "velocity";
    baxter_output_ = output == "baxter";
    control_period_s_ = 1.0 / pn.param("control_rate", 100.0);
    if (baxter_output_) {  // the Baxter SDK's joint command topic of one limb
      const std::string side = pn.param<std::string>("baxter_side", "left");
      command_pub_ = nh.advertise<baxter_core_msgs::JointCommand>("/robot/limb/" + side + "/joint_command", 10);
    } else if (position_output_ || velocity_output_) {
      command_pub_ = nh.advertise<std_msgs::Float64MultiArray>("command", 10);
    } else {
      command_pub_ = nh.advertise<trajectory_msgs::JointTrajectory>("command", 10);
    }
    diagnostics_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("diagnostics", 50);
    markers_pub_ = pn.advertise<visualization_msgs::MarkerArray>("markers", 2);
    const auto hints = ros::TransportHints().tcpNoDelay();
    subs_.push_back(nh.subscribe("depth/image", 2, &VeerNode::on_image, this, hints));
    subs_.push_back(nh.subscribe("depth/camera_info", 2, &VeerNode::on_camera_info, this, hints));
    subs_.push_back(nh.subscribe("points", 2, &VeerNode::on_cloud, this, hints));
    subs_.push_back(nh.subscribe("joint_states", 10, &VeerNode::on_joint_state, this, hints));
    subs_.push_back(nh.subscribe("task", 2, &VeerNode::on_task, this, hints));
    watchdog_ = nh.createTimer(ros::Duration(control_period_s_), &VeerNode::on_watchdog, this);
  }

  ~VeerNode() { write_stats(); }
  VeerNode(const VeerNode&) = delete;
  VeerNode& operator=(const VeerNode&) = delete;

 private:
  // One error per topic and problem: repeated bad messages do not flood the log; a good one re-arms it.
  void report(const std::string& topic, const std::string& problem) {
    if (problem.empty()) {
      logged_.erase(topic);
      return;
    }
    if (logged_[topic] == problem) return;
    logged_[topic] = problem;
    if (problem.rfind("waiting for", 0) == 0) {  // start-up order of the topics, not a bad message
      ROS_WARN("%s: %s", topic.c_str(), problem.c_str());
      return;
    }
    ++errors_;
    ROS_ERROR("%s: %s; stopping the arm", topic.c_str(), problem.c_str());
  }

  std::optional<plain::Transform> camera_pose(const std::string& frame) {
    try {
      const auto tf = tf_buffer_.lookupTransform(base_frame_, frame, ros::Time(0));
      report("tf", "");
      return from_ros(tf.transform);
    } catch (const tf2::TransformException& e) {
      report("tf", "no transform " + base_frame_ + " <- '" + frame + "': " + e.what());
      return std::nullopt;
    }
  }

  void on_camera_info(const sensor_msgs::CameraInfo::ConstPtr& msg) {
    report(subs_[1].getTopic(), node_.on_camera_info(from_ros(*msg)));
  }

  // A frame newer than the newest joint state waits (at most ~frame_hold) for the state of its time, so that the
  // arm is removed from it where it was: topics arrive in any order.
  void on_image(const sensor_msgs::Image::ConstPtr& msg) {
    const ros::Time state = to_ros(node_.last_state_stamp());
    if (!state.isZero() && state < msg->header.stamp) {
      if (held_) process_image(held_);  // a newer frame replaces it: use the older one now
      held_ = msg;
      held_since_ = ros::WallTime::now();
      return;
    }
    process_image(msg);
  }

  void process_image(sensor_msgs::Image::ConstPtr msg) {  // by value: it may be held_
    held_.reset();
    const auto X_WC = camera_pose(msg->header.frame_id);
    if (!X_WC) {
      node_.input_fault("camera", "no camera pose from tf");
      return;
    }
    StepAnswer answer;
    node_.set_markers(markers_pub_.getNumSubscribers() > 0);
    const std::string problem = node_.on_depth_image(from_ros(*msg), *X_WC, answer);
    report(subs_[0].getTopic(), problem);
    publish(answer);
    publish_markers(answer);
  }

  void on_cloud(const sensor_msgs::PointCloud2::ConstPtr& msg) {
    const auto X_WS = camera_pose(msg->header.frame_id);
    if (!X_WS) {
      node_.input_fault("camera", "no sensor pose from tf");
      return;
    }
    StepAnswer answer;
    node_.set_markers(markers_pub_.getNumSubscribers() > 0);
    const std::string problem = node_.on_point_cloud(from_ros(*msg), *X_WS, answer);
    report(subs_[2].getTopic(), problem);
    publish(answer);
    publish_markers(answer);
  }

  // The frame's hulls, closest pair, the tip's path and the local goal, for RViz (frame steps only).
  void publish_markers(const StepAnswer& a) {
    node_.set_markers(false);
    if (markers_pub_.getNumSubscribers() == 0) return;
    visualization_msgs::MarkerArray out;
    const auto marker = [&](const char* ns, int type, const std::vector<double>& xyz, float r, float g, float b) {
      visualization_msgs::Marker m;
      m.header.frame_id = base_frame_;
      m.header.stamp = to_ros(a.frame_stamp);
      m.ns = ns;
      m.type = type;
      m.action = xyz.empty() ? visualization_msgs::Marker::DELETE : visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = type == visualization_msgs::Marker::SPHERE_LIST ? 0.04 : 0.01;
      if (type == visualization_msgs::Marker::TRIANGLE_LIST) m.scale.x = m.scale.y = m.scale.z = 1.0;
      m.color.r = r;
      m.color.g = g;
      m.color.b = b;
      m.color.a = type == visualization_msgs::Marker::TRIANGLE_LIST ? 0.5f : 1.0f;
      for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
        geometry_msgs::Point p;
        p.x = xyz[i];
        p.y = xyz[i + 1];
        p.z = xyz[i + 2];
        m.points.push_back(p);
      }
      out.markers.push_back(m);
    };
    marker("hulls", visualization_msgs::Marker::TRIANGLE_LIST, a.markers.hull_triangles, 1.0f, 0.4f, 0.1f);
    marker("closest_pair", visualization_msgs::Marker::LINE_LIST, a.markers.closest_pair, 1.0f, 0.0f, 0.0f);
    marker("tip_path", visualization_msgs::Marker::LINE_STRIP, a.markers.tip_path, 0.1f, 0.8f, 0.1f);
    marker("local_goal", visualization_msgs::Marker::SPHERE_LIST, a.markers.local_goal, 0.1f, 0.3f, 1.0f);
    markers_pub_.publish(out);
  }

  void on_task(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    report(subs_[4].getTopic(), node_.on_task(from_ros(*msg)));
  }

  void on_joint_state(const sensor_msgs::JointState::ConstPtr& msg) {
    StepAnswer answer;
    report(subs_[3].getTopic(), node_.on_joint_state(from_ros(*msg), answer));
    publish(answer);
    if (held_ && !(msg->header.stamp < held_->header.stamp)) process_image(held_);
  }

  // No joint states for longer than state_timeout: the arm's state is unknown, stop it.
  void on_watchdog(const ros::TimerEvent&) {
    if (held_ && (ros::WallTime::now() - held_since_).toSec() > frame_hold_s_) process_image(held_);
    const ros::Time now = ros::Time::now();
    const ros::Time last = to_ros(node_.last_state_stamp());
    if (last.isZero() || (now - last).toSec() <= state_timeout_s_) {
      watchdog_stopped_ = false;
      return;
    }
    if (!watchdog_stopped_) ROS_ERROR("joint_states: no message for %.3f s; stopping the arm", (now - last).toSec());
    watchdog_stopped_ = true;
    publish(node_.stop(from_ros(now), "no joint states"));
  }

  // A position stream (or Baxter's) has no setpoint before the first joint state: nothing is sent then.
  void publish(const StepAnswer& a) {
    if (baxter_output_) {
      if (!a.stream_position.empty()) {
        baxter_core_msgs::JointCommand out;
        out.mode = baxter_core_msgs::JointCommand::POSITION_MODE;
        out.names = a.command.joint_names;
        out.command = a.stream_position;
        command_pub_.publish(out);
      }
    } else if (position_output_ || velocity_output_) {
      std_msgs::Float64MultiArray out;
      out.data = position_output_ ? a.stream_position : a.stream_velocity;
      if (!out.data.empty()) command_pub_.publish(out);
    } else {
      command_pub_.publish(to_ros(a.command));
    }
    const double latency_s = (ros::Time::now() - to_ros(a.frame_stamp)).toSec();
    diagnostics_pub_.publish(to_ros(a.diagnostics));
    ++steps_;
    if (a.used_new_frame) {
      latency_ms_.push_back(latency_s * 1e3);
      cycle_ms_.push_back(a.cycle_s * 1e3);
    }
  }

  void write_stats() const {
    if (stats_file_.empty()) return;
    std::ofstream out(stats_file_);
    out << "{\"steps\": " << steps_ << ", \"errors\": " << errors_ << ", \"frames_used\": " << latency_ms_.size()
        << ", \"latency_ms\": {\"median\": " << percentile(latency_ms_, 0.5)
        << ", \"p95\": " << percentile(latency_ms_, 0.95)
        << "}, \"cycle_ms\": {\"median\": " << percentile(cycle_ms_, 0.5)
        << ", \"p95\": " << percentile(cycle_ms_, 0.95) << "}}\n";
  }

  AvoidanceNode node_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener listener_;
  std::string base_frame_;
  double state_timeout_s_{0.2};
  double frame_hold_s_{0.02};
  sensor_msgs::Image::ConstPtr held_;  // a frame waiting for the joint state of its time
  ros::WallTime held_since_;
  double control_period_s_{0.01};
  bool position_output_{false};
  bool velocity_output_{false};
  bool baxter_output_{false};
  bool watchdog_stopped_{false};
  std::string stats_file_;
  ros::Publisher command_pub_, diagnostics_pub_, markers_pub_;
  std::vector<ros::Subscriber> subs_;
  ros::Timer watchdog_;
  std::map<std::string, std::string> logged_;
  std::vector<double> latency_ms_, cycle_ms_;
  long steps_{0};
  long errors_{0};
};

}  // namespace
}  // namespace veer::rosnode

int main(int argc, char** argv) {
  ros::init(argc, argv, "veer_node");
  ros::NodeHandle nh;
  ros::NodeHandle pn("~");
  try {
    veer::rosnode::VeerNode node(nh, pn, veer::rosnode::load_params(pn));
    ROS_INFO("veer_node: ready");
    ros::spin();
  } catch (const veer::InputError& e) {
    ROS_FATAL("veer_node: %s", e.what());
    return 2;
  }
  return 0;
}
