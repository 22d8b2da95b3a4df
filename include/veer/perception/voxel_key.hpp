#pragma once

#include <Eigen/Core>
#include <cmath>
#include <compare>
#include <cstdint>

namespace veer::perception {

/// Offset of voxel index 0 in a key: OctoMap's tree_max_val for its 16-level trees, so that a
/// VoxelKey equals octomap::OcTreeKey for the same resolution.
inline constexpr int kVoxelKeyOffset = 32768;

/// Integer index of a cubic voxel of a grid of some resolution r, identical to OctoMap's
/// OcTreeKey at depth 16: component k = floor(coordinate / r) + 32768. The voxel spans
/// [(k - 32768) r, (k - 32767) r) along each world axis.
struct VoxelKey {
  std::uint16_t x{0};
  std::uint16_t y{0};
  std::uint16_t z{0};

  friend constexpr auto operator<=>(const VoxelKey&, const VoxelKey&) = default;

  /// The key as one integer (x in bits 32-47, y in 16-31, z in 0-15); ordering by it is (x, y, z).
  [[nodiscard]] constexpr std::uint64_t packed() const {
    return (static_cast<std::uint64_t>(x) << 32) | (static_cast<std::uint64_t>(y) << 16) | z;
  }
  /// Inverse of packed().
  [[nodiscard]] static constexpr VoxelKey unpack(std::uint64_t p) {
    return {static_cast<std::uint16_t>(p >> 32), static_cast<std::uint16_t>(p >> 16), static_cast<std::uint16_t>(p)};
  }
};

/// Key of world point p_W in a grid of `inverse_resolution` = 1 / r (1/m), computed exactly as
/// octomap::OcTree::coordToKeyChecked does for a point3d (float coordinates widened to double).
/// Returns false, leaving `key` unspecified, when the point is outside the key range (|coordinate|
/// about 32768 r) or not a number.
[[nodiscard]] inline bool voxel_key(const Eigen::Vector3f& p_W, double inverse_resolution, VoxelKey& key) {
  int k[3];
  for (int i = 0; i < 3; ++i) {
    // floor(s) + 32768 is a key iff s is in [-32768, 32768) (false for NaN too); inside that range
    // truncation corrected by one below zero is floor, without a call into libm.
    const double s = inverse_resolution * static_cast<double>(p_W[i]);
    if (!(s >= -kVoxelKeyOffset && s < kVoxelKeyOffset)) return false;
    const int t = static_cast<int>(s);
    k[i] = (static_cast<double>(t) > s ? t - 1 : t) + kVoxelKeyOffset;
  }
  key = {static_cast<std::uint16_t>(k[0]), static_cast<std::uint16_t>(k[1]), static_cast<std::uint16_t>(k[2])};
  return true;
}

/// Centre (world frame, metres) of the voxel `key` of a grid of resolution `resolution` (m), as
/// octomap::OcTree::keyToCoord gives it.
[[nodiscard]] inline Eigen::Vector3d voxel_centre(const VoxelKey& key, double resolution) {
  return {(static_cast<int>(key.x) - kVoxelKeyOffset + 0.5) * resolution,
          (static_cast<int>(key.y) - kVoxelKeyOffset + 0.5) * resolution,
          (static_cast<int>(key.z) - kVoxelKeyOffset + 0.5) * resolution};
}

}  // namespace veer::perception
