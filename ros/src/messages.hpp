// ROS messages to veer's plain types and back, with every check a message from a sensor or a task needs.
// Each reader returns the problem as one line ("" when the message is usable) and leaves its outputs unspecified
// on a problem: the caller logs it with the topic's name and fails safe.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>
#include "plain_messages.hpp"

#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_image.hpp"
#include "veer/perception/point_cloud.hpp"
#include "veer/robot/kinematic_chain.hpp"

namespace veer::rosnode {

/// A depth image in 16UC1 (millimetres) or 32FC1 (metres; NaN, Inf, 0 and negative values are invalid pixels,
/// depths above 65.535 m too) as millimetres. Problems: another encoding, big-endian data, a zero size, a step or
/// data size that does not match width x height.
[[nodiscard]] std::string read_depth_image(const plain::Image& msg, perception::DepthImage& out);

/// The pinhole model of a CameraInfo (K; distortion is ignored, as for a rectified depth stream), with the depth
/// range veer uses. Problems: zero size, non-finite or non-positive focal lengths, a size different from
/// `image_width` x `image_height` when those are > 0.
[[nodiscard]] std::string read_camera_info(const plain::CameraInfo& msg, double min_depth_m, double max_depth_m,
                                           perception::CameraModel& out);

/// The x, y, z fields (FLOAT32 or FLOAT64) of a PointCloud2 in its sensor frame; organised when height > 1.
/// Problems: missing or non-float x/y/z fields, big-endian data, point_step or row_step too small for the fields,
/// data size different from row_step x height.
[[nodiscard]] std::string read_point_cloud(const plain::PointCloud2& msg, perception::PointCloud& out);

/// Joint positions (and velocities, 0 when absent) in chain order, matched by name; names the chain does not have
/// are ignored. Problems: a chain joint missing (the message lists the names given), position or velocity arrays
/// whose size differs from name's, NaN or Inf values.
[[nodiscard]] std::string read_joint_state(const plain::JointState& msg, const robot::KinematicChain& chain,
                                           Eigen::VectorXd& q, Eigen::VectorXd& qdot);

/// A task: the positions of every point in chain order, matched by joint_names. Problems: no points, a joint name
/// the chain does not have, a chain joint missing, a point whose positions size differs from joint_names', NaN or
/// Inf, a waypoint outside the joint limits.
[[nodiscard]] std::string read_task(const plain::JointTrajectory& msg, const robot::KinematicChain& chain,
                                    std::vector<Eigen::VectorXd>& waypoints);

/// A rigid transform. Problems: NaN or Inf, a quaternion whose norm is not within 1e-6 of 1.
[[nodiscard]] std::string read_transform(const plain::Transform& msg, Eigen::Isometry3d& out);

/// The transform message of a pose.
[[nodiscard]] plain::Transform to_transform_msg(const Eigen::Isometry3d& X);

/// A 16UC1 image message of `image` (millimetres).
[[nodiscard]] plain::Image to_image_msg(const perception::DepthImage& image);

/// The CameraInfo message of a pinhole model (no distortion).
[[nodiscard]] plain::CameraInfo to_camera_info_msg(const perception::CameraModel& camera);

}  // namespace veer::rosnode
