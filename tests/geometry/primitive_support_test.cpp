// Support maps checked against brute force: the support point must lie on the shape and no
// sampled point of the shape may reach further in the query direction.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "veer/geometry/box.hpp"
#include "veer/geometry/capsule.hpp"
#include "veer/geometry/cylinder.hpp"
#include "veer/geometry/sphere.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry {
namespace {

constexpr unsigned kSeed = 20261212;

std::vector<Eigen::Vector3d> random_directions(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> dirs;
  for (int i = 0; i < n; ++i) dirs.emplace_back(g(rng), g(rng), g(rng));
  return dirs;
}

// Dense samples of a cylinder's two rims (its support set for any direction not along z).
std::vector<Eigen::Vector3d> cylinder_rims(const Cylinder& c, int n) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    for (double z : {-0.5 * c.length, 0.5 * c.length}) {
      pts.emplace_back(c.radius * std::cos(a), c.radius * std::sin(a), z);
    }
  }
  return pts;
}

TEST(SphereSupport, IsRadiusAlongDirection) {
  const Sphere s{0.3};
  for (const auto& d : random_directions(100, kSeed)) {
    const Eigen::Vector3d p = s.support(d);
    EXPECT_NEAR(p.norm(), 0.3, 1e-15) << "seed " << kSeed;
    EXPECT_NEAR(p.dot(d) / d.norm(), 0.3, 1e-15) << "seed " << kSeed;
  }
  EXPECT_NEAR(s.support(Eigen::Vector3d::Zero()).norm(), 0.3, 1e-15);
}

TEST(CapsuleSupport, IsCapCentrePlusRadius) {
  const Capsule c{0.05, 0.4};
  for (const auto& d : random_directions(100, kSeed)) {
    const Eigen::Vector3d cap(0.0, 0.0, d.z() >= 0 ? 0.2 : -0.2);
    const Eigen::Vector3d p = c.support(d);
    EXPECT_NEAR((p - cap).norm(), 0.05, 1e-15) << "seed " << kSeed;
    EXPECT_NEAR(p.dot(d), cap.dot(d) + 0.05 * d.norm(), 1e-14) << "seed " << kSeed;
  }
}

TEST(CylinderSupport, NoRimPointReachesFurther) {
  const Cylinder c{0.06, 0.35};
  const auto rims = cylinder_rims(c, 3600);
  for (const auto& d : random_directions(200, kSeed)) {
    const Eigen::Vector3d p = c.support(d);
    EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.06, 1e-15);
    EXPECT_NEAR(std::abs(p.z()), 0.175, 1e-15);
    double best = -1e9;
    for (const auto& q : rims) best = std::max(best, q.dot(d));
    EXPECT_GE(p.dot(d), best - 1e-15) << "seed " << kSeed;
    EXPECT_LE(p.dot(d), best + 0.06 * d.norm() * 1e-6) << "seed " << kSeed;  // rim sampling gap
  }
}

TEST(CylinderSupport, AlongAxisGivesDiscCentre) {
  const Cylinder c{0.06, 0.35};
  EXPECT_TRUE(c.support({0, 0, 1}).isApprox(Eigen::Vector3d(0, 0, 0.175)));
  EXPECT_TRUE(c.support({0, 0, -2}).isApprox(Eigen::Vector3d(0, 0, -0.175)));
}

TEST(BoxSupport, IsFarthestCorner) {
  const Box b = Box::from_size({0.2, 0.4, 0.6});
  for (const auto& d : random_directions(100, kSeed)) {
    const Eigen::Vector3d p = b.support(d);
    double best = -1e9;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1 ? 0.1 : -0.1), (k & 2 ? 0.2 : -0.2), (k & 4 ? 0.3 : -0.3));
      best = std::max(best, corner.dot(d));
    }
    EXPECT_DOUBLE_EQ(p.dot(d), best) << "seed " << kSeed;
  }
}

TEST(SupportMapSpine, IsTheAxisOfTheCoreLengthwise) {
  // Capsule and cylinder: the axis between the end-cap / end-disc centres; sphere: its centre.
  const Spine capsule = support_map(Capsule{0.05, 0.4}).spine();
  EXPECT_EQ(capsule.a, Eigen::Vector3d(0, 0, -0.2));
  EXPECT_EQ(capsule.b, Eigen::Vector3d(0, 0, 0.2));
  const Spine cylinder = support_map(Cylinder{0.06, 0.35}).spine();
  EXPECT_EQ(cylinder.a, Eigen::Vector3d(0, 0, -0.175));
  EXPECT_EQ(cylinder.b, Eigen::Vector3d(0, 0, 0.175));
  const Spine sphere = support_map(Sphere{0.1}).spine();
  EXPECT_EQ(sphere.a, sphere.b);
  EXPECT_EQ(sphere.a, Eigen::Vector3d::Zero());
  // Box: along the longest side, less half the middle side at each end (0.3 - 0.2 = 0.1 m along y).
  const Spine box = support_map(Box::from_size({0.2, 0.6, 0.4})).spine();
  EXPECT_TRUE(box.a.isApprox(Eigen::Vector3d(0, -0.1, 0)));
  EXPECT_TRUE(box.b.isApprox(Eigen::Vector3d(0, 0.1, 0)));
  const Spine cube = support_map(Box::from_size({0.3, 0.3, 0.3})).spine();
  EXPECT_EQ(cube.a, Eigen::Vector3d::Zero());
  EXPECT_EQ(cube.b, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace veer::geometry
