#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

/// Which inner-voxel deletion runs before QuickHull.
enum class InnerDeletion {
  kPaper,  ///< the paper's method: index keys in a std::multimap, O(n log n); the reference
  kFast,   ///< dense 2-D column grids over the cluster's bounding box, O(n + area); same output
  kNone,   ///< keep every voxel
};

/// Name of the method as the CLI spells it: "paper", "fast" or "none".
[[nodiscard]] const char* inner_deletion_name(InnerDeletion method);

/// Inner-voxel deletion by the paper's method (the reference): in three passes, keep per (x, y)
/// column only the voxels of minimum and maximum z, then per (x, z) column of the survivors the
/// minimum and maximum y, then per (y, z) row the minimum and maximum x. A deleted voxel lies
/// between two kept ones on an axis-parallel line, so the convex hull of the voxels (centres or
/// cubes) is unchanged. `voxels` must be unique. Replaces `out` (sorted by VoxelKey::packed()).
void delete_inner_voxels_multimap(std::span<const VoxelKey> voxels, std::vector<VoxelKey>& out);

/// The same deletion with preallocated 2-D grids of per-column minimum and maximum; returns exactly
/// the voxel set of delete_inner_voxels_multimap. Allocation-free once its buffers have grown to the
/// largest cluster's bounding box.
class InnerVoxelDeletion {
 public:
  /// Replaces `out` with the surviving voxels of the unique keys `voxels` (in input order).
  void run(std::span<const VoxelKey> voxels, std::vector<VoxelKey>& out);

 private:
  // One pass along axis `a` with columns indexed by axes (b, c); filters `in` into `out`.
  void pass(std::span<const VoxelKey> in, int a, int b, int c, std::vector<VoxelKey>& out);

  std::vector<std::uint16_t> lo_;
  std::vector<std::uint16_t> hi_;
  std::vector<VoxelKey> scratch_a_;
  std::vector<VoxelKey> scratch_b_;
};

/// Inner-voxel deletion of the unique keys `voxels` by `method`, replacing `out`: kFast with the buffers of
/// `fast`, kPaper with delete_inner_voxels_multimap, kNone a copy of `voxels`.
void delete_inner_voxels(InnerDeletion method, std::span<const VoxelKey> voxels, InnerVoxelDeletion& fast,
                         std::vector<VoxelKey>& out);

}  // namespace veer::perception
