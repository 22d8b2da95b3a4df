#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_image.hpp"
#include "veer/perception/known_pixel_table.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/perception/point_cloud.hpp"

namespace veer::perception {

/// World point of depth z (metres) on the pixel ray `row` + `col0` a_u (see DepthProjection): one
/// function, so that frames and the known-pixel table use bit-identical arithmetic.
[[nodiscard]] inline Eigen::Vector3f depth_point(const Eigen::Vector3d& row, const Eigen::Vector3d& col0,
                                                 const Eigen::Vector3d& t, double a_u, double z) {
  return (z * (row + col0 * a_u) + t).cast<float>();
}

/// True when `image` can be projected with `camera` from pose X_WC: its size is the camera's (and
/// positive), it holds its pixels (DepthImageView::complete), its depth scale is positive and finite, the pose
/// is finite.
[[nodiscard]] bool projectable(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC);

/// Set-up code's form of projectable(): throws veer::InputError naming `where` when `camera` is
/// invalid (CameraModel::validate), `image` is not of its size or the depth scale is not positive.
void require_projectable(DepthImageView image, const CameraModel& camera, const std::string& where);

/// Depth image to world points: p_W = X_WC back_project(u, v, z) for every valid pixel in the
/// camera's depth range, row by row. Holds its per-column table (allocation-free once grown to
/// the widest image). Not thread-safe.
class DepthProjection {
 public:
  /// Calls visit(p_W) (Eigen::Vector3f, world frame) for every pixel of `image` (projectable()
  /// with `camera` and X_WC) with a depth in the camera's range, and counts into `counts`: points_in, invalid
  /// (depth value 0: a 16-bit 0, a float NaN, Inf or <= 0; see DepthUnits), out_of_range, valid. 16-bit and
  /// float pixels of the same depth values give the same points and counts. With `known` built for this camera, pose
  /// and scale (see KnownPixelTable::matches), pixels it settles are counted there (static_removed, cropped,
  /// out_of_range) and not visited; the others are visited exactly as without the table.
  template <typename Visit>
  void for_each_point(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                      const KnownPixelTable* known, FrameCounts& counts, Visit&& visit) {
    for_each_point(image, camera, X_WC, known, counts, visit, [](std::size_t, int) {});
  }
  /// As above, also calling each_depth(i, d) with every pixel's index (row by row) and depth value, before its
  /// verdict: for a float frame, what else needs the depth values gets them without a second conversion.
  template <typename Visit, typename EachDepth>
  void for_each_point(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                      const KnownPixelTable* known, FrameCounts& counts, Visit&& visit, EachDepth&& each_depth);

 private:
  std::vector<double> column_rays_;
};

/// Point cloud in sensor frame S to world points: calls visit(p_W) (Eigen::Vector3f) with X_WS p_S
/// for every finite, non-zero point whose range |p_S| lies in [min_range_m, max_range_m], in order,
/// and counts into `counts`: points_in, invalid (NaN, Inf or the origin), out_of_range, valid.
template <typename Visit>
void for_each_cloud_point(const PointCloud& cloud, const Eigen::Isometry3d& X_WS, double min_range_m,
                          double max_range_m, FrameCounts& counts, Visit&& visit) {
  const double min_sq = min_range_m * min_range_m;
  const double max_sq = max_range_m * max_range_m;
  counts.points_in += static_cast<long>(cloud.points.size());
  for (const Eigen::Vector3f& p_S : cloud.points) {
    const Eigen::Vector3d p = p_S.cast<double>();
    const double r_sq = p.squaredNorm();
    if (!p.allFinite() || r_sq == 0.0) {
      ++counts.invalid;
      continue;
    }
    if (r_sq < min_sq || r_sq > max_sq) {
      ++counts.out_of_range;
      continue;
    }
    visit((X_WS * p).cast<float>().eval());
  }
  counts.valid = counts.points_in - counts.invalid - counts.out_of_range;
}

template <typename Visit, typename EachDepth>
void DepthProjection::for_each_point(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                                     const KnownPixelTable* known, FrameCounts& counts, Visit&& visit,
                                     EachDepth&& each_depth) {
  // p_W = R (z a_u, z b_v, z) + t = z (R.col(1) b_v + R.col(2) + R.col(0) a_u) + t: per row the
  // first two terms are constant, per pixel one multiply-add gives the world ray. a_u comes from a
  // per-column table (the same values as dividing per pixel, without the division).
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d t = X_WC.translation();
  const double scale = image.metres_per_unit;
  column_rays_.resize(static_cast<std::size_t>(image.width));
  for (int u = 0; u < image.width; ++u) column_rays_[u] = (u - camera.cx) / camera.fx;
  // At the pose the table was built for, most pixels are settled by their depth value alone,
  // without any arithmetic: out of range, cropped, or known background.
  const bool use_known = known != nullptr && known->matches(image, camera, X_WC);
  const KnownPixel* known_pixel = use_known ? known->pixels().data() : nullptr;
  const int dmin = use_known ? known->min_depth_units() : 1;
  const int dmax = use_known ? known->max_depth_units() : 0;
  const DepthUnits units = image.units();
  counts.points_in += static_cast<long>(image.width) * image.height;
  // One loop for 16-bit and float pixels (a float is rounded to its depth value as it is read).
  image.with_rows([&](auto row_of) {
    std::size_t i = 0;
    for (int v = 0; v < image.height; ++v) {
      const Eigen::Vector3d row = R.col(1) * ((v - camera.cy) / camera.fy) + R.col(2);
      const auto* pixel = row_of(v);
      for (int u = 0; u < image.width; ++u, ++i) {
        const int d = units(pixel[u]);
        each_depth(i, d);
        if (d == 0) {
          ++counts.invalid;
          continue;
        }
        if (use_known) {
          // The static run lies inside the crop interval, which lies in range: the most common
          // verdict first, one unsigned comparison per interval (an empty crop interval {1, 0} has
          // span 0, so no depth is inside).
          const KnownPixel& k = known_pixel[i];
          if (static_cast<unsigned>(d - k.static_first) <= k.static_length) {
            ++counts.static_removed;
            continue;
          }
          if (static_cast<unsigned>(d - k.inside_first) >= static_cast<unsigned>(k.inside_last - k.inside_first + 1)) {
            if (d < dmin || d > dmax) {
              ++counts.out_of_range;
            } else {
              ++counts.cropped;
            }
            continue;
          }
        }
        const double z = d * scale;
        if (z < camera.min_depth || z > camera.max_depth) {
          ++counts.out_of_range;
          continue;
        }
        visit(depth_point(row, R.col(0), t, column_rays_[u], z));
      }
    }
  });
  counts.valid = counts.points_in - counts.invalid - counts.out_of_range;
}

}  // namespace veer::perception
