#include "veer/perception/static_background.hpp"

#include <algorithm>
#include <bit>

namespace veer::perception {

StaticBackground::StaticBackground(const Eigen::AlignedBox3d& crop_W, double resolution_m, int dilation_voxels,
                                   double shape_padding_m)
    : crop_W_(crop_W),
      inverse_resolution_(1.0 / resolution_m),
      dilation_(dilation_voxels),
      shape_padding_m_(shape_padding_m) {}

void StaticBackground::add_shapes(std::span<const geometry::PlacedShape> shapes_W) {
  shape_list_.insert(shape_list_.end(), shapes_W.begin(), shapes_W.end());
  shapes_.assign(shape_list_, shape_padding_m_);  // the list may have moved
}

void StaticBackground::finish_learning() {
  std::sort(learned_.begin(), learned_.end());
  learned_.erase(std::unique(learned_.begin(), learned_.end()), learned_.end());
  bits_.clear();
  voxel_count_ = 0;
  if (learned_.empty()) return;
  const int d = dilation_;
  int lo[3] = {65535, 65535, 65535};
  int hi[3] = {0, 0, 0};
  for (std::uint64_t p : learned_) {
    const VoxelKey k = VoxelKey::unpack(p);
    const int c[3] = {k.x, k.y, k.z};
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], c[i]);
      hi[i] = std::max(hi[i], c[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::max(0, lo[i] - d);
    hi[i] = std::min(65535, hi[i] + d);
    dims_[i] = hi[i] - lo[i] + 1;
  }
  min_ = {static_cast<std::uint16_t>(lo[0]), static_cast<std::uint16_t>(lo[1]), static_cast<std::uint16_t>(lo[2])};
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  bits_.assign((cells + 63) / 64, 0);
  for (std::uint64_t p : learned_) {
    const VoxelKey k = VoxelKey::unpack(p);
    for (int dx = -d; dx <= d; ++dx) {
      for (int dy = -d; dy <= d; ++dy) {
        for (int dz = -d; dz <= d; ++dz) {
          const int x = k.x + dx - lo[0];
          const int y = k.y + dy - lo[1];
          const int z = k.z + dz - lo[2];
          if (x < 0 || y < 0 || z < 0 || x >= dims_[0] || y >= dims_[1] || z >= dims_[2]) continue;
          const std::size_t i = (static_cast<std::size_t>(x) * dims_[1] + y) * dims_[2] + z;
          bits_[i >> 6] |= std::uint64_t{1} << (i & 63);
        }
      }
    }
  }
  for (std::uint64_t w : bits_) voxel_count_ += std::popcount(w);
}

}  // namespace veer::perception
