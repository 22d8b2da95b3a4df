// The cylinder step's exact sub-problems checked against dense brute-force scans of the rim and of
// the lateral surface.
#include "veer/geometry/detail/cylinder_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "reference.hpp"

namespace veer::geometry::detail {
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

TEST(CylinderStepOnRim, MatchesDenseAngleScan) {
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
    const RimPair rc = cylinder_step_on_rim(r, z, q, count, phi + noise(rng));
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

TEST(CylinderStepOnRim, NeverReportsACloserPairThanExists) {
  // Arbitrary features and starts (the search may stop early where the rim is not the closest part):
  // the pair returned is still a true pair, so its distance is never below the true minimum.
  constexpr unsigned kSeed = 42;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::uniform_real_distribution<double> start(-4.0, 4.0);
  for (int k = 0; k < 100; ++k) {
    const int count = 1 + k % 3;
    Points q;
    for (int i = 0; i < count; ++i) q[i] = Vector3d(u(rng), u(rng), u(rng));
    const RimPair rc = cylinder_step_on_rim(0.06, 0.175, q, count, start(rng));
    EXPECT_GE(std::sqrt(rc.distance_sq), brute_rim_distance(0.06, 0.175, q, count) - 1e-12)
        << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(feature_distance(rc.p_rim + rc.feature.v, q, count), 0.0, 1e-12) << "seed " << kSeed << " case " << k;
  }
}

// A triangle facing an end-disc rim across a tilted plane that leaves the whole disc on one side, at
// gap `h` from the rim point deepest towards it, p* = (-r n_xy / |n_xy|, z): the closest pair is p*
// and its projection c = p* - h n (closed form) when the triangle contains c. `shift` moves the
// triangle within its plane (a large shift leaves c outside it).
Points tilted_triangle(std::mt19937& rng, double r, double z, double h, double shift, Vector3d& p_star) {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> tilt(0.2, 1.3);
  std::uniform_real_distribution<double> size(0.02, 0.2);
  const double a = angle(rng);
  const double b = tilt(rng);
  // Unit normal from the triangle towards the disc; its z sign puts the triangle beyond the end disc.
  const Vector3d n(std::sin(b) * std::cos(a), std::sin(b) * std::sin(a), (z > 0 ? -1.0 : 1.0) * std::cos(b));
  p_star = Vector3d(-r * std::cos(a), -r * std::sin(a), z);
  const Vector3d c = p_star - h * n;
  const Vector3d e1 = n.cross(Vector3d::UnitZ()).normalized();
  const Vector3d e2 = n.cross(e1);
  const double a0 = angle(rng);
  Points q;
  for (int i = 0; i < 3; ++i) {
    const double t = a0 + 2.0 * std::numbers::pi * i / 3.0;
    q[i] = c + shift * e1 + size(rng) * (std::cos(t) * e1 + std::sin(t) * e2);
  }
  q[3] = Vector3d::Zero();
  return q;
}

TEST(CylinderStepOnRim, TriangleJumpIsExactWhenTheProjectionIsInside) {
  // The warm start's triangle jump, checked directly: one evaluation, the closed-form pair.
  constexpr unsigned kSeed = 44;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> radius(0.02, 0.2);
  std::uniform_real_distribution<double> gap(1e-4, 0.1);
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  for (int k = 0; k < 60; ++k) {
    const double r = radius(rng);
    const double z = k % 2 == 0 ? 0.175 : -0.175;
    const double h = gap(rng);
    Vector3d p_star;
    const Points q = tilted_triangle(rng, r, z, h, 0.0, p_star);
    const RimPair rc = cylinder_step_on_rim(r, z, q, 3, noise(rng));
    EXPECT_EQ(rc.evaluations, 1) << "seed " << kSeed << " case " << k;
    EXPECT_EQ(rc.feature.count, 3) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(std::sqrt(rc.distance_sq), h, 1e-13) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR((rc.p_rim - p_star).norm(), 0.0, 1e-12) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(std::sqrt(rc.distance_sq), brute_rim_distance(r, z, q, 3), 1e-10) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(feature_distance(rc.p_rim + rc.feature.v, q, 3), 0.0, 1e-12) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(rc.feature.lambda[0] + rc.feature.lambda[1] + rc.feature.lambda[2], 1.0, 1e-14);
  }
}

TEST(CylinderStepOnRim, TriangleJumpFallsBackWhenTheProjectionIsOutside) {
  // The same planes with the triangle moved aside in its plane: the interior is not the answer, the
  // search continues and still finds the dense scan's minimum.
  constexpr unsigned kSeed = 45;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> gap(1e-3, 0.1);
  std::uniform_real_distribution<double> shift(0.25, 0.4);
  std::uniform_real_distribution<double> noise(-0.3, 0.3);
  int searched = 0;
  for (int k = 0; k < 60; ++k) {
    const double r = 0.06;
    const double z = k % 2 == 0 ? 0.175 : -0.175;
    const double h = gap(rng);
    Vector3d p_star;
    const Points q = tilted_triangle(rng, r, z, h, (k % 4 < 2 ? 1.0 : -1.0) * shift(rng), p_star);
    // Start near the closest rim point of the moved triangle (as GJK's estimate would be).
    const double expected = brute_rim_distance(r, z, q, 3);
    const Vector3d centre = (q[0] + q[1] + q[2]) / 3.0;
    const RimPair rc = cylinder_step_on_rim(r, z, q, 3, std::atan2(centre.y(), centre.x()) + noise(rng));
    EXPECT_GT(std::sqrt(rc.distance_sq), h) << "seed " << kSeed << " case " << k;
    EXPECT_GE(std::sqrt(rc.distance_sq), expected - 1e-12) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(feature_distance(rc.p_rim + rc.feature.v, q, 3), 0.0, 1e-12) << "seed " << kSeed << " case " << k;
    if (std::sqrt(rc.distance_sq) - expected < 1e-10) ++searched;
    EXPECT_GT(rc.evaluations, 1) << "seed " << kSeed << " case " << k;
  }
  EXPECT_GT(searched, 40);  // the search from a nearby start reaches the minimum in most cases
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

TEST(CylinderStepOnSide, MatchesDenseLateralScan) {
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
    ASSERT_TRUE(cylinder_step_on_side(r, h, q, count, p)) << "seed " << kSeed << " case " << k;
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

TEST(CylinderStepOnSide, RefusesAFeatureThatReachesIntoTheCrossSection) {
  const Points q = {Vector3d(0.01, 0.0, 0.5), Vector3d(0.3, 0.0, 0.5), Vector3d::Zero(), Vector3d::Zero()};
  Vector3d p;
  EXPECT_FALSE(cylinder_step_on_side(0.06, 0.175, q, 2, p));
}

}  // namespace
}  // namespace veer::geometry::detail
