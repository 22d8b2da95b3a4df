#pragma once

#include <cstdint>
#include <span>

namespace veer::perception {

/// A depth image's pixels without owning them (a camera driver's or a numpy array's buffer, or a DepthImage):
/// what the pipeline reads, so that a frame in someone else's memory is used in place. Same layout and meaning as
/// DepthImage; the pixels must stay valid and unchanged while a call uses the view.
struct DepthImageView {
  int width{0};                           ///< pixels
  int height{0};                          ///< pixels
  std::span<const std::uint16_t> pixels;  ///< width * height values, row by row; 0 = invalid
  double metres_per_unit{0.001};          ///< scale of a pixel value, metres

  /// Depth value at column u, row v (no bounds check).
  [[nodiscard]] std::uint16_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
};

}  // namespace veer::perception
