// veer_sim_node: a scenario's simulated cell as a ROS robot and camera. Publishes the depth frames, CameraInfo,
// the camera's static tf, the joint states and the task; executes the commands veer_node answers with on the
// simulated arm (the closed loop's executor and limits); writes the ground-truth report and, on request, a bag of
// the run. Lock-step: each control step waits for the answer to it (docs/ros.md).
#include <geometry_msgs/TransformStamped.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <deque>
#include <exception>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "ros_convert.hpp"
#include "sim_cell.hpp"

namespace veer::rosnode {
namespace {

class RosLink final : public CellLink {
 public:
  RosLink(ros::NodeHandle& nh, const CellInfo& info, const std::string& base_frame, const std::string& camera_frame,
          double timeout_s, const std::string& bag_path)
      : info_(info), camera_frame_(camera_frame), timeout_s_(timeout_s) {
    const auto hints = ros::TransportHints().tcpNoDelay();
    image_pub_ = nh.advertise<sensor_msgs::Image>("depth/image", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("depth/camera_info", 2);
    state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    task_pub_ = nh.advertise<trajectory_msgs::JointTrajectory>("task", 1, true);
    command_sub_ = nh.subscribe("command", 50, &RosLink::on_command, this, hints);
    diagnostics_sub_ = nh.subscribe("diagnostics", 100, &RosLink::on_diagnostics, this, hints);
    camera_tf_.header.stamp = ros::Time::now();
    camera_tf_.header.frame_id = base_frame;
    camera_tf_.child_frame_id = camera_frame;
    camera_tf_.transform = to_ros(info.camera_pose);
    tf_.sendTransform(camera_tf_);
    if (!bag_path.empty()) {
      bag_.emplace();
      bag_->open(bag_path, rosbag::bagmode::Write);
      topics_ = {nh.resolveName("depth/image"), nh.resolveName("depth/camera_info"), nh.resolveName("joint_states"),
                 nh.resolveName("task"),        nh.resolveName("command"),           nh.resolveName("diagnostics")};
      tf2_msgs::TFMessage tf;
      tf.transforms.push_back(camera_tf_);
      record("/tf_static", tf, camera_tf_.header.stamp);
    }
  }

  ~RosLink() override {
    if (bag_) bag_->close();
  }
  RosLink(const RosLink&) = delete;
  RosLink& operator=(const RosLink&) = delete;

  // Waits until veer_node is connected and answers a joint state at the start configuration.
  bool connect() override {
    plain::JointTrajectory task = info_.task;
    task.header.stamp = from_ros(ros::Time::now());
    const trajectory_msgs::JointTrajectory task_msg = to_ros(task);
    task_pub_.publish(task_msg);
    record(topics_.size() > 3 ? topics_[3] : "", task_msg, task_msg.header.stamp);
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(20.0);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      if (image_pub_.getNumSubscribers() > 0 && info_pub_.getNumSubscribers() > 0 &&
          state_pub_.getNumSubscribers() > 0 && task_pub_.getNumSubscribers() > 0 &&
          command_sub_.getNumPublishers() > 0 && diagnostics_sub_.getNumPublishers() > 0) {
        // The intrinsics first, so that the first frame finds them (topics arrive in any order).
        sensor_msgs::CameraInfo info_msg = to_ros(info_.camera_info);
        info_msg.header.stamp = ros::Time::now();
        info_msg.header.frame_id = camera_frame_;
        info_pub_.publish(info_msg);
        record(topics_.empty() ? "" : topics_[1], info_msg, info_msg.header.stamp);
        plain::JointState js;
        js.header.stamp = from_ros(ros::Time::now());
        js.name = info_.joint_names;
        js.position = info_.start;
        js.velocity.assign(info_.start.size(), 0.0);
        // Answered with the task in hand (before it, every answer is a stop for want of a task).
        const auto a = wait_answer(js, 0.2);
        if (a && a->diagnostics.value("reason") != "invalid_state") return true;
      } else {
        ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.05));
      }
    }
    return false;
  }

  std::optional<SimAnswer> state_and_frame(const plain::JointState& js, const plain::Image& image,
                                           const plain::CameraInfo& info) override {
    const sensor_msgs::JointState state_msg = to_ros(js);
    state_pub_.publish(state_msg);
    record(topics_.empty() ? "" : topics_[2], state_msg, state_msg.header.stamp);
    sensor_msgs::CameraInfo info_msg = to_ros(info);
    info_msg.header.frame_id = camera_frame_;
    sensor_msgs::Image image_msg = to_ros(image);
    image_msg.header.frame_id = camera_frame_;
    info_pub_.publish(info_msg);
    image_pub_.publish(image_msg);
    record(topics_.empty() ? "" : topics_[1], info_msg, info_msg.header.stamp);
    record(topics_.empty() ? "" : topics_[0], image_msg, image_msg.header.stamp);
    if (!wait(state_msg.header.stamp, answers_, timeout_s_)) return std::nullopt;
    return wait(image_msg.header.stamp, frame_answers_, timeout_s_);
  }

  std::optional<SimAnswer> state(const plain::JointState& js) override { return wait_answer(js, timeout_s_); }

 private:
  std::optional<SimAnswer> wait_answer(const plain::JointState& js, double timeout_s) {
    const sensor_msgs::JointState msg = to_ros(js);
    state_pub_.publish(msg);
    record(topics_.empty() ? "" : topics_[2], msg, msg.header.stamp);
    return wait(msg.header.stamp, answers_, timeout_s);
  }

  // The answer (status and command) under `stamp` in `answers`.
  std::optional<SimAnswer> wait(const ros::Time& stamp, std::map<ros::Time, diagnostic_msgs::DiagnosticArray>& answers,
                                double timeout_s) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout_s);
    while (ros::ok() && ros::WallTime::now() < deadline) {
      const auto d = answers.find(stamp);
      const auto c = commands_.find(stamp);
      if (d != answers.end() && c != commands_.end() && !c->second.empty()) {
        SimAnswer a{from_ros(c->second.front()), from_ros(d->second)};
        answers.erase(d);
        c->second.pop_front();
        if (c->second.empty()) commands_.erase(c);
        return a;
      }
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
    }
    return std::nullopt;
  }

  void on_command(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
    record(topics_.empty() ? "" : topics_[4], *msg, msg->header.stamp);
    commands_[msg->header.stamp].push_back(*msg);  // in publication order: the state's answer, then the frame's
  }

  void on_diagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& msg) {
    record(topics_.empty() ? "" : topics_[5], *msg, msg->header.stamp);
    const plain::Diagnostics d = from_ros(*msg);
    const std::string trigger = d.value("trigger");
    if (trigger == "frame") {
      frame_answers_[msg->header.stamp] = *msg;
    } else if (trigger == "joint_states") {
      answers_[msg->header.stamp] = *msg;
    }
  }

  // Bag times strictly increase in the order of the loop's protocol, so a replay reads the messages as they
  // happened (the stamps of a frame, its joint state and the answers are equal).
  template <typename M>
  void record(const std::string& topic, const M& msg, const ros::Time& stamp) {
    if (!bag_ || topic.empty()) return;
    ros::Time t = stamp < last_bag_time_ ? last_bag_time_ : stamp;
    if (t == last_bag_time_) t += ros::Duration(0, 1);
    last_bag_time_ = t;
    bag_->write(topic, t, msg);
  }

  const CellInfo& info_;
  std::string camera_frame_;
  double timeout_s_;
  ros::Publisher image_pub_, info_pub_, state_pub_, task_pub_;
  ros::Subscriber command_sub_, diagnostics_sub_;
  tf2_ros::StaticTransformBroadcaster tf_;
  geometry_msgs::TransformStamped camera_tf_;
  std::map<ros::Time, std::deque<trajectory_msgs::JointTrajectory>> commands_;
  std::map<ros::Time, diagnostic_msgs::DiagnosticArray> answers_;
  std::map<ros::Time, diagnostic_msgs::DiagnosticArray> frame_answers_;
  std::optional<rosbag::Bag> bag_;
  std::vector<std::string> topics_;
  ros::Time last_bag_time_;
};

}  // namespace
}  // namespace veer::rosnode

int main(int argc, char** argv) {
  ros::init(argc, argv, "veer_sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle pn("~");
  veer::rosnode::SimParams params;
  pn.getParam("scenario", params.scenario);
  pn.getParam("width", params.width);
  pn.getParam("height", params.height);
  pn.getParam("duration", params.duration_s);
  const std::string report = pn.param<std::string>("report", "");
  const std::string bag = pn.param<std::string>("bag", "");
  try {
    veer::rosnode::SimulatedCell cell(params);
    veer::rosnode::RosLink link(nh, cell.info(), pn.param<std::string>("base_frame", "base"),
                                pn.param<std::string>("camera_frame", "camera_depth_optical_frame"),
                                pn.param("answer_timeout", 1.0), bag);
    int timeouts = 0;
    bool collided = false, reached = false;
    const std::string json = cell.run(link, timeouts, collided, reached);
    if (!report.empty()) std::ofstream(report) << json;
    if (timeouts > 0)
      ROS_ERROR("veer_sim_node: %d steps without an answer on %s", timeouts, nh.resolveName("command").c_str());
    ROS_INFO("veer_sim_node: done: %s, goal %s, %d unanswered steps", collided ? "COLLISION" : "no collision",
             reached ? "reached" : "NOT reached", timeouts);
    return collided || !reached || timeouts > 0 ? 1 : 0;
  } catch (const std::exception& e) {
    ROS_FATAL("veer_sim_node: %s", e.what());
    return 2;
  }
}
