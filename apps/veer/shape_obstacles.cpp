#include "shape_obstacles.hpp"

#include <cmath>
#include <span>

#include "veer/error.hpp"
#include "veer/geometry/point_containment.hpp"
#include "veer/perception/voxel_hull.hpp"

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
  const int first = static_cast<int>(set.voxels.size());
  for (long x = static_cast<long>(std::floor(lo.x())); x <= static_cast<long>(std::floor(hi.x())); ++x)
    for (long y = static_cast<long>(std::floor(lo.y())); y <= static_cast<long>(std::floor(hi.y())); ++y)
      for (long z = static_cast<long>(std::floor(lo.z())); z <= static_cast<long>(std::floor(hi.z())); ++z) {
        const Eigen::Vector3d centre((x + 0.5) * r, (y + 0.5) * r, (z + 0.5) * r);
        if (!geometry::contains_point(shape, centre, half_diagonal)) continue;
        const long k[3] = {x + perception::kVoxelKeyOffset, y + perception::kVoxelKeyOffset,
                           z + perception::kVoxelKeyOffset};
        for (long v : k) {
          if (v < 0 || v >= 2 * perception::kVoxelKeyOffset) throw InputError(where + ": outside the voxel key range");
        }
        set.voxels.push_back(
            {static_cast<std::uint16_t>(k[0]), static_cast<std::uint16_t>(k[1]), static_cast<std::uint16_t>(k[2])});
      }
  const int count = static_cast<int>(set.voxels.size()) - first;
  if (count == 0) throw InputError(where + ": covers no voxel");
  const std::span<const perception::VoxelKey> keys(set.voxels.data() + first, count);
  Eigen::AlignedBox3d box;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& key : keys) {
    const Eigen::Vector3d p = perception::voxel_centre(key, r);
    sum += p;
    box.extend(p - Eigen::Vector3d::Constant(0.5 * r));
    box.extend(p + Eigen::Vector3d::Constant(0.5 * r));
  }
  set.obstacles.push_back({perception::voxel_hull(keys, r), sum / count, box, count, count, first});
}

}  // namespace veer::cli
