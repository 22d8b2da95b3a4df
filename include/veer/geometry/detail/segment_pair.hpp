#pragma once

#include <Eigen/Core>

namespace veer::geometry::detail {

/// A closest pair of points of two segments.
struct SegmentPairClosest {
  Eigen::Vector3d p{Eigen::Vector3d::Zero()};  ///< point of the first segment
  Eigen::Vector3d q{Eigen::Vector3d::Zero()};  ///< point of the second segment, |q - p| minimal
};

/// Closest points of the segments [p0, p1] and [q0, q1] (either may be a single point). Parallel
/// segments have a line of closest pairs: one of them is returned. Finite input gives finite output.
[[nodiscard]] SegmentPairClosest closest_points_of_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                                            const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

}  // namespace veer::geometry::detail
