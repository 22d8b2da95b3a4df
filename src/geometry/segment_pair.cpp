#include "veer/geometry/detail/segment_pair.hpp"

#include <algorithm>

namespace veer::geometry::detail {

SegmentPairClosest closest_points_of_segments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                              const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  // Minimise |p0 + s e - q0 - t f|^2 over s, t in [0, 1]: the unconstrained s for the lines, clamped,
  // then the best t for that s, clamped, then s again for a clamped t (the minimum of a convex
  // quadratic on a square lies on the edge the clamping reached).
  const Eigen::Vector3d e = p1 - p0;
  const Eigen::Vector3d f = q1 - q0;
  const Eigen::Vector3d r = p0 - q0;
  const double ee = e.squaredNorm();
  const double ff = f.squaredNorm();
  const double ef = e.dot(f);
  const double er = e.dot(r);
  const double fr = f.dot(r);
  auto unit = [](double x) { return std::clamp(x, 0.0, 1.0); };
  double s = 0.0;
  double t = 0.0;
  if (ee > 0.0 && ff > 0.0) {
    const double det = ee * ff - ef * ef;  // >= 0; 0 for parallel segments (any s is a line minimum)
    s = det > 1e-12 * ee * ff ? unit((ef * fr - er * ff) / det) : 0.0;
    t = (ef * s + fr) / ff;
    if (t < 0.0 || t > 1.0) {
      t = unit(t);
      s = unit((ef * t - er) / ee);
    }
  } else if (ee > 0.0) {
    s = unit(-er / ee);
  } else if (ff > 0.0) {
    t = unit(fr / ff);
  }
  return {p0 + s * e, q0 + t * f};
}

}  // namespace veer::geometry::detail
