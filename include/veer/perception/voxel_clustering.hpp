#pragma once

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

/// Splits a set of occupied voxels into connected components under the 26-neighbourhood (voxels
/// sharing a face, an edge or a corner are connected). A reusable workspace: allocation-free once
/// its buffers have grown to the largest input.
class VoxelClustering {
 public:
  VoxelClustering();
  ~VoxelClustering();
  VoxelClustering(VoxelClustering&&) noexcept;
  VoxelClustering& operator=(VoxelClustering&&) noexcept;

  /// Clusters the unique keys `voxels`. Components are numbered in the order of their first voxel
  /// in `voxels`; each lists its voxels in breadth-first order from that voxel. Deterministic.
  void run(std::span<const VoxelKey> voxels);

  /// Number of components found by the last run().
  [[nodiscard]] int cluster_count() const { return static_cast<int>(offsets_.size()) - 1; }
  /// Indices (into the last run's `voxels`) of the voxels of component `c`.
  [[nodiscard]] std::span<const int> cluster(int c) const {
    return {order_.data() + offsets_[c], static_cast<std::size_t>(offsets_[c + 1] - offsets_[c])};
  }

 private:
  void run_columns(std::span<const VoxelKey> voxels, int x0, int y0, std::size_t cells, std::size_t ny);
  void run_hashed(std::span<const VoxelKey> voxels);

  std::unique_ptr<detail::VoxelHashSet> index_;
  std::vector<int> column_start_;        // column search: per (x, y) cell, start of its voxels (see run_columns)
  std::vector<int> z_start_;             // column search: counting sort by z
  std::vector<int> by_z_;                // column search: voxel indices ordered by z
  std::vector<int> column_voxels_;       // column search: voxel indices grouped by column, by z within one
  std::vector<std::uint64_t> occupied_;  // column search: bitmap of the voxels not reached yet
  std::vector<std::uint64_t> present_;   // column search: bitmap of all voxels (for ranks in a column)
  std::vector<char> visited_;
  std::vector<int> order_;
  std::vector<int> offsets_{0};
};

}  // namespace veer::perception
