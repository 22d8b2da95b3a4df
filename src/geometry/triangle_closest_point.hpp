#pragma once

#include <Eigen/Core>
#include <array>

namespace veer::geometry::detail {

/// The point of a triangle nearest to a query point, and the vertex, edge or face it lies on.
struct TriangleClosestPoint {
  Eigen::Vector3d point{Eigen::Vector3d::Zero()};  ///< the nearest point
  int count{1};                                    ///< corners spanning its feature: 1 vertex, 2 edge, 3 face
  std::array<int, 3> corner{};                     ///< those corners, 0 = a, 1 = b, 2 = c
  std::array<double, 3> weight{1.0, 0.0, 0.0};     ///< barycentric weight of each, summing to 1
};

/// Nearest point of triangle (a, b, c) to p by its Voronoi regions (Ericson, Real-Time Collision
/// Detection, 2005, 5.1.5). The face case needs a non-degenerate triangle.
[[nodiscard]] TriangleClosestPoint closest_point_of_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace veer::geometry::detail
