// The cylinder step's exact sub-problems checked against dense brute-force scans of the rim and of
// the lateral surface.
#include "veer/geometry/rim_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "reference.hpp"

namespace veer::geometry {
namespace {

using Eigen::Vector3d;
using Points = std::array<Vector3d, 4>;

// Distance from p to the hull of q[0 .. count) (vertex, segment or triangle), by the reference
// formulas (no simplex code).
double feature_distance(const Vector3d& p, const Points& q, int count) {
  if (count == 1) return (p - q[0]).norm();
  if (count == 2) return test::point_segment_distance(p, q[0], q[1]);
  return test::point_triangle_distance(p, q[0], q[1], q[2]);
}

// Smallest value of a function of an angle that is smooth near its minimum: a scan of `steps`
// angles, then `refinements` ternary-search steps within the best cell.
template <typename F>
double min_over_angle(F&& f, int steps, int refinements) {
  const double cell = 2.0 * std::numbers::pi / steps;
  int best = 0;
  double best_d = INFINITY;
  for (int k = 0; k < steps; ++k) {
    const double d = f(k * cell);
    if (d < best_d) best_d = d, best = k;
  }
  double lo = (best - 1) * cell;
  double hi = (best + 1) * cell;
  for (int k = 0; k < refinements; ++k) {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    if (f(m1) < f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min(best_d, f(0.5 * (lo + hi)));
}

// Smallest distance from the rim circle to the feature: 20000 angles, then a ternary search.
double brute_rim_distance(double r, double z, const Points& q, int count) {
  return min_over_angle(
      [&](double t) {
        return feature_distance({r * std::cos(t), r * std::sin(t), z}, q, count);
      },
      20000, 100);
}

// A vertex, edge or triangle beyond the cylinder: `count` points whose projection on a random
// horizontal direction u (at angle phi) is beyond the radius, at heights within `z_span`.
Points feature_beyond(std::mt19937& rng, double r, int count, double z_span, double& phi) {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> out(r + 0.002, r + 0.3);
  std::uniform_real_distribution<double> across(-0.15, 0.15);
  std::uniform_real_distribution<double> height(-z_span, z_span);
  phi = angle(rng);
  const Vector3d u(std::cos(phi), std::sin(phi), 0.0);
  const Vector3d t(-u.y(), u.x(), 0.0);
  Points q;
  for (int i = 0; i < count; ++i) q[i] = out(rng) * u + across(rng) * t + Vector3d(0, 0, height(rng));
  return q;
}

TEST(ClosestRimPoint, MatchesDenseAngleScan) {
  constexpr unsigned kSeed = 41;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> radius(0.02, 0.2);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  for (int k = 0; k < 150; ++k) {
    const double r = radius(rng);
    const double z = k % 2 == 0 ? 0.175 : -0.175;
    const int count = 1 + k % 3;
    double phi = 0.0;
    // Features above/below the disc's plane on the far side: the rim is the cylinder's closest part.
    Points q = feature_beyond(rng, r, count, 0.1, phi);
    for (int i = 0; i < count; ++i) q[i].z() += z + (z > 0 ? 0.1 : -0.1);
    // GJK starts the step from an estimate near the answer: the feature's direction, perturbed.
    const RimClosest rc = closest_rim_point(r, z, q, count, phi + noise(rng));
    const double expected = brute_rim_distance(r, z, q, count);
    EXPECT_NEAR(std::sqrt(rc.distance_sq), expected, 1e-10) << "seed " << kSeed << " case " << k;
    // The pair is a pair of true points: on the circle, and on the feature at the reported distance.
    EXPECT_NEAR(std::hypot(rc.p_rim.x(), rc.p_rim.y()), r, 1e-15) << "seed " << kSeed << " case " << k;
    EXPECT_EQ(rc.p_rim.z(), z);
    const Vector3d on_feature = rc.p_rim + rc.feature.v;
    EXPECT_NEAR(feature_distance(on_feature, q, count), 0.0, 1e-12) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(rc.feature.v.norm(), std::sqrt(rc.distance_sq), 1e-15);
    EXPECT_LE(rc.evaluations, 8);
  }
}

TEST(ClosestRimPoint, NeverReportsACloserPairThanExists) {
  // Arbitrary features and starts (Newton may stop early where the rim is not the closest part):
  // the pair returned is still a true pair, so its distance is never below the true minimum.
  constexpr unsigned kSeed = 42;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::uniform_real_distribution<double> start(-4.0, 4.0);
  for (int k = 0; k < 100; ++k) {
    const int count = 1 + k % 3;
    Points q;
    for (int i = 0; i < count; ++i) q[i] = Vector3d(u(rng), u(rng), u(rng));
    const RimClosest rc = closest_rim_point(0.06, 0.175, q, count, start(rng));
    EXPECT_GE(std::sqrt(rc.distance_sq), brute_rim_distance(0.06, 0.175, q, count) - 1e-12)
        << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(feature_distance(rc.p_rim + rc.feature.v, q, count), 0.0, 1e-12) << "seed " << kSeed << " case " << k;
  }
}

// Smallest distance from the lateral line at angle t (|z| <= h) to the feature, by a ternary search
// over z (the distance from a point moving along a line to a convex set is convex).
double side_line_distance(double r, double h, const Points& q, int count, double t) {
  auto at = [&](double zz) { return feature_distance({r * std::cos(t), r * std::sin(t), zz}, q, count); };
  double lo = -h;
  double hi = h;
  for (int k = 0; k < 80; ++k) {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    if (at(m1) < at(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return at(0.5 * (lo + hi));
}

// Smallest distance from the lateral surface to the feature: 2000 angles, then a ternary search.
double brute_side_distance(double r, double h, const Points& q, int count) {
  return min_over_angle([&](double t) { return side_line_distance(r, h, q, count, t); }, 2000, 60);
}

TEST(ClosestSidePoint, MatchesDenseLateralScan) {
  constexpr unsigned kSeed = 43;
  std::mt19937 rng(kSeed);
  const double r = 0.06;
  const double h = 0.175;
  int lateral = 0;
  for (int k = 0; k < 40; ++k) {
    const int count = 1 + k % 3;
    double phi = 0.0;
    // Beside the cylinder, within its height: the lateral surface is the closest part.
    const Points q = feature_beyond(rng, r, count, 0.12, phi);
    Vector3d p;
    ASSERT_TRUE(closest_side_point(r, h, q, count, p)) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), r, 1e-15);
    EXPECT_LE(std::abs(p.z()), h);
    const double expected = brute_side_distance(r, h, q, count);
    // The step's angle is the lateral surface's closest angle: the best height on its line reaches
    // the minimum. (Its own height is the projection's, exact when the closest point of the feature
    // is unique in height; GJK's simplex re-solve after the step settles the rest.)
    EXPECT_NEAR(side_line_distance(r, h, q, count, std::atan2(p.y(), p.x())), expected, 1e-10)
        << "seed " << kSeed << " case " << k;
    const double got = feature_distance(p, q, count);
    EXPECT_GE(got, expected - 1e-12) << "seed " << kSeed << " case " << k;
    lateral += got - expected < 1e-9 ? 1 : 0;
  }
  EXPECT_GT(lateral, 20);  // most features: the step's point itself is the exact closest point
}

TEST(ClosestSidePoint, RefusesAFeatureThatReachesIntoTheCrossSection) {
  const Points q = {Vector3d(0.01, 0.0, 0.5), Vector3d(0.3, 0.0, 0.5), Vector3d::Zero(), Vector3d::Zero()};
  Vector3d p;
  EXPECT_FALSE(closest_side_point(0.06, 0.175, q, 2, p));
}

}  // namespace
}  // namespace veer::geometry
