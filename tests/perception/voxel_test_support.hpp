#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "veer/perception/point_cloud.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::test {

// A random blob of unique voxels: a union of `balls` random balls (radius 2..7 voxels) near key 32768.
inline std::vector<perception::VoxelKey> random_blob(unsigned seed, int balls) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> centre(-10, 10);
  std::uniform_int_distribution<int> radius(2, 7);
  std::vector<perception::VoxelKey> keys;
  for (int b = 0; b < balls; ++b) {
    const int cx = centre(rng), cy = centre(rng), cz = centre(rng), r = radius(rng);
    for (int x = -r; x <= r; ++x)
      for (int y = -r; y <= r; ++y)
        for (int z = -r; z <= r; ++z) {
          if (x * x + y * y + z * z > r * r) continue;
          keys.push_back({static_cast<std::uint16_t>(32768 + cx + x), static_cast<std::uint16_t>(32768 + cy + y),
                          static_cast<std::uint16_t>(32768 + cz + z)});
        }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::shuffle(keys.begin(), keys.end(), rng);
  return keys;
}

inline std::vector<perception::VoxelKey> sorted(std::vector<perception::VoxelKey> keys) {
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The unique voxels (first-hit order) of the finite points of `cloud` inside `crop` (sensor frame),
// in a grid of `resolution` metres: a real frame's occupied voxels.
inline std::vector<perception::VoxelKey> cloud_voxels(const perception::PointCloud& cloud,
                                                      const Eigen::AlignedBox3d& crop, double resolution) {
  std::vector<perception::VoxelKey> unique;
  std::set<perception::VoxelKey> seen;
  for (const Eigen::Vector3f& p : cloud.points) {
    perception::VoxelKey k;
    if (!p.allFinite() || !crop.contains(p.cast<double>()) || !perception::voxel_key(p, 1.0 / resolution, k)) continue;
    if (seen.insert(k).second) unique.push_back(k);
  }
  return unique;
}

}  // namespace veer::test
