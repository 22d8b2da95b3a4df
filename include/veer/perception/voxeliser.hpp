#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

namespace detail {
class VoxelHashSet;
}

/// Point keys to occupied voxels: the unique keys, in the order of their first hit. On a bitmap
/// over the keys of the crop box when that box is small enough (up to 2^26 cells, 8 MB), with a
/// hash set otherwise or for a key outside the box; both give the same voxels in the same order.
/// A reusable workspace: allocation-free once grown to the largest frame. Not thread-safe.
class Voxeliser {
 public:
  /// For keys of points inside `crop_W` (world frame) in a grid of `resolution_m` metres; the
  /// values must be valid (see PipelineParams::validate).
  Voxeliser(const Eigen::AlignedBox3d& crop_W, double resolution_m);
  ~Voxeliser();
  Voxeliser(Voxeliser&&) noexcept;
  Voxeliser& operator=(Voxeliser&&) noexcept;

  /// Replaces `voxels` with the unique keys of `point_keys`, in order of first occurrence.
  void run(std::span<const VoxelKey> point_keys, std::vector<VoxelKey>& voxels);

  /// True when run() uses the crop box's bitmap (for keys inside the box).
  [[nodiscard]] bool uses_bitmap() const { return !seen_.empty(); }

 private:
  // On the bitmap; false (voxels empty, bitmap clear) when a key lies outside the box.
  bool run_bitmap(std::span<const VoxelKey> point_keys, std::vector<VoxelKey>& voxels);
  void run_hashed(std::span<const VoxelKey> point_keys, std::vector<VoxelKey>& voxels);

  // Keys of the crop box's voxels start at key_min_ and span key_dims_; seen_ is a bitmap over
  // them (all clear between frames), empty when the box is too large.
  int key_min_[3]{0, 0, 0};
  std::size_t key_dims_[3]{0, 0, 0};
  std::vector<std::uint64_t> seen_;
  std::unique_ptr<detail::VoxelHashSet> index_;
};

}  // namespace veer::perception
