// The signed-volume sub-algorithm checked by the optimality condition of a closest point: v is the
// point of conv(W) closest to the origin iff v lies in conv(W) and v·(w - v) >= 0 for every w in W.
#include "veer/geometry/detail/simplex.hpp"

#include <gtest/gtest.h>

#include <random>

namespace veer::geometry::detail {
namespace {

void expect_closest(const std::array<Eigen::Vector3d, 4>& w, int count, const SimplexSolution& s, unsigned seed) {
  ASSERT_GE(s.count, 1);
  ASSERT_LE(s.count, count);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  double sum = 0.0;
  for (int k = 0; k < s.count; ++k) {
    EXPECT_GE(s.lambda[k], -1e-12) << "seed " << seed;
    v += s.lambda[k] * w[s.index[k]];
    sum += s.lambda[k];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12) << "seed " << seed;
  EXPECT_LT((v - s.v).norm(), 1e-12) << "seed " << seed;
  for (int k = 0; k < count; ++k) EXPECT_GE(s.v.dot(w[k] - s.v), -1e-12) << "seed " << seed << " vertex " << k;
}

TEST(Simplex, ClosestPointIsOptimalForRandomSimplices) {
  for (unsigned seed = 0; seed < 2000; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int count = 1 + static_cast<int>(seed % 4);
    std::array<Eigen::Vector3d, 4> w;
    for (auto& p : w) p = Eigen::Vector3d(u(rng), u(rng), u(rng));
    expect_closest(w, count, closest_point_to_origin(w, count), seed);
  }
}

// GJK's call: the newest point w[count-1] lies strictly on the origin's side of the previous
// simplex's closest point v (v·w < v·v), and the shortcut that skips the previous facet must still
// find the closest point of the whole simplex.
TEST(Simplex, NewestLastShortcutKeepsTheClosestPoint) {
  int checked = 0;
  for (unsigned seed = 0; seed < 4000; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int count = 2 + static_cast<int>(seed % 3);
    std::array<Eigen::Vector3d, 4> w;
    for (auto& p : w) p = Eigen::Vector3d(u(rng), u(rng), u(rng)) + Eigen::Vector3d(0.0, 0.0, 0.5);
    const Eigen::Vector3d v = closest_point_to_origin(w, count - 1).v;
    if (!(w[count - 1].dot(v) < v.squaredNorm() - 1e-9)) continue;  // precondition not met: not GJK's case
    ++checked;
    expect_closest(w, count, closest_point_to_origin(w, count, true), seed);
  }
  EXPECT_GT(checked, 1000);
}

TEST(Simplex, OriginInsideTetrahedronKeepsAllFour) {
  const std::array<Eigen::Vector3d, 4> w = {Eigen::Vector3d(1, 0, -0.5), Eigen::Vector3d(-1, 1, -0.5),
                                            Eigen::Vector3d(-1, -1, -0.5), Eigen::Vector3d(0, 0, 1)};
  const SimplexSolution s = closest_point_to_origin(w, 4);
  EXPECT_EQ(s.count, 4);
  EXPECT_LT(s.v.norm(), 1e-15);
}

TEST(Simplex, DegenerateSimplicesFallBackToTheirEdges) {
  // Repeated, collinear and coplanar points, some of them around the origin.
  const std::array<std::array<Eigen::Vector3d, 4>, 4> cases = {{
      {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, 1, 0)},
      {Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(2, 2, 0), Eigen::Vector3d(3, 3, 0), Eigen::Vector3d(-1, 2, 0)},
      {Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(-1, -1, 1), Eigen::Vector3d(2, 2, 1)},
      {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(0, 0, 0)},
  }};
  for (std::size_t c = 0; c < cases.size(); ++c) {
    for (int count = 1; count <= 4; ++count) {
      expect_closest(cases[c], count, closest_point_to_origin(cases[c], count), static_cast<unsigned>(c));
    }
  }
  EXPECT_NEAR(closest_point_to_origin(cases[2], 3).v.norm(), 1.0, 1e-15);  // origin under the triangle
}

}  // namespace
}  // namespace veer::geometry::detail
