// Points to voxels against OctoMap's own coordToKey on the same real points: the unique keys in
// the order of their first hit, on the crop box's bitmap and on the hash set alike.
#include "veer/perception/voxeliser.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <set>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

TEST(Voxeliser, UniqueKeysInFirstHitOrderAreOctomapsKeys) {
  const auto path = test::shared_data("clouds/five_people.pcd");
  if (path.empty()) GTEST_SKIP();
  const PointCloud cloud = io::read_pcd(path);
  const Eigen::AlignedBox3d crop(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 6.0));
  const Eigen::AlignedBox3d huge(Eigen::Vector3d::Constant(-300.0), Eigen::Vector3d::Constant(300.0));
  for (const double resolution : {0.01, 0.02, 0.05}) {
    octomap::OcTree tree(resolution);
    std::vector<VoxelKey> point_keys;
    std::vector<VoxelKey> expected;
    std::set<VoxelKey> seen;
    for (const Eigen::Vector3f& p : cloud.points) {
      if (!p.allFinite() || !crop.contains(p.cast<double>())) continue;
      octomap::OcTreeKey k;
      ASSERT_TRUE(tree.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), k));
      const VoxelKey theirs{k[0], k[1], k[2]};
      VoxelKey ours;
      ASSERT_TRUE(voxel_key(p, 1.0 / resolution, ours));
      ASSERT_EQ(ours, theirs);
      point_keys.push_back(ours);
      if (seen.insert(theirs).second) expected.push_back(theirs);
    }
    ASSERT_GT(expected.size(), 5000u);
    ASSERT_GT(point_keys.size(), 2 * expected.size());  // many points share a voxel

    Voxeliser on_bitmap(crop, resolution);
    Voxeliser hashed(huge, resolution);
    // At 1 cm the 6 x 6 x 5.5 m box has more than 2^26 cells: the hash set both times.
    EXPECT_EQ(on_bitmap.uses_bitmap(), resolution > 0.01);
    EXPECT_FALSE(hashed.uses_bitmap());
    std::vector<VoxelKey> voxels;
    for (int frame = 0; frame < 2; ++frame) {  // the bitmap is clear again after a frame
      on_bitmap.run(point_keys, voxels);
      EXPECT_EQ(voxels, expected) << "resolution " << resolution;
      hashed.run(point_keys, voxels);
      EXPECT_EQ(voxels, expected) << "resolution " << resolution;
    }
  }
}

// Keys outside the crop box (never produced by the pipeline's crop test) fall back to the hash set
// and still give the unique keys in first-hit order, and the bitmap stays clear.
TEST(Voxeliser, KeysOutsideTheCropBoxFallBackToTheHashSet) {
  const Eigen::AlignedBox3d crop(Eigen::Vector3d::Constant(-0.1), Eigen::Vector3d::Constant(0.1));
  Voxeliser voxeliser(crop, 0.02);
  ASSERT_TRUE(voxeliser.uses_bitmap());
  // Keys inside the box first, then a blob reaching up to 17 voxels from the origin.
  std::vector<VoxelKey> keys = {{32768, 32768, 32768}, {32769, 32768, 32768}};
  const std::vector<VoxelKey> blob = test::random_blob(61, 6);
  keys.insert(keys.end(), blob.begin(), blob.end());
  keys.insert(keys.end(), keys.begin(), keys.begin() + static_cast<long>(keys.size() / 3));  // repeats
  std::vector<VoxelKey> expected;
  std::set<VoxelKey> seen;
  for (const VoxelKey& k : keys) {
    if (seen.insert(k).second) expected.push_back(k);
  }
  std::vector<VoxelKey> voxels{VoxelKey{1, 2, 3}};  // replaced
  voxeliser.run(keys, voxels);
  EXPECT_EQ(voxels, expected);
  // Afterwards, keys inside the box use a clean bitmap.
  const std::vector<VoxelKey> inside = {{32768, 32768, 32768}, {32769, 32768, 32768}, {32768, 32768, 32768}};
  voxeliser.run(inside, voxels);
  EXPECT_EQ(voxels, (std::vector<VoxelKey>{{32768, 32768, 32768}, {32769, 32768, 32768}}));
  voxeliser.run({}, voxels);
  EXPECT_TRUE(voxels.empty());
}

}  // namespace
}  // namespace veer::perception
