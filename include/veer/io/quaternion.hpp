#pragma once

#include <Eigen/Geometry>
#include <optional>

namespace veer::io {

/// A quaternion given in a file or on the command line may be off unit length by this much (rounding of
/// printed values); farther is a mistake (docs/conventions.md).
inline constexpr double kQuaternionNormTolerance = 1e-6;

/// The rotation of `xyzw` ([x, y, z, w], ROS order), normalised; nothing when its norm is not within
/// kQuaternionNormTolerance of 1 (or not finite).
[[nodiscard]] std::optional<Eigen::Quaterniond> unit_quaternion_xyzw(const Eigen::Vector4d& xyzw);

}  // namespace veer::io
