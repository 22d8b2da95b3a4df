#include "veer/perception/shape_filter.hpp"

namespace veer::perception {

void ShapeFilter::assign(std::span<const geometry::PlacedShape> shapes_W, double padding_m) {
  shapes_.clear();
  padding_m_ = padding_m;
  for (const geometry::PlacedShape& s : shapes_W) {
    const double r = geometry::bounding_radius(s.shape) + padding_m;
    shapes_.push_back({&s.shape, s.X_WS.inverse(Eigen::Isometry), s.X_WS.translation(), r * r});
  }
}

}  // namespace veer::perception
