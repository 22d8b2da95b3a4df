#include "shape_obstacles.hpp"

#include <cmath>
#include <vector>

#include "veer/error.hpp"
#include "veer/geometry/point_containment.hpp"
#include "veer/perception/voxel_key.hpp"
#include "veer/perception/voxel_obstacles.hpp"

namespace veer::cli {
namespace {

// Shapes are voxelised at most this finely (keeps a typo in `resolution` from exhausting memory).
constexpr long kMaxShapeVoxels = 4'000'000;

}  // namespace

void add_shape_obstacle(const geometry::PlacedShape& shape, const std::string& where, perception::ObstacleSet& set) {
  const double r = set.resolution_m;
  const double reach = geometry::bounding_radius(shape.shape) + shape.margin;
  const Eigen::Vector3d c = shape.X_WS.translation();
  const Eigen::Vector3d lo = (c.array() - reach) / r;
  const Eigen::Vector3d hi = (c.array() + reach) / r;
  const Eigen::Vector3d span = hi - lo;
  if ((span.array() + 1.0).prod() > kMaxShapeVoxels) {
    throw InputError(where + ": too many voxels at resolution " + std::to_string(r) +
                     " m (make the resolution coarser)");
  }
  const double half_diagonal = 0.5 * std::sqrt(3.0) * r;
  std::vector<perception::VoxelKey> keys;
  for (long x = static_cast<long>(std::floor(lo.x())); x <= static_cast<long>(std::floor(hi.x())); ++x)
    for (long y = static_cast<long>(std::floor(lo.y())); y <= static_cast<long>(std::floor(hi.y())); ++y)
      for (long z = static_cast<long>(std::floor(lo.z())); z <= static_cast<long>(std::floor(hi.z())); ++z) {
        const Eigen::Vector3d centre((x + 0.5) * r, (y + 0.5) * r, (z + 0.5) * r);
        if (!geometry::contains_point(shape, centre, half_diagonal)) continue;
        perception::VoxelKey key;
        if (!perception::voxel_key(centre.cast<float>(), 1.0 / r, key)) {
          throw InputError(where + ": outside the voxel key range");
        }
        keys.push_back(key);
      }
  if (keys.empty()) throw InputError(where + ": covers no voxel");
  perception::add_voxel_obstacle(keys, set);
}

}  // namespace veer::cli
