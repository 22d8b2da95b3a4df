#include "veer/sim/ground_truth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "veer/sim/scene.hpp"

namespace veer::sim {
namespace {

using Eigen::Vector3d;

// Closed form: distance from a point (cylinder frame: axis z, centred) to a solid cylinder.
double point_to_cylinder(const Vector3d& p, double radius, double length) {
  const double radial = std::max(0.0, std::hypot(p.x(), p.y()) - radius);
  const double axial = std::max(0.0, std::abs(p.z()) - 0.5 * length);
  return std::hypot(radial, axial);
}

// Distance between a capsule (segment a-b, radius r) and a cylinder, when they are apart: the distance from the
// segment to the cylinder minus r. The point-to-cylinder distance is convex along the segment (distance to a
// convex set), so a ternary search finds its minimum to machine precision.
double capsule_to_cylinder(const Vector3d& a, const Vector3d& b, double r, const Eigen::Isometry3d& X_WC, double radius,
                           double length) {
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  const auto f = [&](double s) { return point_to_cylinder(X_CW * (a + s * (b - a)), radius, length); };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    (f(m1) < f(m2) ? hi : lo) = f(m1) < f(m2) ? m2 : m1;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))}) - r;
}

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = Vector3d(u(rng), u(rng), u(rng)) * 0.3;
  return X;
}

TEST(ClearanceMeter, MatchesTheClosedFormForCapsulesAgainstCylinders) {
  const unsigned seed = 20261212;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // One pair of shapes (a link cylinder, a forearm capsule) in random poses: the meter warm-starts each query
  // from the previous one, as in a run.
  const double radius = 0.06, length = 0.27, r = 0.045;
  const Vector3d axis(0.0, 0.0, 0.3);
  ClearanceMeter meter;
  int separated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Isometry3d X_WC = random_pose(rng);
    const Eigen::Isometry3d X_WO = random_pose(rng);
    const Vector3d a = 0.5 * Vector3d(u(rng), u(rng), u(rng));
    const Vector3d b = a + X_WO.linear() * axis;
    const double expected = capsule_to_cylinder(a, b, r, X_WC, radius, length);
    if (expected <= 1e-3) continue;  // the closed form covers separated pairs
    ++separated;
    const std::vector<geometry::PlacedShape> arm = {{geometry::Cylinder{radius, length}, X_WC, 0.0}};
    const std::vector<geometry::PlacedShape> obstacles = {capsule_between(a, b, r, "capsule")};
    const TrueClearance c = meter.measure(arm, obstacles);  // warm-started from the previous trial's pair
    EXPECT_NEAR(c.distance, expected, 1e-7) << "seed " << seed << " trial " << trial;
    EXPECT_TRUE(c.exact);
    EXPECT_EQ(c.arm_shape, 0);
    EXPECT_EQ(c.other, 0);
  }
  // The random set must be mostly separated pairs to mean something.
  EXPECT_GT(separated, 150) << "seed " << seed;
}

TEST(ClearanceMeter, ReportsPenetrationDepthAsNegativeDistance) {
  // A capsule parallel to a cylinder's axis, overlapping its side by 0.02 m: depth R + r - axis distance.
  const std::vector<geometry::PlacedShape> arm = {{geometry::Cylinder{0.06, 0.4}, Eigen::Isometry3d::Identity(), 0.0}};
  const std::vector<geometry::PlacedShape> obstacles = {
      capsule_between(Vector3d(0.085, 0, -0.1), Vector3d(0.085, 0, 0.1), 0.045, "capsule")};
  ClearanceMeter meter;
  const TrueClearance c = meter.measure(arm, obstacles);
  EXPECT_NEAR(c.distance, -0.02, 1e-7);
}

TEST(ClearanceMeter, TakesTheClosestOfAllPairs) {
  const std::vector<geometry::PlacedShape> arm = {
      {geometry::Sphere{0.1}, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0)), 0.0},
      {geometry::Sphere{0.1}, Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)), 0.0}};
  const std::vector<geometry::PlacedShape> others = {
      {geometry::Sphere{0.05}, Eigen::Isometry3d(Eigen::Translation3d(0, 2, 0)), 0.0},
      {geometry::Sphere{0.05}, Eigen::Isometry3d(Eigen::Translation3d(1.5, 0, 0)), 0.0}};
  ClearanceMeter meter;
  const TrueClearance c = meter.measure(arm, others);
  EXPECT_NEAR(c.distance, 0.35, 1e-9);
  EXPECT_EQ(c.arm_shape, 1);
  EXPECT_EQ(c.other, 1);
  EXPECT_TRUE(std::isinf(meter.measure(arm, {}).distance));
}

TEST(MeetsBox, IsTrueExactlyWhenTheShapeTouchesTheBox) {
  const Eigen::AlignedBox3d box(Vector3d(0, 0, 0), Vector3d(1, 1, 1));
  const auto sphere_at = [](double x) {
    return geometry::PlacedShape{geometry::Sphere{0.1}, Eigen::Isometry3d(Eigen::Translation3d(x, 0.5, 0.5)), 0.0};
  };
  EXPECT_TRUE(meets_box(sphere_at(0.5), box));
  EXPECT_TRUE(meets_box(sphere_at(1.09), box));
  EXPECT_FALSE(meets_box(sphere_at(1.11), box));
  EXPECT_FALSE(meets_box(sphere_at(-0.2), box));
}

TEST(LatencyTracker, MeasuresFromTheTruthChangeToThePipelineCatchingUp) {
  LatencyTracker tracker;
  tracker.observe_truth(0.0, false);
  tracker.observe_perception(0.0, false);
  tracker.observe_truth(0.5, true);         // enters
  tracker.observe_perception(0.53, false);  // not yet seen
  tracker.observe_perception(0.57, true);   // seen: 0.07 s
  tracker.observe_truth(1.0, true);
  tracker.observe_truth(2.0, false);       // leaves
  tracker.observe_perception(2.03, true);  // still shown
  tracker.observe_perception(2.2, false);  // dropped: 0.2 s
  ASSERT_EQ(tracker.appear_events().size(), 1u);
  ASSERT_EQ(tracker.clear_events().size(), 1u);
  EXPECT_NEAR(tracker.appear_events()[0].latency_s(), 0.07, 1e-12);
  EXPECT_NEAR(tracker.clear_events()[0].latency_s(), 0.2, 1e-12);
  // A visit the pipeline never saw is interrupted, not a latency.
  tracker.observe_truth(3.0, true);
  tracker.observe_truth(3.1, false);
  ASSERT_EQ(tracker.appear_events().size(), 2u);
  EXPECT_TRUE(tracker.appear_events()[1].interrupted);
  EXPECT_TRUE(std::isnan(tracker.appear_events()[1].t_perceived_s));
}

}  // namespace
}  // namespace veer::sim
