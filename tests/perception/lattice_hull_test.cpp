// The exact lattice hull against Qhull (convex_hull) on integer point sets full of coplanar and
// collinear points: the same vertices, the same volume, every point inside every face.
#include "lattice_hull.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <random>

#include "veer/perception/convex_hull.hpp"

namespace veer::perception {
namespace {

using Lattice = std::vector<std::array<int, 3>>;

std::vector<Eigen::Vector3d> sorted_vertices(const geometry::ConvexPolytope& hull) {
  std::vector<Eigen::Vector3d> v(hull.vertices().begin(), hull.vertices().end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  return v;
}

Lattice unique(Lattice points) {
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

// Same vertices as Qhull's hull, same volume, and no point above any face (exact in doubles:
// small integers).
void expect_matches_qhull(const Lattice& points, unsigned seed) {
  std::vector<Eigen::Vector3d> as_double;
  for (const auto& p : points) as_double.emplace_back(p[0], p[1], p[2]);
  const auto reference = convex_hull(as_double);
  const auto hull = detail::lattice_hull(points, 1.0);
  ASSERT_TRUE(hull.has_value()) << "seed " << seed;
  const auto a = sorted_vertices(reference);
  const auto b = sorted_vertices(*hull);
  ASSERT_EQ(a.size(), b.size()) << "seed " << seed;
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << "seed " << seed;
  EXPECT_NEAR(hull->volume(), reference.volume(), 1e-9 * reference.volume()) << "seed " << seed;
  const auto v = hull->vertices();
  for (const auto& t : hull->triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    ASSERT_GT(n.squaredNorm(), 0.0) << "seed " << seed << ": degenerate triangle";
    for (const auto& p : as_double) ASSERT_LE(n.dot(p - v[t[0]]), 0.0) << "seed " << seed;
  }
}

TEST(LatticeHull, RandomLatticeSetsMatchQhull) {
  int flat_layers = 0;
  for (unsigned seed = 1; seed <= 400; ++seed) {
    std::mt19937 rng(seed);
    const int spread = 1 + static_cast<int>(seed % 6);
    std::uniform_int_distribution<int> d(-spread, spread);
    const int n = 4 + static_cast<int>(rng() % 60);
    Lattice points;
    // Every third set has only two z layers: most points are coplanar with a face.
    for (int i = 0; i < n; ++i) points.push_back({d(rng), d(rng), seed % 3 == 0 ? d(rng) % 2 : d(rng)});
    points = unique(points);
    std::vector<Eigen::Vector3d> as_double;
    for (const auto& p : points) as_double.emplace_back(p[0], p[1], p[2]);
    if (convex_hull(as_double).triangles().empty()) {
      EXPECT_FALSE(detail::lattice_hull(points, 1.0).has_value()) << "seed " << seed << ": flat input";
      continue;
    }
    if (seed % 3 == 0) ++flat_layers;
    expect_matches_qhull(points, seed);
  }
  EXPECT_GE(flat_layers, 100);  // the two-layer sets are really tested, not skipped as flat
}

// Slabs under slanted lattice planes: whole faces of coplanar points off the axes, points inside
// faces and edges that must not become vertices.
TEST(LatticeHull, SlantedSlabsKeepOnlyExtremePoints) {
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> slope(-3, 3);
    const int a = slope(rng);
    const int b = slope(rng);
    const int c = 1 + static_cast<int>(rng() % 3);
    const int size = 3 + static_cast<int>(rng() % 8);
    Lattice points;
    for (int x = 0; x <= size; ++x) {
      for (int y = 0; y <= size; ++y) {
        const int top = (a * x + b * y) / c;
        for (int z = top - 2; z <= top; ++z) points.push_back({x, y, z});
      }
    }
    expect_matches_qhull(unique(points), seed);
  }
}

TEST(LatticeHull, ExactAtTheEdgesOfTheKeyRange) {
  // Corners of voxels at both ends of the 16-bit key range, and a thin sliver between them.
  const Lattice points = {{-32768, -32768, -32768}, {32768, 32768, 32768},
                          {32768, -32768, -32768},  {-32768, 32768, -32768},
                          {-32768, -32768, 32768},  {0, 0, 1},
                          {32767, 32767, 32768},    {1, 1, 1}};
  expect_matches_qhull(points, 0);
}

TEST(LatticeHull, FlatOrTooFewPointsGiveNothing) {
  EXPECT_FALSE(detail::lattice_hull(Lattice{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 1.0).has_value());
  EXPECT_FALSE(detail::lattice_hull(Lattice{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, 1.0).has_value());
  EXPECT_FALSE(detail::lattice_hull(Lattice{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 5, 0}}, 1.0).has_value());
  const auto cube = detail::lattice_hull(Lattice{{0, 0, 0},
                                                 {2, 0, 0},
                                                 {0, 2, 0},
                                                 {2, 2, 0},
                                                 {0, 0, 2},
                                                 {2, 0, 2},
                                                 {0, 2, 2},
                                                 {2, 2, 2},
                                                 {1, 1, 1},
                                                 {1, 0, 0},
                                                 {1, 1, 0}},
                                         0.5);
  ASSERT_TRUE(cube.has_value());
  EXPECT_EQ(cube->vertex_count(), 8);  // edge midpoint, face centre and centre are not vertices
  EXPECT_DOUBLE_EQ(cube->volume(), 1.0);
}

}  // namespace
}  // namespace veer::perception
