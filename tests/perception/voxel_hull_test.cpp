// The voxel hull is conservative (contains every corner of every voxel cube), tight (its vertices
// are voxel corners) and unchanged by inner-voxel deletion.
#include "veer/perception/voxel_hull.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "veer/error.hpp"

#include "veer/perception/convex_hull.hpp"
#include "veer/perception/inner_voxel_deletion.hpp"
#include "voxel_hull_candidates.hpp"
#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

constexpr double kRes = 0.01;

void expect_contains_every_cube(const geometry::ConvexPolytope& hull, const std::vector<VoxelKey>& voxels,
                                unsigned seed) {
  const auto v = hull.vertices();
  ASSERT_FALSE(hull.triangles().empty());
  for (const auto& t : hull.triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    for (const VoxelKey& k : voxels) {
      const Eigen::Vector3d c = voxel_centre(k, kRes);
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d p =
            c + 0.5 * kRes * Eigen::Vector3d((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
        ASSERT_LE(n.dot(p - v[t[0]]), 1e-12) << "seed " << seed;
      }
    }
  }
}

std::vector<Eigen::Vector3d> sorted_vertices(const geometry::ConvexPolytope& hull) {
  std::vector<Eigen::Vector3d> v(hull.vertices().begin(), hull.vertices().end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return v;
}

TEST(VoxelHull, ContainsEveryVoxelCubeAndIsIdenticalWithInnerDeletion) {
  InnerVoxelDeletion fast;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const auto voxels = test::random_blob(seed, 3);
    int all_points = 0;
    const auto full = voxel_hull(voxels, kRes, &all_points);
    std::vector<VoxelKey> reduced;
    fast.run(voxels, reduced);
    int reduced_points = 0;
    const auto hull = voxel_hull(reduced, kRes, &reduced_points);
    // Far fewer points than the 8 corners of every voxel reach QuickHull.
    EXPECT_LT(all_points, static_cast<int>(voxels.size())) << "seed " << seed;
    EXPECT_GE(reduced_points, 8) << "seed " << seed;
    expect_contains_every_cube(hull, voxels, seed);
    const auto a = sorted_vertices(full);
    const auto b = sorted_vertices(hull);
    ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "seed " << seed;
    // Same vertices, so the same solid; the volume is summed over QuickHull's triangulation of the
    // (coplanar, lattice) faces, which may split a face differently for a different input.
    EXPECT_NEAR(full.volume(), hull.volume(), 1e-12 * full.volume()) << "seed " << seed;
    // Tight: every vertex is a voxel corner (a multiple of the resolution).
    for (const auto& p : b) {
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i] / kRes, std::round(p[i] / kRes), 1e-9);
    }
  }
}

// Reference: QuickHull of all 8 corners of every voxel, in voxel units.
geometry::ConvexPolytope all_corner_hull(const std::vector<VoxelKey>& voxels) {
  std::vector<Eigen::Vector3d> corners;
  for (const VoxelKey& k : voxels) {
    for (int s = 0; s < 8; ++s) {
      corners.emplace_back(k.x - kVoxelKeyOffset + (s & 1), k.y - kVoxelKeyOffset + ((s >> 1) & 1),
                           k.z - kVoxelKeyOffset + ((s >> 2) & 1));
    }
  }
  return convex_hull(corners);
}

// Sparse random voxels (not one connected blob) and random blobs: the candidate corners contain
// every vertex of the all-corner hull, and the voxel hull equals it (same vertices, same volume).
TEST(VoxelHull, EqualsTheHullOfAllCubeCorners) {
  for (unsigned seed = 11; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::vector<VoxelKey> voxels;
    if (seed % 2 == 0) {
      voxels = test::random_blob(seed, 1 + static_cast<int>(seed % 4));
    } else {
      const int spread = 1 + static_cast<int>(seed % 7);
      std::uniform_int_distribution<int> d(-spread, spread);
      const int n = 1 + static_cast<int>(rng() % 40);
      for (int i = 0; i < n; ++i) {
        voxels.push_back({static_cast<std::uint16_t>(32768 + d(rng)), static_cast<std::uint16_t>(32768 + d(rng)),
                          static_cast<std::uint16_t>(32768 + d(rng))});
      }
      voxels = test::sorted(voxels);
      voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
    }
    const auto reference = all_corner_hull(voxels);
    std::vector<Eigen::Vector3d> candidates;
    voxel_hull_candidates(voxels, candidates);
    for (const auto& v : reference.vertices()) {
      EXPECT_NE(std::find(candidates.begin(), candidates.end(), v), candidates.end())
          << "seed " << seed << ": hull vertex " << v.transpose() << " is not a candidate";
    }
    const auto hull = voxel_hull(voxels, kRes);
    const auto a = sorted_vertices(reference);
    const auto b = sorted_vertices(hull);
    ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(kRes * a[i], b[i]) << "seed " << seed;
    EXPECT_NEAR(hull.volume(), kRes * kRes * kRes * reference.volume(), 1e-15) << "seed " << seed;
    expect_contains_every_cube(hull, voxels, seed);
  }
}

// The two candidate searches (grids and a bitmap over the bounding box, or sorting) give the same
// corners in the same order, on blobs and on sparse sets spread wide enough that the automatic
// choice sorts; and the sorted search's hull is the all-corner hull there too.
TEST(VoxelHull, DenseAndSortedCandidateSearchesAgree) {
  for (unsigned seed = 41; seed <= 64; ++seed) {
    std::mt19937 rng(seed);
    std::vector<VoxelKey> voxels;
    if (seed % 2 == 0) {
      voxels = test::random_blob(seed, 1 + static_cast<int>(seed % 4));
    } else {
      const int spread = 5 + static_cast<int>(seed % 5) * 60;
      std::uniform_int_distribution<int> d(-spread, spread);
      const int n = 1 + static_cast<int>(rng() % 60);
      for (int i = 0; i < n; ++i) {
        voxels.push_back({static_cast<std::uint16_t>(32768 + d(rng)), static_cast<std::uint16_t>(32768 + d(rng)),
                          static_cast<std::uint16_t>(32768 + d(rng))});
      }
      voxels = test::sorted(voxels);
      voxels.erase(std::unique(voxels.begin(), voxels.end()), voxels.end());
      std::shuffle(voxels.begin(), voxels.end(), rng);
    }
    std::vector<Eigen::Vector3d> dense;
    std::vector<Eigen::Vector3d> sorted;
    const int kept_dense = detail::voxel_hull_candidates(voxels, dense, detail::CandidateSearch::kDense);
    const int kept_sorted = detail::voxel_hull_candidates(voxels, sorted, detail::CandidateSearch::kSorted);
    EXPECT_EQ(kept_dense, kept_sorted) << "seed " << seed;
    ASSERT_EQ(dense.size(), sorted.size()) << "seed " << seed;
    for (std::size_t i = 0; i < dense.size(); ++i) EXPECT_EQ(dense[i], sorted[i]) << "seed " << seed;
    const auto reference = all_corner_hull(voxels);
    const auto hull = voxel_hull(voxels, kRes);
    const auto a = sorted_vertices(reference);
    const auto b = sorted_vertices(hull);
    ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(kRes * a[i], b[i]) << "seed " << seed;
    expect_contains_every_cube(hull, voxels, seed);
  }
}

TEST(VoxelHull, DegenerateClustersGiveTheirBoundingBoxes) {
  const VoxelKey k{32768, 32768, 32768};
  const auto cube = voxel_hull(std::vector<VoxelKey>{k}, kRes);
  EXPECT_EQ(cube.vertex_count(), 8);
  EXPECT_NEAR(cube.volume(), kRes * kRes * kRes, 1e-18);
  std::vector<VoxelKey> line;
  for (int i = 0; i < 10; ++i) line.push_back({std::uint16_t(32768 + i), 32768, 32768});
  EXPECT_NEAR(voxel_hull(line, kRes).volume(), 10 * kRes * kRes * kRes, 1e-17);
  std::vector<VoxelKey> plane;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) plane.push_back({std::uint16_t(32760 + i), std::uint16_t(32770 + j), 40000});
  const auto slab = voxel_hull(plane, kRes);
  EXPECT_EQ(slab.vertex_count(), 8);
  // The slab lies 72 m up: its volume, summed over the triangles from the origin, is exact only to
  // rounding relative to that distance.
  EXPECT_NEAR(slab.volume(), 12 * kRes * kRes * kRes, 1e-9 * 12 * kRes * kRes * kRes);
  expect_contains_every_cube(slab, plane, 0);
  // A diagonal line: a true 3-D hull, not a box, but still containing every cube.
  std::vector<VoxelKey> diagonal;
  for (int i = 0; i < 6; ++i)
    diagonal.push_back({std::uint16_t(100 + i), std::uint16_t(100 + i), std::uint16_t(100 + i)});
  expect_contains_every_cube(voxel_hull(diagonal, kRes), diagonal, 0);
  EXPECT_THROW((void)voxel_hull({}, kRes), InputError);
}

// The per-frame form gives voxel_hull()'s hull, or nothing where voxel_hull() throws.
TEST(VoxelHull, TryVoxelHullGivesTheSameHullOrNothing) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const std::vector<VoxelKey> voxels = test::random_blob(seed, 3);
    for (const HullMethod method : {HullMethod::kExact, HullMethod::kQhull}) {
      const auto hull = try_voxel_hull(voxels, kRes, method);
      ASSERT_TRUE(hull.has_value()) << "seed " << seed;
      const auto reference = voxel_hull(voxels, kRes, nullptr, method);
      const auto a = hull->vertices();
      const auto b = reference.vertices();
      ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "seed " << seed;
      EXPECT_EQ(hull->triangles().size(), reference.triangles().size()) << "seed " << seed;
    }
  }
  EXPECT_FALSE(try_voxel_hull({}, kRes).has_value());
}

// The stand-in hull of a cluster whose QuickHull failed: its box, closed and outward.
TEST(VoxelHull, BoxHullIsTheBoxItself) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(0.4, 0.5, 0.35));
  const geometry::ConvexPolytope hull = box_hull(box);
  EXPECT_EQ(hull.vertex_count(), 8);
  EXPECT_EQ(hull.triangles().size(), 12u);
  EXPECT_NEAR(hull.volume(), box.volume(), 1e-15);
  const auto v = hull.vertices();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    EXPECT_TRUE(std::find(v.begin(), v.end(), corner) != v.end());
  }
  // Every face's outward normal points away from the centre.
  for (const auto& t : hull.triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    EXPECT_GT(n.dot(v[t[0]] - box.center()), 0.0);
  }
}

}  // namespace
}  // namespace veer::perception
