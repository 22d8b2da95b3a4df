// Inner-voxel deletion cluster by cluster on a real frame's clusters: each cluster's survivors are
// the reference method's on that cluster alone, and they keep the cluster's hull.
#include "veer/perception/cluster_deletion.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/perception/voxel_hull.hpp"
#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

std::vector<std::array<double, 3>> sorted_vertices(const geometry::ConvexPolytope& hull) {
  std::vector<std::array<double, 3>> v;
  for (const Eigen::Vector3d& p : hull.vertices()) v.push_back({p.x(), p.y(), p.z()});
  std::sort(v.begin(), v.end());
  return v;
}

TEST(ClusterDeletion, EachClustersSurvivorsAreTheReferenceMethodsAndKeepItsHull) {
  const auto path = test::shared_data("clouds/table_scene_mug_stereo_textured.pcd");
  if (path.empty()) GTEST_SKIP();
  const PointCloud cloud = io::read_pcd(path);
  const Eigen::AlignedBox3d crop(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 4.0));
  constexpr double kResolution = 0.02;
  ObstacleClusters clusters;
  std::vector<VoxelKey> voxels;
  clusters.run(test::cloud_voxels(cloud, crop, kResolution), 20, kResolution, voxels);
  ASSERT_GE(clusters.clusters().size(), 3u);
  ClusterDeletion fast(InnerDeletion::kFast);
  ClusterDeletion paper(InnerDeletion::kPaper);
  ClusterDeletion none(InnerDeletion::kNone);
  for (int frame = 0; frame < 2; ++frame) {  // a second run replaces the first
    fast.run(voxels, clusters.clusters());
    paper.run(voxels, clusters.clusters());
    none.run(voxels, clusters.clusters());
    long total = 0;
    for (std::size_t c = 0; c < clusters.clusters().size(); ++c) {
      const ClusterSummary& s = clusters.clusters()[c];
      const std::span<const VoxelKey> members(voxels.data() + s.first_voxel, static_cast<std::size_t>(s.voxel_count));
      std::vector<VoxelKey> reference;
      delete_inner_voxels_multimap(members, reference);
      const int k = static_cast<int>(c);
      const auto fast_survivors = fast.survivors(k);
      EXPECT_EQ(test::sorted({fast_survivors.begin(), fast_survivors.end()}), reference);
      EXPECT_TRUE(std::equal(paper.survivors(k).begin(), paper.survivors(k).end(), reference.begin(), reference.end()));
      EXPECT_TRUE(std::equal(none.survivors(k).begin(), none.survivors(k).end(), members.begin(), members.end()));
      if (s.voxel_count > 100) {
        EXPECT_LT(reference.size(), members.size());
      }
      // Deletion keeps the hull of the voxel cubes.
      EXPECT_EQ(sorted_vertices(voxel_hull(fast_survivors, kResolution)),
                sorted_vertices(voxel_hull(members, kResolution)));
      total += static_cast<long>(reference.size());
    }
    EXPECT_EQ(fast.survivor_count(), total);
    EXPECT_EQ(paper.survivor_count(), total);
    EXPECT_EQ(none.survivor_count(), static_cast<long>(voxels.size()));
  }
  // Fewer clusters next frame: only theirs remain.
  fast.run(voxels, clusters.clusters().first(1));
  EXPECT_EQ(fast.survivor_count(), static_cast<long>(fast.survivors(0).size()));
  fast.clear();
  EXPECT_EQ(fast.survivor_count(), 0);
}

}  // namespace
}  // namespace veer::perception
