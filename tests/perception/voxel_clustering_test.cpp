// 26-connected components against a brute-force union-find over all voxel pairs.
#include "veer/perception/voxel_clustering.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

std::vector<int> brute_labels(const std::vector<VoxelKey>& v) {
  std::vector<int> parent(v.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < v.size(); ++i)
    for (std::size_t j = i + 1; j < v.size(); ++j) {
      if (std::abs(v[i].x - v[j].x) <= 1 && std::abs(v[i].y - v[j].y) <= 1 && std::abs(v[i].z - v[j].z) <= 1) {
        parent[root(static_cast<int>(i))] = root(static_cast<int>(j));
      }
    }
  std::vector<int> labels(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) labels[i] = root(static_cast<int>(i));
  return labels;
}

TEST(VoxelClustering, MatchesBruteForceComponents) {
  VoxelClustering clustering;
  int multi = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    // Sparse random voxels so that several components appear.
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> c(0, 14);
    std::vector<VoxelKey> voxels;
    for (int i = 0; i < 300; ++i)
      voxels.push_back({std::uint16_t(c(rng)), std::uint16_t(c(rng)), std::uint16_t(c(rng))});
    std::sort(voxels.begin(), voxels.end());
    voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
    clustering.run(voxels);
    const auto labels = brute_labels(voxels);
    std::vector<int> ours(voxels.size(), -1);
    std::size_t total = 0;
    for (int k = 0; k < clustering.cluster_count(); ++k) {
      for (int i : clustering.cluster(k)) ours[i] = k;
      total += clustering.cluster(k).size();
    }
    ASSERT_EQ(total, voxels.size()) << "seed " << seed;
    // Same partition: i, j together in ours iff together in the reference.
    for (std::size_t i = 0; i < voxels.size(); ++i)
      for (std::size_t j = i + 1; j < voxels.size(); ++j) {
        ASSERT_EQ(ours[i] == ours[j], labels[i] == labels[j]) << "seed " << seed;
      }
    if (clustering.cluster_count() > 3) ++multi;
  }
  EXPECT_GE(multi, 4);  // the random sets are representative: many have several components
}

// Removes repeated voxels and shuffles `voxels`, then clusters them with the dense search and,
// with one far-away voxel added (the bounding box is then too large for the dense grid), with the
// hashed search: both must give the same components in the same order.
void expect_dense_matches_hashed(std::vector<VoxelKey>& voxels, std::mt19937& rng, VoxelClustering& dense,
                                 VoxelClustering& hashed, unsigned seed) {
  std::sort(voxels.begin(), voxels.end());
  voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
  std::shuffle(voxels.begin(), voxels.end(), rng);
  dense.run(voxels);
  std::vector<VoxelKey> with_far = voxels;
  with_far.push_back({65000, 65000, 65000});
  hashed.run(with_far);
  ASSERT_EQ(hashed.cluster_count(), dense.cluster_count() + 1) << "seed " << seed;
  for (int k = 0; k < dense.cluster_count(); ++k) {
    const auto a = dense.cluster(k);
    const auto b = hashed.cluster(k);
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "seed " << seed << " cluster " << k;
  }
}

// Columns far longer than a bitmap word (a voxel's index is its rank in its column, counted over
// several words), with gaps, and one workspace reused on boxes of different sizes (its bitmaps
// must be clear again after every run): the same components in the same order as the hashed search.
TEST(VoxelClustering, TallColumnsAndReusedWorkspaceAgreeWithHashed) {
  VoxelClustering dense;
  VoxelClustering hashed;
  for (unsigned seed = 21; seed <= 32; ++seed) {
    std::mt19937 rng(seed);
    std::vector<VoxelKey> voxels;
    const int spread = 4 + static_cast<int>(seed % 4) * 10;
    std::uniform_int_distribution<int> xy(32768 - spread, 32768 + spread);
    std::uniform_int_distribution<int> length(1, 320);
    for (int line = 0; line < 12; ++line) {
      const int x = xy(rng);
      const int y = xy(rng);
      const int z0 = 32600 + static_cast<int>(rng() % 100);
      const int n = length(rng);
      for (int z = z0; z < z0 + n; ++z) {
        if (rng() % 7 != 0) voxels.push_back({std::uint16_t(x), std::uint16_t(y), std::uint16_t(z)});
      }
    }
    expect_dense_matches_hashed(voxels, rng, dense, hashed, seed);
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(VoxelClustering, DenseAndHashedSearchesAgree) {
  VoxelClustering dense;
  VoxelClustering hashed;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::vector<VoxelKey> voxels = test::random_blob(seed, 4);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> c(32740, 32800);
    for (int i = 0; i < 200; ++i)
      voxels.push_back({std::uint16_t(c(rng)), std::uint16_t(c(rng)), std::uint16_t(c(rng))});
    expect_dense_matches_hashed(voxels, rng, dense, hashed, seed);
    if (::testing::Test::HasFatalFailure()) return;
    // And the partition is the brute-force one.
    const auto labels = brute_labels(voxels);
    std::vector<int> ours(voxels.size(), -1);
    for (int k = 0; k < dense.cluster_count(); ++k) {
      for (int i : dense.cluster(k)) ours[i] = k;
    }
    for (std::size_t i = 0; i < voxels.size(); ++i)
      for (std::size_t j = i + 1; j < voxels.size(); ++j) {
        ASSERT_EQ(ours[i] == ours[j], labels[i] == labels[j]) << "seed " << seed;
      }
  }
}

TEST(VoxelClustering, CornerContactConnectsAndGapSeparates) {
  VoxelClustering clustering;
  const std::vector<VoxelKey> corner{{10, 10, 10}, {11, 11, 11}};
  clustering.run(corner);
  EXPECT_EQ(clustering.cluster_count(), 1);
  const std::vector<VoxelKey> gap{{10, 10, 10}, {12, 10, 10}, {0, 0, 0}};
  clustering.run(gap);
  EXPECT_EQ(clustering.cluster_count(), 3);
  EXPECT_EQ(clustering.cluster(0)[0], 0);  // numbered by first voxel
  clustering.run({});
  EXPECT_EQ(clustering.cluster_count(), 0);
}

}  // namespace
}  // namespace veer::perception
