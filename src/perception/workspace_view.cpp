#include "veer/perception/workspace_view.hpp"

#include "crop_interval.hpp"
#include "veer/perception/depth_projection.hpp"

namespace veer::perception {

bool WorkspaceView::matches(DepthImageView image, const CameraModel& c, const Eigen::Isometry3d& X_WC) const {
  return !entry_.empty() && entry_.size() == static_cast<std::size_t>(image.width) * image.height &&
         image.metres_per_unit == metres_per_unit_ && c.width == camera_.width && c.height == camera_.height &&
         c.fx == camera_.fx && c.fy == camera_.fy && c.cx == camera_.cx && c.cy == camera_.cy &&
         c.min_depth == camera_.min_depth && c.max_depth == camera_.max_depth && X_WC.matrix() == X_WC_;
}

void WorkspaceView::build(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC) {
  const double scale = image.metres_per_unit;
  camera_ = camera;
  X_WC_ = X_WC.matrix();
  metres_per_unit_ = scale;
  entry_.assign(static_cast<std::size_t>(image.width) * image.height, 0);
  seen_span_.assign(entry_.size(), 0xffff);
  monitored_ = 0;
  const detail::DepthUnitRange range = detail::depth_unit_range(scale, camera);
  max_depth_units_ = range.last;
  if (range.last < range.first) return;
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d t = X_WC.translation();
  std::size_t i = 0;
  for (int v = 0; v < image.height; ++v) {
    const Eigen::Vector3d row = R.col(1) * ((v - camera.cy) / camera.fy) + R.col(2);
    for (int u = 0; u < image.width; ++u, ++i) {
      const double a_u = (u - camera.cx) / camera.fx;
      auto point = [&](int d) { return depth_point(row, R.col(0), t, a_u, d * scale).cast<double>().eval(); };
      const detail::CropInterval in = detail::crop_interval(point, crop_W_, range);
      int entry = in.first <= in.last ? in.first : 0;
      if (!in.checked) {  // rounding broke monotony: the first depth inside, one by one
        entry = 0;
        for (int d = range.first; d <= range.last && entry == 0; ++d) {
          if (crop_W_.contains(point(d))) entry = d;
        }
      }
      entry_[i] = static_cast<std::uint16_t>(entry);
      if (entry != 0) {
        seen_span_[i] = static_cast<std::uint16_t>(range.last - entry);
        ++monitored_;
      }
    }
  }
}

void WorkspaceView::learn_empty(DepthImageView empty) {
  if (entry_.size() != static_cast<std::size_t>(empty.width) * empty.height) return;
  std::size_t i = 0;
  for (int v = 0; v < empty.height; ++v) {
    for (int u = 0; u < empty.width; ++u, ++i) {
      const int d = empty.at(u, v);
      if (entry_[i] != 0 && (d < entry_[i] || d > max_depth_units_)) {
        entry_[i] = 0;
        seen_span_[i] = 0xffff;
        --monitored_;
      }
    }
  }
}

Blindness WorkspaceView::measure(DepthImageView image) const {
  Blindness b;
  b.workspace_pixels = monitored_;
  const std::size_t width = static_cast<std::size_t>(image.width);
  const DepthUnits units = image.units();
  // Seen: entry <= depth <= max depth, one unsigned comparison (a missing return, 0, and returns below the
  // camera's range are below every entry, which is in range); a pixel not monitored has entry 0 and span 0xffff,
  // so every depth is seen there. Branch-free, so that the compiler vectorises it (16-bit rows).
  long unseen = 0;
  image.with_rows([&](auto row_of) {
    for (int v = 0; v < image.height; ++v) {
      const auto* pixel = row_of(v);
      const std::uint16_t* entry = entry_.data() + static_cast<std::size_t>(v) * width;
      const std::uint16_t* span = seen_span_.data() + static_cast<std::size_t>(v) * width;
      for (std::size_t u = 0; u < width; ++u) {
        unseen += static_cast<std::uint16_t>(units(pixel[u]) - entry[u]) > span[u] ? 1 : 0;
      }
    }
  });
  b.unseen_pixels = unseen;
  return b;
}

}  // namespace veer::perception
