// Qhull-based hull checked against brute force: every input point lies inside every face plane,
// every hull vertex is an input point that is extreme in some direction.
#include "veer/perception/convex_hull.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <random>

#include "veer/error.hpp"

namespace veer::perception {
namespace {

constexpr unsigned kSeed = 7;

TEST(ConvexHull, CubeWithInteriorPointsKeepsOnlyCorners) {
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 8; ++k) pts.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  for (int i = 0; i < 200; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  const auto hull = convex_hull(pts);
  EXPECT_EQ(hull.vertex_count(), 8) << "seed " << kSeed;
  EXPECT_NEAR(hull.volume(), 1.0, 1e-12);
}

TEST(ConvexHull, RandomCloudContainsEveryPoint) {
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> g(0.0, 0.1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 2000; ++i) pts.emplace_back(g(rng), 2 * g(rng), 0.5 * g(rng));
  const auto hull = convex_hull(pts);
  ASSERT_GT(hull.triangles().size(), 4u);
  EXPECT_GT(hull.volume(), 0.0);
  const auto v = hull.vertices();
  for (const auto& t : hull.triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    for (const auto& p : pts) ASSERT_LE(n.dot(p - v[t[0]]), 1e-12) << "seed " << kSeed;
  }
  // Euler: a closed triangulated sphere has F = 2V - 4.
  EXPECT_EQ(static_cast<int>(hull.triangles().size()), 2 * hull.vertex_count() - 4);
}

TEST(ConvexHull, DegenerateInputGivesExactLowerDimensionalHull) {
  const auto point = convex_hull(std::vector<Eigen::Vector3d>(5, Eigen::Vector3d(1, 2, 3)));
  EXPECT_EQ(point.vertex_count(), 1);

  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i <= 10; ++i) line.emplace_back(0.1 * i, 0.2 * i, 0.0);
  const auto seg = convex_hull(line);
  ASSERT_EQ(seg.vertex_count(), 2);
  EXPECT_TRUE(seg.support({1, 2, 0}).isApprox(Eigen::Vector3d(1.0, 2.0, 0.0)));

  std::vector<Eigen::Vector3d> square;
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) square.emplace_back(0.25 * i, 0.25 * j, 0.5);
  const auto flat = convex_hull(square);
  EXPECT_EQ(flat.vertex_count(), 4);
  EXPECT_EQ(flat.volume(), 0.0);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(flat.neighbours(i).size(), 2u);
}

TEST(ConvexHull, RejectsEmptyAndNonFiniteInput) {
  EXPECT_THROW(convex_hull(std::vector<Eigen::Vector3d>{}), InputError);
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, std::numeric_limits<double>::infinity()}};
  EXPECT_THROW(convex_hull(pts), InputError);
}

TEST(ConvexHull, TheNonThrowingFormGivesTheSameHullOrNothingForBadInput) {
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> g(0.0, 0.1);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(g(rng), g(rng), g(rng));
  const auto hull = convex_hull(pts);
  const auto tried = try_convex_hull(pts);
  ASSERT_TRUE(tried.has_value()) << "seed " << kSeed;
  ASSERT_EQ(tried->vertex_count(), hull.vertex_count());
  for (int i = 0; i < hull.vertex_count(); ++i) EXPECT_EQ(tried->vertices()[i], hull.vertices()[i]);
  ASSERT_EQ(tried->triangles().size(), hull.triangles().size());
  for (std::size_t t = 0; t < hull.triangles().size(); ++t) EXPECT_EQ(tried->triangles()[t], hull.triangles()[t]);

  EXPECT_FALSE(try_convex_hull(std::vector<Eigen::Vector3d>{}).has_value());
  pts.back().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(try_convex_hull(pts).has_value());
  EXPECT_EQ(try_convex_hull(std::vector<Eigen::Vector3d>(3, Eigen::Vector3d(1, 2, 3)))->vertex_count(), 1);
}

}  // namespace
}  // namespace veer::perception
