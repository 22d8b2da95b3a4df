#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_image.hpp"

namespace veer::perception {

/// How much of the monitored workspace one depth frame shows.
struct Blindness {
  long workspace_pixels{0};  ///< monitored pixels: their ray crosses the workspace box in the camera's range
  long unseen_pixels{0};     ///< of those: invalid, out of range, or a return nearer than the ray's entry

  /// unseen / workspace pixels; 1 when no pixel is monitored (nothing of the workspace can be seen).
  [[nodiscard]] double fraction() const {
    return workspace_pixels > 0 ? static_cast<double>(unseen_pixels) / static_cast<double>(workspace_pixels) : 1.0;
  }
};

/// Per pixel of one camera at one pose, the depth value at which its ray enters the workspace box
/// (crop box), so that a frame's blind part is one comparison per pixel: a pixel is unseen when its
/// return is missing, out of range, or nearer than that entry (something between the lens and the
/// workspace hides it). The entries are found with the frames' own arithmetic (depth_point), like
/// KnownPixelTable's crop intervals. Set-up code; measure() allocates nothing.
class WorkspaceView {
 public:
  explicit WorkspaceView(const Eigen::AlignedBox3d& crop_W) : crop_W_(crop_W) {}

  /// Tabulates the pixels of `camera` at X_WC for depth images of `image`'s size and scale (its
  /// depths are not read). Every pixel whose ray meets the box in range is monitored.
  void build(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC);
  /// After build() for the pose of `empty`, a frame of the empty cell: pixels whose return there is
  /// missing or nearer than the workspace are no longer monitored, since a missing return now is no
  /// change (nothing within range behind the workspace) and a static hide is the cell's design.
  void learn_empty(DepthImageView empty);

  /// True when the table was built for this camera, pose (bit-identical X_WC), size and depth scale.
  [[nodiscard]] bool matches(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC) const;

  /// The blind part of `image` (matches() must hold).
  [[nodiscard]] Blindness measure(DepthImageView image) const;
  /// measure() one pixel at a time: whether pixel i (row by row) with depth value d is unseen, and the number of
  /// monitored pixels (for a caller that reads the depth values anyway).
  [[nodiscard]] bool unseen(std::size_t i, int d) const {
    return static_cast<std::uint16_t>(d - entry_[i]) > seen_span_[i];
  }
  [[nodiscard]] long monitored() const { return monitored_; }

  /// Per pixel (row by row) the depth value where its ray enters the workspace; 0: not monitored.
  [[nodiscard]] const std::vector<std::uint16_t>& entry_units() const { return entry_; }

 private:
  Eigen::AlignedBox3d crop_W_;
  CameraModel camera_;
  Eigen::Matrix4d X_WC_{Eigen::Matrix4d::Zero()};
  double metres_per_unit_{0.0};
  int max_depth_units_{0};
  long monitored_{0};
  std::vector<std::uint16_t> entry_;
  std::vector<std::uint16_t> seen_span_;  // per pixel: max depth - entry (0xffff: not monitored, all seen)
};

}  // namespace veer::perception
