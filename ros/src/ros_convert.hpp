// ROS messages to the plain structs of plain_messages.hpp and back: field copies only. Included only by the
// translation units compiled as C++17 (see plain_messages.hpp).
#pragma once

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Transform.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <trajectory_msgs/JointTrajectory.h>

#include "plain_messages.hpp"

namespace veer::rosnode {

plain::Time from_ros(const ros::Time& t);
ros::Time to_ros(const plain::Time& t);
plain::Image from_ros(const sensor_msgs::Image& m);
plain::CameraInfo from_ros(const sensor_msgs::CameraInfo& m);
plain::PointCloud2 from_ros(const sensor_msgs::PointCloud2& m);
plain::JointState from_ros(const sensor_msgs::JointState& m);
plain::JointTrajectory from_ros(const trajectory_msgs::JointTrajectory& m);
plain::Diagnostics from_ros(const diagnostic_msgs::DiagnosticArray& m);
plain::Transform from_ros(const geometry_msgs::Transform& m);

sensor_msgs::Image to_ros(const plain::Image& m);
sensor_msgs::CameraInfo to_ros(const plain::CameraInfo& m);
sensor_msgs::JointState to_ros(const plain::JointState& m);
trajectory_msgs::JointTrajectory to_ros(const plain::JointTrajectory& m);
diagnostic_msgs::DiagnosticArray to_ros(const plain::Diagnostics& m);
geometry_msgs::Transform to_ros(const plain::Transform& m);

}  // namespace veer::rosnode
