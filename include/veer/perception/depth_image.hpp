#pragma once

#include <cstdint>
#include <vector>

#include "veer/perception/depth_image_view.hpp"

namespace veer::perception {

/// A depth image: row-major depth values along the optical axis (z of the camera frame), as
/// integers of `metres_per_unit` (Kinect and PNG depth maps: millimetres). 0 means "no return".
struct DepthImage {
  int width{0};                       ///< pixels
  int height{0};                      ///< pixels
  std::vector<std::uint16_t> pixels;  ///< width * height values, row by row; 0 = invalid
  double metres_per_unit{0.001};      ///< scale of a pixel value, metres

  /// Depth value at column u, row v (no bounds check).
  [[nodiscard]] std::uint16_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }

  /// The image as the pipeline reads it (valid while the image lives and its pixels are not resized); implicit, so
  /// that a DepthImage is used wherever a view is taken.
  operator DepthImageView() const { return {width, height, pixels, metres_per_unit}; }
};

}  // namespace veer::perception
