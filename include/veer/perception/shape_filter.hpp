#pragma once

#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "veer/geometry/point_containment.hpp"
#include "veer/geometry/shape.hpp"

namespace veer::perception {

/// Points inside a set of shapes inflated by a padding: the self filter (the robot's link shapes
/// at the current joint state, set every frame) and the known static shapes of StaticBackground.
/// A point is inside when it lies within the padding of a solid shape (geometry::contains_point),
/// tested after one bounding-ball rejection per shape. Does not own the shapes: they must outlive
/// the next assign(). Allocation-free once grown to the largest shape count.
class ShapeFilter {
 public:
  /// Filters by `shapes_W` (world frame) inflated by `padding_m` (metres, >= 0) from now on.
  void assign(std::span<const geometry::PlacedShape> shapes_W, double padding_m);

  /// True when p_W (world frame) lies inside some padded shape.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p_W) const {
    for (const PreparedShape& s : shapes_) {
      if ((p_W - s.centre_W).squaredNorm() <= s.reject_radius_sq &&
          geometry::distance_to_shape(*s.shape, s.X_SW * p_W) <= padding_m_) {
        return true;
      }
    }
    return false;
  }

  /// Number of shapes.
  [[nodiscard]] std::size_t size() const { return shapes_.size(); }

 private:
  struct PreparedShape {
    const geometry::Shape* shape;
    Eigen::Isometry3d X_SW;
    Eigen::Vector3d centre_W;
    double reject_radius_sq;  // (bounding radius + padding)^2 about the shape's origin
  };
  std::vector<PreparedShape> shapes_;
  double padding_m_{0.0};
};

}  // namespace veer::perception
