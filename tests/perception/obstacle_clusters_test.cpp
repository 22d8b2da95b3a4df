// The clusters kept as obstacles from a real frame's voxels, against a brute-force breadth-first
// search over a set of the voxels: the same components, the same noise, the same summaries.
#include "veer/perception/obstacle_clusters.hpp"

#include <gtest/gtest.h>

#include <deque>
#include <set>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

// Components (each sorted) in the order of their first voxel in `voxels`.
std::vector<std::vector<VoxelKey>> brute_components(const std::vector<VoxelKey>& voxels) {
  std::set<VoxelKey> left(voxels.begin(), voxels.end());
  std::vector<std::vector<VoxelKey>> components;
  for (const VoxelKey& seed : voxels) {
    if (!left.erase(seed)) continue;
    std::vector<VoxelKey> component;
    std::deque<VoxelKey> queue{seed};
    while (!queue.empty()) {
      const VoxelKey v = queue.front();
      queue.pop_front();
      component.push_back(v);
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const VoxelKey n{static_cast<std::uint16_t>(v.x + dx), static_cast<std::uint16_t>(v.y + dy),
                             static_cast<std::uint16_t>(v.z + dz)};
            if (left.erase(n)) queue.push_back(n);
          }
    }
    components.push_back(test::sorted(component));
  }
  return components;
}

TEST(ObstacleClusters, KeptClustersAreTheLargeComponentsWithTheirSummaries) {
  const auto path = test::shared_data("clouds/five_people.pcd");
  if (path.empty()) GTEST_SKIP();
  const PointCloud cloud = io::read_pcd(path);
  const Eigen::AlignedBox3d crop(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 6.0));
  ObstacleClusters clusters;
  for (const double resolution : {0.02, 0.05}) {
    const std::vector<VoxelKey> voxels = test::cloud_voxels(cloud, crop, resolution);
    const auto components = brute_components(voxels);
    for (const int min_voxels : {1, 20}) {
      std::vector<VoxelKey> kept{VoxelKey{1, 2, 3}};  // appended to
      clusters.run(voxels, min_voxels, resolution, kept);
      std::size_t next = 0;
      long noise_clusters = 0;
      long noise_voxels = 0;
      for (const auto& component : components) {
        if (static_cast<int>(component.size()) < min_voxels) {
          ++noise_clusters;
          noise_voxels += static_cast<long>(component.size());
          continue;
        }
        ASSERT_LT(next, clusters.clusters().size());
        const ClusterSummary& c = clusters.clusters()[next++];
        ASSERT_EQ(c.voxel_count, static_cast<int>(component.size()));
        const std::vector<VoxelKey> members(kept.begin() + c.first_voxel, kept.begin() + c.first_voxel + c.voxel_count);
        ASSERT_EQ(test::sorted(members), component);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
        Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
        for (const VoxelKey& k : component) {
          const Eigen::Vector3d centre = voxel_centre(k, resolution);
          sum += centre;
          lo = lo.cwiseMin(centre - Eigen::Vector3d::Constant(resolution / 2));
          hi = hi.cwiseMax(centre + Eigen::Vector3d::Constant(resolution / 2));
        }
        EXPECT_LT((c.centroid_W - sum / static_cast<double>(component.size())).norm(), 1e-12);
        EXPECT_LT((c.aabb_W.min() - lo).norm(), 1e-12);
        EXPECT_LT((c.aabb_W.max() - hi).norm(), 1e-12);
      }
      EXPECT_EQ(next, clusters.clusters().size());
      EXPECT_EQ(clusters.noise_clusters(), noise_clusters);
      EXPECT_EQ(clusters.noise_voxels(), noise_voxels);
      EXPECT_EQ(kept.size(), 1 + voxels.size() - static_cast<std::size_t>(noise_voxels));
      EXPECT_EQ(clusters.clusters().front().first_voxel, 1);
      if (min_voxels == 1) {
        EXPECT_EQ(noise_clusters, 0);
      } else {
        EXPECT_GT(noise_clusters, 10) << "resolution " << resolution;
      }
    }
  }
  clusters.clear();
  EXPECT_TRUE(clusters.clusters().empty());
  EXPECT_EQ(clusters.noise_clusters(), 0);
}

}  // namespace
}  // namespace veer::perception
