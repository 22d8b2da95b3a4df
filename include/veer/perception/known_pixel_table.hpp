#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_image.hpp"

namespace veer::perception {

class StaticBackground;

/// What is known of one pixel of a camera at one pose, depth value by depth value.
struct KnownPixel {
  std::uint16_t inside_first;   ///< depths [inside_first, inside_last] are inside the crop box
  std::uint16_t inside_last;    ///<   (and in range; others in range are cropped)
  std::uint16_t static_first;   ///< depths [static_first, static_first + static_length] are
  std::uint16_t static_length;  ///<   static background ({0, 0}: none, depth 0 is invalid)
};

/// Per pixel of one camera at one pose, which depth values land inside the crop box and which run
/// of them is learned static background, so that frames from that camera and pose settle most
/// pixels by a table look-up (DepthProjection), with the verdicts of the full path: each interval
/// is found with the frames' own arithmetic (depth_point) and checked at its ends. Set-up code
/// (about 0.3 s at 512 x 424).
class KnownPixelTable {
 public:
  /// Tabulates the pixels of `camera` at X_WC for depth images of `image`'s size and scale: the
  /// crop interval of every pixel (inside `crop_W`), and around each pixel's depth in `image` (an
  /// empty-cell frame) the run of depths whose voxel (of 1 / `inverse_resolution` metres) is in
  /// `background`'s learned map. The map may only grow afterwards (a run stays valid).
  void build(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
             const Eigen::AlignedBox3d& crop_W, double inverse_resolution, const StaticBackground& background);

  /// True when the table was built for this camera, pose (bit-identical X_WC) and depth scale.
  [[nodiscard]] bool matches(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC) const;

  /// Per pixel (row by row) what is known; empty before build().
  [[nodiscard]] const std::vector<KnownPixel>& pixels() const { return pixels_; }
  /// Depth values in the camera's range are [min_depth_units(), max_depth_units()] (empty: min > max).
  [[nodiscard]] int min_depth_units() const { return min_depth_units_; }
  [[nodiscard]] int max_depth_units() const { return max_depth_units_; }

 private:
  CameraModel camera_;
  Eigen::Matrix4d X_WC_{Eigen::Matrix4d::Zero()};
  double metres_per_unit_{0.0};
  int min_depth_units_{1};
  int max_depth_units_{0};
  std::vector<KnownPixel> pixels_;
};

}  // namespace veer::perception
