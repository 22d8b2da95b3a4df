#pragma once

#include <Eigen/Geometry>
#include <algorithm>

#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_projection.hpp"

namespace veer::perception::detail {

/// Depth values (units of `scale` metres) in the camera's range [min_depth, max_depth], with the
/// frames' own test: [first, last], empty when first > last.
struct DepthUnitRange {
  int first{1};
  int last{0};
};

[[nodiscard]] inline DepthUnitRange depth_unit_range(double scale, const CameraModel& camera) {
  DepthUnitRange r;
  for (int d = 1; d <= 0xffff; ++d) {
    const double z = d * scale;
    if (z < camera.min_depth || z > camera.max_depth) continue;
    if (r.last < r.first) r.first = d;
    r.last = d;
  }
  return r;
}

// First depth in [first, last] where the monotone test `pred` (false, then true) holds; last + 1
// if none.
template <typename Pred>
int first_true(int first, int last, Pred&& pred) {
  int n = last - first + 1;
  while (n > 0) {
    const int half = n / 2;
    if (!pred(first + half)) {
      first += half + 1;
      n -= half + 1;
    } else {
      n = half;
    }
  }
  return first;
}

/// The depth values of one pixel ray whose point lies inside `crop_W`: [first, last] (empty when
/// first > last), and whether that interval was verified at its ends.
struct CropInterval {
  int first{1};
  int last{0};
  bool checked{false};
};

/// Each coordinate of the point depth_point(row, col0, t, a_u, d * scale) is a monotone function of
/// the depth value d (products and sums of a fixed ray with a growing depth, each rounded, are
/// monotone), so the depths in `range` inside the crop box form one interval, found by bisection
/// per coordinate and checked at its ends (checked = false: the bisection's answer did not hold).
template <typename Point>
CropInterval crop_interval(Point&& point, const Eigen::AlignedBox3d& crop_W, DepthUnitRange range) {
  const int dmin = range.first;
  const int dmax = range.last;
  auto inside = [&](int d) { return crop_W.contains(point(d)); };
  const Eigen::Vector3d lo = crop_W.min();
  const Eigen::Vector3d hi = crop_W.max();
  int first = dmin;
  int last = dmax;
  for (int k = 0; k < 3 && first <= last; ++k) {
    const bool rising = point(dmax)[k] >= point(dmin)[k];
    auto above_lo = [&](int d) { return point(d)[k] >= lo[k]; };
    auto below_hi = [&](int d) { return point(d)[k] <= hi[k]; };
    if (rising) {
      first = std::max(first, first_true(dmin, dmax, above_lo));
      last = std::min(last, first_true(dmin, dmax, [&](int d) { return !below_hi(d); }) - 1);
    } else {
      first = std::max(first, first_true(dmin, dmax, below_hi));
      last = std::min(last, first_true(dmin, dmax, [&](int d) { return !above_lo(d); }) - 1);
    }
  }
  const bool checked = first > last || (inside(first) && inside(last) && (first == dmin || !inside(first - 1)) &&
                                        (last == dmax || !inside(last + 1)));
  return {first, last, checked};
}

}  // namespace veer::perception::detail
