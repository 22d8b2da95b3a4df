// Support maps checked against brute force: the support point must lie on the shape and no
// sampled point of the shape may reach further in the query direction.
#include <gtest/gtest.h>

#include <algorithm>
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

// The closest point p of a convex set X to q is the point of X with (q - p)·(x - p) <= 0 for every x
// in X (unique). A linear function's maximum over a convex set is reached at its extreme points, so
// checking them suffices: the cylinder's dense rim samples, the box's corners, the segment's ends.
template <class Core>
void expect_nearest_point(const Core& core, const std::vector<Eigen::Vector3d>& extremes, const Eigen::Vector3d& q,
                          double slack, bool inside) {
  const Eigen::Vector3d p = core.closest_point(q);
  if (inside) {
    EXPECT_EQ(p, q) << "seed " << kSeed << " q " << q.transpose();
    return;
  }
  double worst = -INFINITY;
  for (const Eigen::Vector3d& x : extremes) worst = std::max(worst, (q - p).dot(x - p));
  EXPECT_LE(worst, slack * (q - p).norm()) << "seed " << kSeed << " q " << q.transpose();
}

TEST(SupportMapClosestPoint, IsTheNearestPointOfTheCore) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const Cylinder cylinder{0.06, 0.35};
  const CylinderSupport cyl = support_map(cylinder);
  // Rim samples every 0.1 degrees: a chord misses the circle by r (1 - cos(0.05 deg)) < 3e-8 m.
  const std::vector<Eigen::Vector3d> rims = cylinder_rims(cylinder, 3600);
  const BoxSupport box = support_map(Box::from_size({0.2, 0.6, 0.4}));
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    corners.push_back(
        box.half_extents.cwiseProduct(Eigen::Vector3d(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0)));
  }
  const auto capsule = support_map(Capsule{0.05, 0.4});
  const std::vector<Eigen::Vector3d> ends{{0, 0, -0.2}, {0, 0, 0.2}};
  int inside_cylinder = 0;
  int inside_box = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const bool in_cyl = q.head<2>().norm() <= 0.06 && std::abs(q.z()) <= 0.175;
    expect_nearest_point(cyl, rims, q, 3e-8, in_cyl);
    const bool in_box = (q.cwiseAbs() - box.half_extents).maxCoeff() <= 0.0;
    expect_nearest_point(box, corners, q, 1e-15, in_box);
    expect_nearest_point(capsule, ends, q, 1e-15, false);
    inside_cylinder += in_cyl;
    inside_box += in_box;
  }
  EXPECT_GT(inside_cylinder, 0);
  EXPECT_GT(inside_box, 0);
  // On the axis, on the rim and on an end disc.
  EXPECT_EQ(cyl.closest_point({0, 0, 1}), Eigen::Vector3d(0, 0, 0.175));
  EXPECT_TRUE(cyl.closest_point({0.3, 0.4, -1}).isApprox(Eigen::Vector3d(0.036, 0.048, -0.175)));
  EXPECT_EQ(cyl.closest_point({0.03, 0, 1}), Eigen::Vector3d(0.03, 0, 0.175));
}

}  // namespace
}  // namespace veer::geometry
