#include "veer/perception/known_pixel_table.hpp"

#include "crop_interval.hpp"
#include "veer/perception/depth_projection.hpp"
#include "veer/perception/static_background.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {
namespace {

using detail::crop_interval;

// Longest run of static depths tabulated per pixel (bounds the set-up time on a flat wall).
constexpr int kMaxRun = 2048;

}  // namespace

bool KnownPixelTable::matches(DepthImageView image, const CameraModel& c, const Eigen::Isometry3d& X_WC) const {
  return !pixels_.empty() && image.metres_per_unit == metres_per_unit_ && c.width == camera_.width &&
         c.height == camera_.height && c.fx == camera_.fx && c.fy == camera_.fy && c.cx == camera_.cx &&
         c.cy == camera_.cy && c.min_depth == camera_.min_depth && c.max_depth == camera_.max_depth &&
         X_WC.matrix() == X_WC_;
}

void KnownPixelTable::build(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                            const Eigen::AlignedBox3d& crop_W, double inverse_resolution,
                            const StaticBackground& background) {
  const double scale = image.metres_per_unit;
  camera_ = camera;
  X_WC_ = X_WC.matrix();
  metres_per_unit_ = scale;
  pixels_.assign(static_cast<std::size_t>(image.width) * image.height, KnownPixel{1, 0, 0, 0});
  // Depth values in range, with the frames' own test.
  const detail::DepthUnitRange range = detail::depth_unit_range(scale, camera);
  min_depth_units_ = range.first;
  max_depth_units_ = range.last;
  const int dmin = range.first;
  const int dmax = range.last;
  if (dmax < dmin) return;
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d t = X_WC.translation();
  std::size_t i = 0;
  for (int v = 0; v < image.height; ++v) {
    const Eigen::Vector3d row = R.col(1) * ((v - camera.cy) / camera.fy) + R.col(2);
    for (int u = 0; u < image.width; ++u, ++i) {
      const double a_u = (u - camera.cx) / camera.fx;
      auto point = [&](int d) { return depth_point(row, R.col(0), t, a_u, d * scale).cast<double>().eval(); };
      // Inside the crop box: one interval of depths, checked at its ends.
      const detail::CropInterval in = crop_interval(point, crop_W, range);
      const int first = in.first;
      const int last = in.last;
      KnownPixel& known = pixels_[i];
      if (!in.checked) {
        known.inside_first = static_cast<std::uint16_t>(dmin);  // unknown: every depth takes the full path
        known.inside_last = static_cast<std::uint16_t>(dmax);
        continue;
      }
      if (first > last) continue;  // the ray misses the crop box: {1, 0}, every depth is cropped
      known.inside_first = static_cast<std::uint16_t>(first);
      known.inside_last = static_cast<std::uint16_t>(last);
      // Static: the run of depth values around the empty cell's depth that all land in a learned
      // static voxel, each value checked with the frames' arithmetic.
      auto is_static = [&](int d) {
        if (d < first || d > last) return false;
        const Eigen::Vector3f p_W = depth_point(row, R.col(0), t, a_u, d * scale);
        VoxelKey key;
        return voxel_key(p_W, inverse_resolution, key) && background.contains_voxel(key);
      };
      const int d0 = image.at(u, v);
      if (!is_static(d0)) continue;
      int s_lo = d0;
      int s_hi = d0;
      while (s_hi - s_lo < kMaxRun && is_static(s_lo - 1)) --s_lo;
      while (s_hi - s_lo < kMaxRun && is_static(s_hi + 1)) ++s_hi;
      known.static_first = static_cast<std::uint16_t>(s_lo);
      known.static_length = static_cast<std::uint16_t>(s_hi - s_lo);
    }
  }
}

}  // namespace veer::perception
