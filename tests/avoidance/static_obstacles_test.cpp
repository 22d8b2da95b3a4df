#include "veer/avoidance/static_obstacles.hpp"

#include <gtest/gtest.h>

#include <random>

#include "veer/error.hpp"
#include "veer/geometry/distance.hpp"

namespace veer::avoidance {
namespace {

using Eigen::Vector3d;

double distance(const geometry::PlacedShape& a, const geometry::PlacedShape& b) {
  geometry::DistanceCache cache;
  return geometry::distance(a, b, geometry::DistanceOptions{}, cache).distance;
}

geometry::PlacedShape point(const Vector3d& p) {
  geometry::PlacedShape s{geometry::Sphere{1e-9}};
  s.X_WS.translation() = p;
  return s;
}

// Closed form: distance from p to the box of half extents h centred at the origin of its own frame.
double box_distance(const Eigen::Isometry3d& X_WB, const Vector3d& h, const Vector3d& p_W) {
  const Vector3d p = X_WB.inverse() * p_W;
  const Vector3d outside = (p.cwiseAbs() - h).cwiseMax(0.0);
  return outside.norm();
}

TEST(StaticObstacles, BoxesAreExact) {
  const std::uint32_t seed = 3;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  geometry::PlacedShape box{geometry::Box::from_size(Vector3d(0.6, 0.3, 0.1))};
  box.X_WS = Eigen::Translation3d(0.5, -0.2, 0.1) * Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized());
  const perception::ObstacleSet set = static_obstacle_set(std::span(&box, 1));
  ASSERT_EQ(set.obstacles.size(), 1u);
  EXPECT_EQ(set.status, perception::FrameStatus::kOk);
  EXPECT_EQ(set.obstacles[0].hull_W.vertex_count(), 8);
  const geometry::PlacedShape hull{set.obstacles[0].hull_W};
  for (int i = 0; i < 200; ++i) {
    const Vector3d p(u(rng), u(rng), u(rng));
    const double expected = box_distance(box.X_WS, Vector3d(0.3, 0.15, 0.05), p);
    if (expected < 1e-3) continue;  // inside or on the surface: distance() reports penetration, not compared
    EXPECT_NEAR(distance(point(p), hull) + 1e-9, expected, 1e-7) << "seed " << seed << " sample " << i;
    EXPECT_TRUE(set.obstacles[0].aabb_W.contains(box.X_WS.translation()));
  }
}

TEST(StaticObstacles, CurvedShapesAreContainedInTheirBox) {
  const std::uint32_t seed = 5;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<geometry::PlacedShape> shapes = {
      {geometry::Sphere{0.2}}, {geometry::Capsule{0.05, 0.4}}, {geometry::Cylinder{0.1, 0.3}}};
  shapes[1].X_WS = Eigen::Translation3d(0.3, 0.0, 0.0) * Eigen::AngleAxisd(1.0, Vector3d::UnitY());
  shapes[2].X_WS.translation() = Vector3d(-0.4, 0.2, 0.1);
  shapes[2].margin = 0.02;
  const perception::ObstacleSet set = static_obstacle_set(shapes);
  ASSERT_EQ(set.obstacles.size(), shapes.size());
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const geometry::PlacedShape hull{set.obstacles[k].hull_W};
    for (int i = 0; i < 300; ++i) {
      const Vector3d p(u(rng), u(rng), u(rng));
      // Containment: the box is never farther from a point than the shape is.
      EXPECT_LE(std::max(0.0, distance(point(p), hull)), std::max(0.0, distance(point(p), shapes[k])) + 1e-7)
          << "seed " << seed << " shape " << k << " sample " << i;
    }
  }
}

TEST(StaticObstacles, InvalidShapesNameTheirIndex) {
  std::vector<geometry::PlacedShape> shapes = {{geometry::Sphere{0.1}}, {geometry::Sphere{-1.0}}};
  try {
    (void)static_obstacle_set(shapes);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("static scene shape 1"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(static_obstacle_set({}).obstacles.empty());
}

}  // namespace
}  // namespace veer::avoidance
