// The messages of a bag as plain structs (plain_messages.hpp), in the bag's order, through the rosbag C++ API (no
// roscore). This header includes neither ROS nor veer.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "plain_messages.hpp"

namespace veer::rosnode {

/// A transform of /tf or /tf_static: parent <- child.
struct BagTransform {
  std::string parent;
  std::string child;
  plain::Transform transform;
};

/// One message of a bag that veer reads; `topic` as recorded.
struct BagMessage {
  std::string topic;
  std::variant<plain::Image, plain::CameraInfo, plain::PointCloud2, plain::JointState, plain::JointTrajectory,
               plain::Diagnostics, BagTransform>
      message;
};

/// Every Image, CameraInfo, PointCloud2, JointState, JointTrajectory, DiagnosticArray and tf message of the bag
/// (one BagTransform per transform), in time order. Throws veer::InputError naming the file when it cannot be read.
[[nodiscard]] std::vector<BagMessage> read_bag(const std::string& path);

}  // namespace veer::rosnode
