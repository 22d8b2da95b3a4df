#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace veer::perception {

/// The integer depth value the pipeline works in, of a depth read as such (a 16-bit frame) or in metres (a float
/// frame, `units_per_metre` = 1 / metres_per_unit): metres are rounded to nearest (half away from zero, as
/// sim::to_millimetres), 0 = invalid for NaN, Inf and depths <= 0, valid depths saturating at 1 and 65535 (both
/// outside any camera's range). So a float frame gives the pipeline exactly the values of its 16-bit form.
struct DepthUnits {
  double units_per_metre{1000.0};

  [[nodiscard]] int operator()(std::uint16_t units) const { return units; }
  [[nodiscard]] int operator()(float metres) const {
    // Selects, no branches, so that loops over pixels vectorise. Truncating units + 0.5 rounds half away from
    // zero exactly below 65535.5 (the sum is exact there, or rounds within its binade), without std::round.
    const double units = units_per_metre * static_cast<double>(metres);
    const bool valid = units > 0.0 && metres != std::numeric_limits<float>::infinity();  // NaN compares false
    const double capped = valid ? std::min(units + 0.5, 65535.0) : 0.0;
    const int rounded = static_cast<int>(capped);
    return valid ? std::max(rounded, 1) : 0;
  }
};

/// A depth image's pixels without owning them (a camera driver's or a numpy array's buffer, or a DepthImage):
/// what the pipeline reads, so that a frame in someone else's memory is used in place. The pixels are either
/// 16-bit values of `metres_per_unit` (`pixels`, as DepthImage) or float metres (`metres`, e.g. a simulator's or
/// a ROS 32FC1 frame), which the pipeline reads pixel by pixel as DepthUnits values of `metres_per_unit`, without
/// a converted copy. Rows may be padded (`row_stride`). The pixels must stay valid and unchanged while a call
/// uses the view.
struct DepthImageView {
  DepthImageView() = default;
  /// A view of 16-bit values of `metres_per_unit`.
  DepthImageView(int width_px, int height_px, std::span<const std::uint16_t> values, double scale_m = 0.001,
                 std::size_t stride = 0)
      : width(width_px), height(height_px), pixels(values), metres_per_unit(scale_m), row_stride(stride) {}
  /// A view of float metres, rounded to `metres_per_unit` as they are read.
  [[nodiscard]] static DepthImageView of_metres(int width, int height, std::span<const float> metres,
                                                std::size_t row_stride = 0, double metres_per_unit = 0.001) {
    DepthImageView view(width, height, {}, metres_per_unit, row_stride);
    view.metres = metres;
    return view;
  }

  int width{0};                           ///< pixels
  int height{0};                          ///< pixels
  std::span<const std::uint16_t> pixels;  ///< a 16-bit frame: values row by row; 0 = invalid (empty: a float frame)
  double metres_per_unit{0.001};          ///< scale of a depth value, metres (a float frame is rounded to it)
  std::span<const float> metres;          ///< a float frame instead: metres row by row; NaN, Inf, <= 0 = invalid
  std::size_t row_stride{0};              ///< values from one row's start to the next's; 0: `width` (rows packed)

  [[nodiscard]] bool is_metres() const { return !metres.empty(); }
  /// Values from one row's start to the next's.
  [[nodiscard]] std::size_t stride() const { return row_stride != 0 ? row_stride : static_cast<std::size_t>(width); }
  /// True when the view holds one kind of pixels and they cover every row: (height - 1) stride + width values,
  /// exactly width * height for packed rows; a stride is at least the width.
  [[nodiscard]] bool complete() const {
    if (width <= 0 || height <= 0 || stride() < static_cast<std::size_t>(width)) return false;
    const std::size_t need = (static_cast<std::size_t>(height) - 1) * stride() + static_cast<std::size_t>(width);
    return is_metres() ? pixels.empty() && metres.size() >= need && (row_stride != 0 || metres.size() == need)
                       : pixels.size() >= need && (row_stride != 0 || pixels.size() == need);
  }
  /// The depth-value converter of this frame (DepthUnits of its scale).
  [[nodiscard]] DepthUnits units() const { return {1.0 / metres_per_unit}; }

  /// Calls rows_of(row) with `row(v)` the first value of row v, a `const std::uint16_t*` or a `const float*`
  /// (read each value through units()): one loop body for both kinds of pixels.
  template <typename F>
  decltype(auto) with_rows(F&& rows_of) const {
    const std::size_t s = stride();
    if (is_metres())
      return rows_of([data = metres.data(), s](int v) { return data + static_cast<std::size_t>(v) * s; });
    return rows_of([data = pixels.data(), s](int v) { return data + static_cast<std::size_t>(v) * s; });
  }

  /// Depth value at column u, row v (no bounds check).
  [[nodiscard]] std::uint16_t at(int u, int v) const {
    const std::size_t i = static_cast<std::size_t>(v) * stride() + static_cast<std::size_t>(u);
    return static_cast<std::uint16_t>(is_metres() ? units()(metres[i]) : pixels[i]);
  }
};

}  // namespace veer::perception
