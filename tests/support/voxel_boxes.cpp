#include "support/voxel_boxes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "veer/perception/voxel_key.hpp"
#include "veer/perception/voxel_obstacles.hpp"

namespace veer::test {

using perception::kVoxelKeyOffset;

Eigen::Vector3d VoxelBox::min_W(double r) const { return (lo.cast<double>().array() - kVoxelKeyOffset) * r; }

Eigen::Vector3d VoxelBox::max_W(double r) const { return (hi.cast<double>().array() - (kVoxelKeyOffset - 1)) * r; }

geometry::PlacedShape VoxelBox::shape(double r) const {
  geometry::PlacedShape p{geometry::Box::from_size(max_W(r) - min_W(r))};
  p.X_WS.translation() = 0.5 * (min_W(r) + max_W(r));
  return p;
}

VoxelBox voxel_box(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W, double r) {
  VoxelBox b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = static_cast<int>(std::floor(min_W[k] / r)) + kVoxelKeyOffset;
    b.hi[k] = std::max(b.lo[k], static_cast<int>(std::ceil(max_W[k] / r)) + kVoxelKeyOffset - 1);
  }
  return b;
}

perception::ObstacleSet make_obstacles(std::span<const VoxelBox> boxes, double resolution) {
  perception::ObstacleSet set;
  set.resolution_m = resolution;
  set.status = perception::FrameStatus::kOk;
  std::vector<perception::VoxelKey> keys;
  for (const auto& b : boxes) {
    keys.clear();
    for (int x = b.lo.x(); x <= b.hi.x(); ++x)
      for (int y = b.lo.y(); y <= b.hi.y(); ++y)
        for (int z = b.lo.z(); z <= b.hi.z(); ++z) {
          keys.push_back({static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), static_cast<std::uint16_t>(z)});
        }
    perception::add_voxel_obstacle(keys, set);
  }
  return set;
}

}  // namespace veer::test
