#include "veer/perception/voxel_clustering.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>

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
  // Columns along z on a dense (x, y) grid and an occupancy bitmap over the bounding box (both
  // padded by one cell, so that no neighbour needs a bounds check) when they are small next to
  // the voxel count (a depth camera sees surfaces; stray voxels far away cost one cell each); a
  // hash set otherwise.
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
  const std::size_t nz = static_cast<std::size_t>(hi[2] - lo[2] + 3);
  if (nx * ny <= std::max<std::size_t>(std::size_t{1} << 20, 32 * voxels.size()) &&
      nx * ny * nz <= std::max<std::size_t>(std::size_t{1} << 23, 256 * voxels.size())) {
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
  // Occupancy bitmap over the padded box, cleared bit by bit as voxels are reached: a neighbour
  // test is one bit test, and only a newly reached voxel needs its index: its rank in its column
  // (by z), counted in a second, unchanging copy of the bitmap. Breadth-first search; neighbours
  // in the order (dx, dy, dz) ascending, as the hashed search.
  const std::size_t nz = static_cast<std::size_t>(z1 - z0 + 3);
  auto bit = [&](const VoxelKey& k) { return cell(k) * nz + static_cast<std::size_t>(k.z - z0 + 1); };
  // Both bitmaps are all clear between runs (every voxel is reached, and the copy is cleared word
  // by word at the end), whatever box they last covered: growing them is all they need.
  const std::size_t words = (cells * nz + 63) / 64 + 1;
  if (occupied_.size() < words) {
    occupied_.resize(words, 0);
    present_.resize(words, 0);
  }
  for (const VoxelKey& k : voxels) {
    const std::size_t b = bit(k);
    occupied_[b >> 6] |= std::uint64_t{1} << (b & 63);
    present_[b >> 6] |= std::uint64_t{1} << (b & 63);
  }
  // Index of the voxel at bit b of column c: the column's voxels below it are the set bits of
  // [c nz, b).
  auto find = [&](std::size_t c, std::size_t b) {
    const std::size_t first = c * nz;
    std::size_t w = first >> 6;
    const std::size_t last = b >> 6;
    const std::uint64_t below = (std::uint64_t{1} << (b & 63)) - 1;
    std::uint64_t word = present_[w] & ~((std::uint64_t{1} << (first & 63)) - 1);
    int rank = 0;
    for (; w < last; word = present_[++w]) rank += std::popcount(word);
    rank += std::popcount(word & below);
    return column_voxels_[static_cast<std::size_t>(column_start_[c]) + static_cast<std::size_t>(rank)];
  };
  const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(ny);
  const std::ptrdiff_t plane = static_cast<std::ptrdiff_t>(ny * nz);
  const std::ptrdiff_t column = static_cast<std::ptrdiff_t>(nz);
  for (std::size_t seed = 0; seed < voxels.size(); ++seed) {
    if (visited_[seed] != 0) continue;
    visited_[seed] = 1;
    const std::size_t seed_bit = bit(voxels[seed]);
    occupied_[seed_bit >> 6] &= ~(std::uint64_t{1} << (seed_bit & 63));
    std::size_t head = order_.size();
    order_.push_back(static_cast<int>(seed));
    while (head < order_.size()) {
      const VoxelKey k = voxels[order_[head++]];
      const std::ptrdiff_t centre = static_cast<std::ptrdiff_t>(bit(k));
      const std::ptrdiff_t centre_cell = static_cast<std::ptrdiff_t>(cell(k));
      // The 27 bits of the neighbourhood gathered into one mask, bit (dx + 1) 9 + (dy + 1) 3 +
      // (dz + 1), three per column (most columns have none set), with no branch on the bitmap's
      // contents; its set bits, lowest first, are the neighbours in the order (dx, dy, dz)
      // ascending, as the hashed search visits them.
      std::uint32_t mask = 0;
      for (std::ptrdiff_t dx = -1; dx <= 1; ++dx) {
        for (std::ptrdiff_t dy = -1; dy <= 1; ++dy) {
          const std::size_t first = static_cast<std::size_t>(centre + dx * plane + dy * column - 1);
          const std::size_t word = first >> 6;
          const unsigned shift = static_cast<unsigned>(first & 63);
          // Both words: the padding row at the end of the bitmap keeps word + 1 in range; shifting
          // by 64 is avoided by splitting it in two.
          const std::uint64_t window = (occupied_[word] >> shift) | ((occupied_[word + 1] << 1) << (63 - shift));
          mask |= static_cast<std::uint32_t>(window & 7) << (3 * (3 * (dx + 1) + (dy + 1)));
        }
      }
      while (mask != 0) {
        const int n = std::countr_zero(mask);
        mask &= mask - 1;
        const std::ptrdiff_t dx = n / 9 - 1;
        const std::ptrdiff_t dy = (n / 3) % 3 - 1;
        const int dz = n % 3 - 1;
        const std::size_t b = static_cast<std::size_t>(centre + dx * plane + dy * column + dz);
        occupied_[b >> 6] &= ~(std::uint64_t{1} << (b & 63));
        const int j = find(static_cast<std::size_t>(centre_cell + dx * row + dy), b);
        visited_[j] = 1;
        order_.push_back(j);
      }
    }
    offsets_.push_back(static_cast<int>(order_.size()));
  }
  for (const VoxelKey& k : voxels) present_[bit(k) >> 6] = 0;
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
