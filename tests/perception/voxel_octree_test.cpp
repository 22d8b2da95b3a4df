// Our voxel keys are OctoMap's keys, and the octree built from them has exactly those voxels as
// occupied leaves — also when compared with OctoMap's own endpoint insertion of the points.
#include "veer/perception/voxel_octree.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <random>

#include "veer/error.hpp"
#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

TEST(VoxelOctree, KeysEqualOctomapKeys) {
  constexpr unsigned kSeed = 21;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<float> u(-3.0F, 3.0F);
  for (const double res : {0.01, 0.02, 0.05}) {
    octomap::OcTree tree(res);
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector3f p(u(rng), u(rng), u(rng));
      VoxelKey ours;
      ASSERT_TRUE(voxel_key(p, 1.0 / res, ours));
      octomap::OcTreeKey theirs;
      ASSERT_TRUE(tree.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), theirs));
      ASSERT_EQ(ours, (VoxelKey{theirs[0], theirs[1], theirs[2]})) << "seed " << kSeed;
      const Eigen::Vector3d c = voxel_centre(ours, res);
      EXPECT_EQ(c.x(), tree.keyToCoord(theirs[0]));
    }
    VoxelKey k;
    EXPECT_FALSE(voxel_key(Eigen::Vector3f(1e6F, 0, 0), 1.0 / res, k));
  }
}

// Coordinates on voxel boundaries (exact multiples of the resolution, either sign), next to them,
// and at the ends of the key range give OctoMap's keys; beyond the range and NaN give none.
TEST(VoxelOctree, KeysOnBoundariesAndRangeEndsEqualOctomapKeys) {
  for (const double res : {0.01, 0.02, 0.05}) {
    octomap::OcTree tree(res);
    std::vector<float> coordinates;
    for (int i = -300; i <= 300; ++i) {
      const float c = static_cast<float>(i * res);
      coordinates.insert(coordinates.end(), {c, std::nextafter(c, -1e9F), std::nextafter(c, 1e9F)});
    }
    const float end = static_cast<float>(32768 * res);
    for (float c : {end, -end}) {
      coordinates.insert(coordinates.end(), {c, std::nextafter(c, 0.0F), std::nextafter(c, 2 * c)});
    }
    for (float c : coordinates) {
      const Eigen::Vector3f p(c, -c, 0.5F * c);
      VoxelKey ours;
      octomap::OcTreeKey theirs;
      const bool theirs_ok = tree.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), theirs);
      ASSERT_EQ(voxel_key(p, 1.0 / res, ours), theirs_ok) << "coordinate " << c << " res " << res;
      if (theirs_ok) {
        ASSERT_EQ(ours, (VoxelKey{theirs[0], theirs[1], theirs[2]})) << "coordinate " << c;
      }
    }
    VoxelKey k;
    EXPECT_FALSE(voxel_key(Eigen::Vector3f(std::nanf(""), 0, 0), 1.0 / res, k));
  }
}

TEST(VoxelOctree, OccupiedLeavesAreExactlyTheVoxels) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    // Solid balls: many full 2x2x2 blocks, which OctoMap would merge if it pruned.
    const auto voxels = test::random_blob(seed, 3);
    const auto tree = build_octree(voxels, 0.02);
    EXPECT_EQ(occupied_voxels(*tree), test::sorted(voxels)) << "seed " << seed;
    tree->prune();
    EXPECT_EQ(occupied_voxels(*tree), test::sorted(voxels)) << "after prune, seed " << seed;
  }
  EXPECT_THROW((void)build_octree({}, 0.0), InputError);
}

TEST(VoxelOctree, EqualsOctomapEndpointInsertionOfThePoints) {
  constexpr unsigned kSeed = 4;
  std::mt19937 rng(kSeed);
  std::normal_distribution<float> g(0.0F, 0.2F);
  const double res = 0.02;
  octomap::OcTree reference(res);
  std::vector<VoxelKey> keys;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3f p(g(rng), g(rng), 1.0F + g(rng));
    reference.updateNode(octomap::point3d(p.x(), p.y(), p.z()), true, true);
    VoxelKey k;
    ASSERT_TRUE(voxel_key(p, 1.0 / res, k));
    keys.push_back(k);
  }
  reference.updateInnerOccupancy();
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  EXPECT_EQ(occupied_voxels(*build_octree(keys, res)), occupied_voxels(reference)) << "seed " << kSeed;
  EXPECT_EQ(occupied_voxels(reference), test::sorted(keys)) << "seed " << kSeed;
}

}  // namespace
}  // namespace veer::perception
