#include "veer/perception/voxel_clustering.hpp"

#include <algorithm>
#include <cstddef>

#include "voxel_hash_set.hpp"

namespace veer::perception {

VoxelClustering::VoxelClustering() : index_(std::make_unique<detail::VoxelHashSet>()) {}
VoxelClustering::~VoxelClustering() = default;
VoxelClustering::VoxelClustering(VoxelClustering&&) noexcept = default;
VoxelClustering& VoxelClustering::operator=(VoxelClustering&&) noexcept = default;

void VoxelClustering::run(std::span<const VoxelKey> voxels) {
  visited_.assign(voxels.size(), 0);
  order_.clear();
  offsets_.assign(1, 0);
  if (voxels.empty()) return;
  // Columns along z on a dense (x, y) grid over the bounding box (padded by one cell, so that no
  // neighbour needs a bounds check) when that grid is small next to the voxel count (a depth
  // camera sees surfaces: columns are short, stray voxels far away cost one cell each); a hash set
  // otherwise.
  int lo[3] = {0xffff, 0xffff, 0xffff};
  int hi[3] = {0, 0, 0};
  for (const VoxelKey& k : voxels) {
    const int c[3] = {k.x, k.y, k.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], c[a]);
      hi[a] = std::max(hi[a], c[a]);
    }
  }
  const std::size_t nx = static_cast<std::size_t>(hi[0] - lo[0] + 3);
  const std::size_t ny = static_cast<std::size_t>(hi[1] - lo[1] + 3);
  if (nx * ny <= std::max<std::size_t>(std::size_t{1} << 20, 32 * voxels.size())) {
    run_columns(voxels, lo[0], lo[1], nx * ny, ny);
  } else {
    run_hashed(voxels);
  }
}

void VoxelClustering::run_columns(std::span<const VoxelKey> voxels, int x0, int y0, std::size_t cells, std::size_t ny) {
  auto cell = [&](const VoxelKey& k) {
    return static_cast<std::size_t>(k.x - x0 + 1) * ny + static_cast<std::size_t>(k.y - y0 + 1);
  };
  // Counting sort by z, then (stable) by column: column c's start is kept in column_start_[c + 1]
  // and the scatter advances it to its end, the next column's start, so afterwards column c holds
  // column_voxels_[column_start_[c] .. column_start_[c + 1]), ordered by z.
  int z0 = 0xffff;
  int z1 = 0;
  for (const VoxelKey& k : voxels) {
    z0 = std::min<int>(z0, k.z);
    z1 = std::max<int>(z1, k.z);
  }
  z_start_.assign(static_cast<std::size_t>(z1 - z0 + 2), 0);
  by_z_.resize(voxels.size());
  for (const VoxelKey& k : voxels) ++z_start_[k.z - z0 + 1];
  for (std::size_t z = 1; z < z_start_.size(); ++z) z_start_[z] += z_start_[z - 1];
  for (std::size_t i = 0; i < voxels.size(); ++i) by_z_[z_start_[voxels[i].z - z0]++] = static_cast<int>(i);
  column_start_.assign(cells + 2, 0);
  column_voxels_.resize(voxels.size());
  for (const VoxelKey& k : voxels) ++column_start_[cell(k) + 2];
  for (std::size_t c = 2; c < cells + 2; ++c) column_start_[c] += column_start_[c - 1];
  for (int i : by_z_) column_voxels_[column_start_[cell(voxels[i]) + 1]++] = i;
  // Breadth-first search; neighbours in the order (dx, dy, dz) ascending, as the hashed search.
  const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(ny);
  for (std::size_t seed = 0; seed < voxels.size(); ++seed) {
    if (visited_[seed] != 0) continue;
    visited_[seed] = 1;
    std::size_t head = order_.size();
    order_.push_back(static_cast<int>(seed));
    while (head < order_.size()) {
      const VoxelKey k = voxels[order_[head++]];
      const std::ptrdiff_t centre = static_cast<std::ptrdiff_t>(cell(k));
      for (std::ptrdiff_t dx = -1; dx <= 1; ++dx) {
        for (std::ptrdiff_t dy = -1; dy <= 1; ++dy) {
          const std::size_t c = static_cast<std::size_t>(centre + dx * row + dy);
          const int* p = column_voxels_.data() + column_start_[c];
          const int* end = column_voxels_.data() + column_start_[c + 1];
          // Columns longer than a few voxels (a surface along z) are bisected to z - 1.
          if (end - p > 3) p = std::lower_bound(p, end, k.z - 1, [&](int j, int z) { return voxels[j].z < z; });
          for (; p < end; ++p) {
            const int j = *p;
            const int dz = voxels[j].z - k.z;
            if (dz < -1) continue;
            if (dz > 1) break;
            if (visited_[j] == 0) {
              visited_[j] = 1;
              order_.push_back(j);
            }
          }
        }
      }
    }
    offsets_.push_back(static_cast<int>(order_.size()));
  }
}

void VoxelClustering::run_hashed(std::span<const VoxelKey> voxels) {
  index_->clear();
  index_->reserve(voxels.size());
  for (const VoxelKey& k : voxels) {
    bool inserted = false;
    index_->insert(k.packed(), inserted);
  }
  // Breadth-first search; order_ doubles as the queue (each component is a contiguous run).
  for (std::size_t seed = 0; seed < voxels.size(); ++seed) {
    if (visited_[seed] != 0) continue;
    visited_[seed] = 1;
    std::size_t head = order_.size();
    order_.push_back(static_cast<int>(seed));
    while (head < order_.size()) {
      const VoxelKey k = voxels[order_[head++]];
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const int x = k.x + dx;
            const int y = k.y + dy;
            const int z = k.z + dz;
            if ((dx | dy | dz) == 0 || x < 0 || y < 0 || z < 0 || x > 0xffff || y > 0xffff || z > 0xffff) continue;
            const VoxelKey n{static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y),
                             static_cast<std::uint16_t>(z)};
            const int j = index_->find(n.packed());
            if (j >= 0 && visited_[j] == 0) {
              visited_[j] = 1;
              order_.push_back(j);
            }
          }
        }
      }
    }
    offsets_.push_back(static_cast<int>(order_.size()));
  }
}

}  // namespace veer::perception
