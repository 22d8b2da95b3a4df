#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "veer/geometry/shape.hpp"
#include "veer/perception/shape_filter.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// The static scene a frame's points are compared with: voxels learned from frames of the empty
/// cell (grown by a dilation, for depth noise) and known static shapes (inflated by a padding).
/// Learning and adding shapes are set-up code; the per-point tests are allocation-free.
class StaticBackground {
 public:
  /// An empty background whose learned voxels are cells of `resolution_m` inside `crop_W` (world
  /// frame), grown by `dilation_voxels` (>= 0) in every direction, and whose shapes are inflated
  /// by `shape_padding_m` (>= 0). The values must be valid (see PipelineParams::validate).
  StaticBackground(const Eigen::AlignedBox3d& crop_W, double resolution_m, int dilation_voxels, double shape_padding_m);

  /// Adds fixed shapes (world frame; copied), e.g. table and walls.
  void add_shapes(std::span<const geometry::PlacedShape> shapes_W);

  /// Records the voxel of p_W (world frame) as background when p_W lies inside the crop box; takes
  /// effect at the next finish_learning().
  void learn(const Eigen::Vector3f& p_W) {
    VoxelKey k;
    if (crop_W_.contains(p_W.cast<double>()) && voxel_key(p_W, inverse_resolution_, k)) learned_.push_back(k.packed());
  }
  /// Rebuilds the map of learned voxels (with their dilation) from everything learned so far.
  void finish_learning();

  /// True when voxel `key` is a learned background voxel (after dilation).
  [[nodiscard]] bool contains_voxel(const VoxelKey& key) const {
    if (bits_.empty()) return false;
    const int x = key.x - min_.x;
    const int y = key.y - min_.y;
    const int z = key.z - min_.z;
    if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) return false;
    const std::size_t i = (static_cast<std::size_t>(x) * dims_[1] + y) * dims_[2] + z;
    return (bits_[i >> 6] >> (i & 63)) & 1u;
  }
  /// True when p_W (world frame), whose voxel is `key`, is background: its voxel is learned or it
  /// lies inside a padded static shape.
  [[nodiscard]] bool contains(const VoxelKey& key, const Eigen::Vector3d& p_W) const {
    return contains_voxel(key) || shapes_.contains(p_W);
  }

  /// Number of learned background voxels (after dilation).
  [[nodiscard]] long voxel_count() const { return voxel_count_; }

 private:
  Eigen::AlignedBox3d crop_W_;
  double inverse_resolution_;
  int dilation_;
  double shape_padding_m_;
  std::vector<geometry::PlacedShape> shape_list_;
  ShapeFilter shapes_;                  // over shape_list_
  std::vector<std::uint64_t> learned_;  // packed keys; unique and sorted after finish_learning()
  VoxelKey min_{};
  int dims_[3]{0, 0, 0};
  std::vector<std::uint64_t> bits_;  // dense bitmap over [min_, min_ + dims_)
  long voxel_count_{0};
};

}  // namespace veer::perception
