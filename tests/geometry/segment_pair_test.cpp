#include "veer/geometry/detail/segment_pair.hpp"

#include <gtest/gtest.h>

#include <random>

namespace veer::geometry::detail {
namespace {

using Eigen::Vector3d;

// Smallest distance between two segments by a dense grid over both parameters plus a local
// refinement of the best cell: an independent reference for the closed form.
double brute_force_distance(const Vector3d& p0, const Vector3d& p1, const Vector3d& q0, const Vector3d& q1) {
  constexpr int kSteps = 200;
  double best = INFINITY;
  int best_i = 0, best_j = 0;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      const double d = ((p0 + (p1 - p0) * i / kSteps) - (q0 + (q1 - q0) * j / kSteps)).norm();
      if (d < best) best = d, best_i = i, best_j = j;
    }
  }
  // The distance is convex in (s, t): refine on a fine grid around the best coarse cell.
  for (int i = -100; i <= 100; ++i) {
    for (int j = -100; j <= 100; ++j) {
      const double s = std::clamp((best_i + i / 100.0) / kSteps, 0.0, 1.0);
      const double t = std::clamp((best_j + j / 100.0) / kSteps, 0.0, 1.0);
      best = std::min(best, ((p0 + (p1 - p0) * s) - (q0 + (q1 - q0) * t)).norm());
    }
  }
  return best;
}

// The returned points lie on their segments (collinear with the ends, between them).
void expect_on_segment(const Vector3d& x, const Vector3d& a, const Vector3d& b) {
  EXPECT_NEAR((x - a).norm() + (b - x).norm(), (b - a).norm(), 1e-12);
}

TEST(SegmentPair, RandomPairsMatchBruteForce) {
  constexpr unsigned kSeed = 51;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto point = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d p0 = point(), p1 = point(), q0 = point(), q1 = point();
    const SegmentPairClosest c = closest_points_of_segments(p0, p1, q0, q1);
    SCOPED_TRACE(testing::Message() << "seed " << kSeed << " trial " << trial);
    expect_on_segment(c.p, p0, p1);
    expect_on_segment(c.q, q0, q1);
    // The closed form is never farther than the reference, which is at most 1e-7 m above the truth.
    const double reference = brute_force_distance(p0, p1, q0, q1);
    EXPECT_LE((c.q - c.p).norm(), reference + 1e-12);
    EXPECT_GE((c.q - c.p).norm(), reference - 1e-6);
  }
}

TEST(SegmentPair, ClosedFormCases) {
  // Crossing at right angles, 1 m apart along z.
  SegmentPairClosest c = closest_points_of_segments({-1, 0, 0}, {1, 0, 0}, {0, -1, 1}, {0, 1, 1});
  EXPECT_TRUE(c.p.isApprox(Vector3d(0, 0, 0)));
  EXPECT_TRUE(c.q.isApprox(Vector3d(0, 0, 1)));
  // Parallel and overlapping: any pair of the overlap, 0.5 m apart.
  c = closest_points_of_segments({0, 0, 0}, {2, 0, 0}, {1, 0.5, 0}, {3, 0.5, 0});
  EXPECT_NEAR((c.q - c.p).norm(), 0.5, 1e-15);
  EXPECT_GE(c.p.x(), 1.0 - 1e-15);
  // Parallel and disjoint along their line: the facing ends.
  c = closest_points_of_segments({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {2, 0, 0});
  EXPECT_TRUE(c.p.isApprox(Vector3d(1, 0, 0)));
  EXPECT_TRUE(c.q.isApprox(Vector3d(2, 0, 0)));
  // Point against segment (both orders), point against point.
  c = closest_points_of_segments({0.5, 1, 0}, {0.5, 1, 0}, {0, 0, 0}, {1, 0, 0});
  EXPECT_TRUE(c.q.isApprox(Vector3d(0.5, 0, 0)));
  c = closest_points_of_segments({0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {2, 1, 0});
  EXPECT_TRUE(c.p.isApprox(Vector3d(1, 0, 0)));
  c = closest_points_of_segments({1, 2, 3}, {1, 2, 3}, {4, 5, 6}, {4, 5, 6});
  EXPECT_EQ(c.p, Vector3d(1, 2, 3));
  EXPECT_EQ(c.q, Vector3d(4, 5, 6));
  // Nearly parallel segments (1e-9 rad) keep a finite, correct answer.
  c = closest_points_of_segments({0, 0, 0}, {1, 0, 0}, {0, 0.1, 0}, {1, 0.1 + 1e-9, 0});
  EXPECT_TRUE(c.p.allFinite() && c.q.allFinite());
  EXPECT_NEAR((c.q - c.p).norm(), 0.1, 1e-9);
}

}  // namespace
}  // namespace veer::geometry::detail
