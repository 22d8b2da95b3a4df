// ROS messages as plain structs. ROS 1's generated message headers do not compile as C++20 (they use
// std::allocator<void>::rebind, removed in C++20) and veer's headers need C++20, so the translation units that
// include ROS headers are compiled as C++17 and only copy fields into these structs (ros_convert.hpp); the node's
// logic works on them in C++20. Field names and meanings are those of the ROS messages.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace veer::rosnode::plain {

/// ros::Time.
struct Time {
  std::uint32_t sec{0};
  std::uint32_t nsec{0};
  [[nodiscard]] double seconds() const { return static_cast<double>(sec) + 1e-9 * static_cast<double>(nsec); }
  [[nodiscard]] bool is_zero() const { return sec == 0 && nsec == 0; }
  [[nodiscard]] static Time from_seconds(double s) {
    const auto whole = static_cast<std::uint32_t>(s);
    auto ns = static_cast<std::uint32_t>((s - whole) * 1e9 + 0.5);
    return ns >= 1000000000u ? Time{whole + 1, ns - 1000000000u} : Time{whole, ns};
  }
  friend bool operator==(const Time& a, const Time& b) { return a.sec == b.sec && a.nsec == b.nsec; }
  friend bool operator<(const Time& a, const Time& b) { return a.sec < b.sec || (a.sec == b.sec && a.nsec < b.nsec); }
};

/// std_msgs/Header.
struct Header {
  Time stamp;
  std::string frame_id;
};

/// sensor_msgs/Image.
struct Image {
  Header header;
  std::uint32_t height{0};
  std::uint32_t width{0};
  std::string encoding;
  bool is_bigendian{false};
  std::uint32_t step{0};
  std::vector<std::uint8_t> data;
};

/// sensor_msgs/CameraInfo (the intrinsics veer uses).
struct CameraInfo {
  Header header;
  std::uint32_t height{0};
  std::uint32_t width{0};
  double K[9]{};  ///< row-major 3 x 3
};

/// sensor_msgs/PointField.
struct PointField {
  std::string name;
  std::uint32_t offset{0};
  std::uint8_t datatype{0};  ///< 7 = FLOAT32, 8 = FLOAT64
  std::uint32_t count{1};
};

/// sensor_msgs/PointCloud2.
struct PointCloud2 {
  Header header;
  std::uint32_t height{0};
  std::uint32_t width{0};
  std::vector<PointField> fields;
  bool is_bigendian{false};
  std::uint32_t point_step{0};
  std::uint32_t row_step{0};
  std::vector<std::uint8_t> data;
};

/// sensor_msgs/JointState.
struct JointState {
  Header header;
  std::vector<std::string> name;
  std::vector<double> position;
  std::vector<double> velocity;
};

/// trajectory_msgs/JointTrajectoryPoint.
struct TrajectoryPoint {
  std::vector<double> positions;
  std::vector<double> velocities;
  double time_from_start{0.0};  ///< s
};

/// trajectory_msgs/JointTrajectory.
struct JointTrajectory {
  Header header;
  std::vector<std::string> joint_names;
  std::vector<TrajectoryPoint> points;
};

/// diagnostic_msgs/DiagnosticArray with one DiagnosticStatus.
struct Diagnostics {
  Header header;
  std::uint8_t level{0};  ///< 0 OK, 1 WARN, 2 ERROR
  std::string name;
  std::string message;
  std::string hardware_id;
  std::vector<std::pair<std::string, std::string>> values;

  /// The value of `key`, or "".
  [[nodiscard]] std::string value(const std::string& key) const {
    for (const auto& [k, v] : values) {
      if (k == key) return v;
    }
    return "";
  }
};

/// geometry_msgs/Transform.
struct Transform {
  double translation[3]{};
  double rotation[4]{0.0, 0.0, 0.0, 1.0};  ///< x, y, z, w
};

}  // namespace veer::rosnode::plain
