// Reads a bag into plain messages (see bag_reader.hpp). Compiled as C++17.
#include "bag_reader.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include "ros_convert.hpp"
#include "veer/error.hpp"

namespace veer::rosnode {

std::vector<BagMessage> read_bag(const std::string& path) {
  std::vector<BagMessage> out;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    for (const rosbag::MessageInstance& m : rosbag::View(bag)) {
      const std::string& type = m.getDataType();
      const std::string& topic = m.getTopic();
      if (type == "sensor_msgs/Image") {
        out.push_back({topic, from_ros(*m.instantiate<sensor_msgs::Image>())});
      } else if (type == "sensor_msgs/CameraInfo") {
        out.push_back({topic, from_ros(*m.instantiate<sensor_msgs::CameraInfo>())});
      } else if (type == "sensor_msgs/PointCloud2") {
        out.push_back({topic, from_ros(*m.instantiate<sensor_msgs::PointCloud2>())});
      } else if (type == "sensor_msgs/JointState") {
        out.push_back({topic, from_ros(*m.instantiate<sensor_msgs::JointState>())});
      } else if (type == "trajectory_msgs/JointTrajectory") {
        out.push_back({topic, from_ros(*m.instantiate<trajectory_msgs::JointTrajectory>())});
      } else if (type == "diagnostic_msgs/DiagnosticArray") {
        out.push_back({topic, from_ros(*m.instantiate<diagnostic_msgs::DiagnosticArray>())});
      } else if (type == "tf2_msgs/TFMessage") {
        const auto tf = m.instantiate<tf2_msgs::TFMessage>();  // kept alive for the loop
        for (const auto& t : tf->transforms) {
          out.push_back({topic, BagTransform{t.header.frame_id, t.child_frame_id, from_ros(t.transform)}});
        }
      }
    }
  } catch (const rosbag::BagException& e) {
    throw InputError(path + ": " + e.what());
  }
  return out;
}

}  // namespace veer::rosnode
