// ROS messages to veer's plain types and back (see messages.hpp).
#include "messages.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace veer::rosnode {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s.empty() ? "none" : s;
}

std::string size_text(std::size_t a, std::size_t b) { return std::to_string(a) + " instead of " + std::to_string(b); }

}  // namespace

std::string read_depth_image(const plain::Image& msg, perception::DepthImage& out) {
  const bool mm = msg.encoding == "16UC1" || msg.encoding == "mono16";
  const bool metres = msg.encoding == "32FC1";
  if (!mm && !metres) return "encoding '" + msg.encoding + "' is not a depth encoding (16UC1 in mm or 32FC1 in m)";
  if (msg.is_bigendian) return "big-endian image data is not supported";
  if (msg.width == 0 || msg.height == 0) return "image has zero size";
  const std::size_t bytes_per_pixel = mm ? 2 : 4;
  const std::size_t w = msg.width, h = msg.height;
  if (msg.step < w * bytes_per_pixel) {
    return "step " + std::to_string(msg.step) + " is smaller than width x " + std::to_string(bytes_per_pixel);
  }
  if (msg.data.size() != static_cast<std::size_t>(msg.step) * h) {
    return "data holds " + size_text(msg.data.size(), static_cast<std::size_t>(msg.step) * h) +
           " bytes (step x height)";
  }
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  out.metres_per_unit = 0.001;
  out.pixels.resize(w * h);
  for (std::size_t v = 0; v < h; ++v) {
    const std::uint8_t* row = msg.data.data() + v * msg.step;
    for (std::size_t u = 0; u < w; ++u) {
      std::uint16_t value = 0;
      if (mm) {
        std::memcpy(&value, row + 2 * u, 2);
      } else {
        float z = 0.0f;
        std::memcpy(&z, row + 4 * u, 4);
        if (std::isfinite(z) && z > 0.0f && z <= 65.535f) value = static_cast<std::uint16_t>(std::lround(z * 1000.0f));
      }
      out.pixels[v * w + u] = value;
    }
  }
  return "";
}

std::string read_camera_info(const plain::CameraInfo& msg, double min_depth_m, double max_depth_m,
                             perception::CameraModel& out) {
  if (msg.width == 0 || msg.height == 0) return "camera info has zero size";
  const double fx = msg.K[0], fy = msg.K[4], cx = msg.K[2], cy = msg.K[5];
  if (!(std::isfinite(fx) && std::isfinite(fy) && fx > 0.0 && fy > 0.0)) return "K has no positive focal lengths";
  if (!(std::isfinite(cx) && std::isfinite(cy))) return "K has a non-finite principal point";
  out.width = static_cast<int>(msg.width);
  out.height = static_cast<int>(msg.height);
  out.fx = fx;
  out.fy = fy;
  out.cx = cx;
  out.cy = cy;
  out.min_depth = min_depth_m;
  out.max_depth = max_depth_m;
  return "";
}

std::string read_point_cloud(const plain::PointCloud2& msg, perception::PointCloud& out) {
  if (msg.is_bigendian) return "big-endian point data is not supported";
  int offset[3] = {-1, -1, -1};
  bool is_double[3] = {false, false, false};
  const char* names[3] = {"x", "y", "z"};
  for (const auto& f : msg.fields) {
    for (int i = 0; i < 3; ++i) {
      if (f.name != names[i]) continue;
      if (f.datatype != 7 && f.datatype != 8) {
        return std::string("field '") + names[i] + "' is not FLOAT32 or FLOAT64";
      }
      offset[i] = static_cast<int>(f.offset);
      is_double[i] = f.datatype == 8;
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (offset[i] < 0) return std::string("no field '") + names[i] + "'";
    if (static_cast<std::size_t>(offset[i]) + (is_double[i] ? 8 : 4) > msg.point_step) {
      return std::string("field '") + names[i] + "' lies beyond point_step " + std::to_string(msg.point_step);
    }
  }
  const std::size_t w = msg.width, h = msg.height;
  if (msg.row_step < w * msg.point_step) return "row_step is smaller than width x point_step";
  if (msg.data.size() != static_cast<std::size_t>(msg.row_step) * h) {
    return "data holds " + size_text(msg.data.size(), static_cast<std::size_t>(msg.row_step) * h) +
           " bytes (row_step x height)";
  }
  out.width = static_cast<int>(w);
  out.height = static_cast<int>(h);
  out.points.resize(w * h);
  for (std::size_t r = 0; r < h; ++r) {
    for (std::size_t c = 0; c < w; ++c) {
      const std::uint8_t* p = msg.data.data() + r * msg.row_step + c * msg.point_step;
      Eigen::Vector3f xyz;
      for (int i = 0; i < 3; ++i) {
        if (is_double[i]) {
          double d = 0.0;
          std::memcpy(&d, p + offset[i], 8);
          xyz[i] = static_cast<float>(d);
        } else {
          std::memcpy(&xyz[i], p + offset[i], 4);
        }
      }
      out.points[r * w + c] = xyz;
    }
  }
  return "";
}

std::string read_joint_state(const plain::JointState& msg, const robot::KinematicChain& chain, Eigen::VectorXd& q,
                             Eigen::VectorXd& qdot) {
  if (msg.position.size() != msg.name.size()) {
    return "position has " + size_text(msg.position.size(), msg.name.size()) + " values (one per name)";
  }
  if (!msg.velocity.empty() && msg.velocity.size() != msg.name.size()) {
    return "velocity has " + size_text(msg.velocity.size(), msg.name.size()) + " values (one per name or none)";
  }
  const int dof = chain.dof();
  q.resize(dof);
  qdot.setZero(dof);
  for (int i = 0; i < dof; ++i) {
    const std::string& joint = chain.dof_joint(i).name;
    std::size_t k = 0;
    while (k < msg.name.size() && msg.name[k] != joint) ++k;
    if (k == msg.name.size()) {
      std::vector<std::string> unknown;
      for (const auto& n : msg.name) {
        if (chain.joint_index(n) < 0) unknown.push_back(n);
      }
      return "no position for chain joint '" + joint + "' (names unknown to the chain: " + join(unknown) + ")";
    }
    q[i] = msg.position[k];
    if (!msg.velocity.empty()) qdot[i] = msg.velocity[k];
    if (!std::isfinite(q[i])) return "position of joint '" + joint + "' is not finite";
    if (!std::isfinite(qdot[i])) return "velocity of joint '" + joint + "' is not finite";
  }
  return "";
}

std::string read_task(const plain::JointTrajectory& msg, const robot::KinematicChain& chain,
                      std::vector<Eigen::VectorXd>& waypoints) {
  if (msg.points.empty()) return "the trajectory has no points";
  const int dof = chain.dof();
  std::vector<int> column(static_cast<std::size_t>(dof), -1);
  for (std::size_t k = 0; k < msg.joint_names.size(); ++k) {
    const int joint = chain.joint_index(msg.joint_names[k]);
    const int d = joint < 0 ? -1 : chain.dof_of_joint(joint);
    if (d < 0) return "joint '" + msg.joint_names[k] + "' is not a moving joint of the chain";
    column[static_cast<std::size_t>(d)] = static_cast<int>(k);
  }
  for (int d = 0; d < dof; ++d) {
    if (column[static_cast<std::size_t>(d)] < 0) return "chain joint '" + chain.dof_joint(d).name + "' is missing";
  }
  waypoints.clear();
  for (std::size_t p = 0; p < msg.points.size(); ++p) {
    const auto& pos = msg.points[p].positions;
    if (pos.size() != msg.joint_names.size()) {
      return "points[" + std::to_string(p) + "] has " + size_text(pos.size(), msg.joint_names.size()) + " positions";
    }
    Eigen::VectorXd q(dof);
    for (int d = 0; d < dof; ++d) q[d] = pos[static_cast<std::size_t>(column[static_cast<std::size_t>(d)])];
    if (!q.allFinite()) return "points[" + std::to_string(p) + "] has a non-finite position";
    if (!chain.within_limits(std::span<const double>(q.data(), static_cast<std::size_t>(dof)))) {
      return "points[" + std::to_string(p) + "] is outside the joint limits";
    }
    waypoints.push_back(std::move(q));
  }
  return "";
}

std::string read_transform(const plain::Transform& msg, Eigen::Isometry3d& out) {
  const Eigen::Vector3d t(msg.translation[0], msg.translation[1], msg.translation[2]);
  const Eigen::Quaterniond r(msg.rotation[3], msg.rotation[0], msg.rotation[1], msg.rotation[2]);
  if (!t.allFinite() || !r.coeffs().allFinite()) return "transform is not finite";
  if (std::abs(r.norm() - 1.0) > 1e-6) {
    std::ostringstream s;
    s << "rotation quaternion has norm " << r.norm() << " (must be 1 within 1e-6)";
    return s.str();
  }
  out = Eigen::Isometry3d::Identity();
  out.linear() = r.normalized().toRotationMatrix();
  out.translation() = t;
  return "";
}

plain::Transform to_transform_msg(const Eigen::Isometry3d& X) {
  plain::Transform msg;
  for (int i = 0; i < 3; ++i) msg.translation[i] = X.translation()[i];
  const Eigen::Quaterniond r(X.linear());
  msg.rotation[0] = r.x();
  msg.rotation[1] = r.y();
  msg.rotation[2] = r.z();
  msg.rotation[3] = r.w();
  return msg;
}

plain::Image to_image_msg(const perception::DepthImage& image) {
  plain::Image msg;
  msg.width = static_cast<std::uint32_t>(image.width);
  msg.height = static_cast<std::uint32_t>(image.height);
  msg.encoding = "16UC1";
  msg.is_bigendian = 0;
  msg.step = msg.width * 2;
  msg.data.resize(image.pixels.size() * 2);
  std::memcpy(msg.data.data(), image.pixels.data(), msg.data.size());
  return msg;
}

plain::CameraInfo to_camera_info_msg(const perception::CameraModel& camera) {
  plain::CameraInfo msg;
  msg.width = static_cast<std::uint32_t>(camera.width);
  msg.height = static_cast<std::uint32_t>(camera.height);
  const double K[9] = {camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0};
  std::copy(K, K + 9, msg.K);
  return msg;
}

}  // namespace veer::rosnode
