// Field copies between ROS messages and plain structs (see ros_convert.hpp). Compiled as C++17.
#include "ros_convert.hpp"

#include <algorithm>

namespace veer::rosnode {

plain::Time from_ros(const ros::Time& t) { return {t.sec, t.nsec}; }
ros::Time to_ros(const plain::Time& t) { return ros::Time(t.sec, t.nsec); }

namespace {
plain::Header header(const std_msgs::Header& h) { return {from_ros(h.stamp), h.frame_id}; }
std_msgs::Header header(const plain::Header& h) {
  std_msgs::Header out;
  out.stamp = to_ros(h.stamp);
  out.frame_id = h.frame_id;
  return out;
}
}  // namespace

plain::Image from_ros(const sensor_msgs::Image& m) {
  return {header(m.header), m.height, m.width, m.encoding, m.is_bigendian != 0, m.step, m.data};
}

plain::CameraInfo from_ros(const sensor_msgs::CameraInfo& m) {
  plain::CameraInfo out;
  out.header = header(m.header);
  out.height = m.height;
  out.width = m.width;
  std::copy(m.K.begin(), m.K.end(), out.K);
  return out;
}

plain::PointCloud2 from_ros(const sensor_msgs::PointCloud2& m) {
  plain::PointCloud2 out;
  out.header = header(m.header);
  out.height = m.height;
  out.width = m.width;
  for (const auto& f : m.fields) out.fields.push_back({f.name, f.offset, f.datatype, f.count});
  out.is_bigendian = m.is_bigendian != 0;
  out.point_step = m.point_step;
  out.row_step = m.row_step;
  out.data = m.data;
  return out;
}

plain::JointState from_ros(const sensor_msgs::JointState& m) {
  return {header(m.header), m.name, m.position, m.velocity};
}

plain::JointTrajectory from_ros(const trajectory_msgs::JointTrajectory& m) {
  plain::JointTrajectory out;
  out.header = header(m.header);
  out.joint_names = m.joint_names;
  for (const auto& p : m.points) out.points.push_back({p.positions, p.velocities, p.time_from_start.toSec()});
  return out;
}

plain::Diagnostics from_ros(const diagnostic_msgs::DiagnosticArray& m) {
  plain::Diagnostics out;
  out.header = header(m.header);
  if (m.status.empty()) return out;
  const auto& s = m.status.front();
  out.level = s.level;
  out.name = s.name;
  out.message = s.message;
  out.hardware_id = s.hardware_id;
  for (const auto& kv : s.values) out.values.emplace_back(kv.key, kv.value);
  return out;
}

plain::Transform from_ros(const geometry_msgs::Transform& m) {
  return {{m.translation.x, m.translation.y, m.translation.z},
          {m.rotation.x, m.rotation.y, m.rotation.z, m.rotation.w}};
}

sensor_msgs::Image to_ros(const plain::Image& m) {
  sensor_msgs::Image out;
  out.header = header(m.header);
  out.height = m.height;
  out.width = m.width;
  out.encoding = m.encoding;
  out.is_bigendian = m.is_bigendian ? 1 : 0;
  out.step = m.step;
  out.data = m.data;
  return out;
}

sensor_msgs::CameraInfo to_ros(const plain::CameraInfo& m) {
  sensor_msgs::CameraInfo out;
  out.header = header(m.header);
  out.height = m.height;
  out.width = m.width;
  out.distortion_model = "plumb_bob";
  out.D.assign(5, 0.0);
  std::copy(m.K, m.K + 9, out.K.begin());
  out.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  out.P = {m.K[0], 0.0, m.K[2], 0.0, 0.0, m.K[4], m.K[5], 0.0, 0.0, 0.0, 1.0, 0.0};
  return out;
}

sensor_msgs::JointState to_ros(const plain::JointState& m) {
  sensor_msgs::JointState out;
  out.header = header(m.header);
  out.name = m.name;
  out.position = m.position;
  out.velocity = m.velocity;
  return out;
}

trajectory_msgs::JointTrajectory to_ros(const plain::JointTrajectory& m) {
  trajectory_msgs::JointTrajectory out;
  out.header = header(m.header);
  out.joint_names = m.joint_names;
  for (const auto& p : m.points) {
    trajectory_msgs::JointTrajectoryPoint pt;
    pt.positions = p.positions;
    pt.velocities = p.velocities;
    pt.time_from_start = ros::Duration(p.time_from_start);
    out.points.push_back(pt);
  }
  return out;
}

diagnostic_msgs::DiagnosticArray to_ros(const plain::Diagnostics& m) {
  diagnostic_msgs::DiagnosticArray out;
  out.header = header(m.header);
  diagnostic_msgs::DiagnosticStatus s;
  s.level = m.level;
  s.name = m.name;
  s.message = m.message;
  s.hardware_id = m.hardware_id;
  for (const auto& [k, v] : m.values) {
    diagnostic_msgs::KeyValue kv;
    kv.key = k;
    kv.value = v;
    s.values.push_back(kv);
  }
  out.status = {s};
  return out;
}

geometry_msgs::Transform to_ros(const plain::Transform& m) {
  geometry_msgs::Transform out;
  out.translation.x = m.translation[0];
  out.translation.y = m.translation[1];
  out.translation.z = m.translation[2];
  out.rotation.x = m.rotation[0];
  out.rotation.y = m.rotation[1];
  out.rotation.z = m.rotation[2];
  out.rotation.w = m.rotation[3];
  return out;
}

}  // namespace veer::rosnode
