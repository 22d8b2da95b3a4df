#include "veer/perception/voxel_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "veer/error.hpp"
#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/voxel_hull.hpp"
#include "voxel_extent.hpp"

namespace veer::perception {

void add_voxel_obstacle(std::span<const VoxelKey> voxels, ObstacleSet& set) {
  const double r = set.resolution_m;
  if (!(r > 0.0) || !std::isfinite(r)) {
    throw InputError("add_voxel_obstacle: resolution_m: must be positive and finite, is " + std::to_string(r));
  }
  if (voxels.empty()) throw InputError("add_voxel_obstacle: voxels: empty (an obstacle needs at least one voxel)");
  std::vector<std::uint64_t> packed(voxels.size());
  std::transform(voxels.begin(), voxels.end(), packed.begin(), [](const VoxelKey& k) { return k.packed(); });
  std::sort(packed.begin(), packed.end());
  if (std::adjacent_find(packed.begin(), packed.end()) != packed.end()) {
    throw InputError("add_voxel_obstacle: voxels: a key occurs twice (keys must be unique)");
  }

  // The pipeline's cluster bookkeeping, so the same voxels give the same figures.
  const detail::VoxelExtent extent = detail::voxel_extent(voxels, r);

  std::vector<VoxelKey> reduced;
  InnerVoxelDeletion().run(voxels, reduced);
  // The exact lattice hull of a non-empty voxel set always exists (no fallback case as with Qhull).
  geometry::ConvexPolytope hull_W = voxel_hull(reduced, r, nullptr, HullMethod::kExact);

  const int first_voxel = static_cast<int>(set.voxels.size());
  const std::vector<VoxelKey> keys(voxels.begin(), voxels.end());  // `voxels` may be a view into set.voxels
  set.voxels.insert(set.voxels.end(), keys.begin(), keys.end());
  set.invalidate_octree();
  set.counts.voxels += static_cast<long>(keys.size());
  set.counts.clusters += 1;
  set.counts.voxels_after_deletion += static_cast<long>(reduced.size());
  set.counts.hull_vertices += hull_W.vertex_count();
  set.obstacles.push_back({std::move(hull_W), extent.centroid_W, extent.aabb_W, static_cast<int>(keys.size()),
                           static_cast<int>(reduced.size()), first_voxel});
}

}  // namespace veer::perception
