// The self filter's point test against the exact point-to-shape distance of every padded shape.
#include "veer/perception/shape_filter.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "support/synthetic_scene.hpp"

namespace veer::perception {
namespace {

constexpr unsigned kSeed = 51;

bool inside_any(const std::vector<geometry::PlacedShape>& shapes, const Eigen::Vector3d& p_W, double padding) {
  for (const auto& s : shapes) {
    if (geometry::contains_point(s, p_W, padding)) return true;
  }
  return false;
}

std::vector<geometry::PlacedShape> random_shapes(std::mt19937& rng) {
  std::uniform_real_distribution<double> size(0.05, 0.3);
  std::uniform_real_distribution<double> at(-0.5, 0.5);
  auto pose = [&] {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    X.translation() = Eigen::Vector3d(at(rng), at(rng), at(rng));
    return X;
  };
  const geometry::ConvexPolytope tetra({{0, 0, 0}, {0.2, 0, 0}, {0, 0.2, 0}, {0, 0, 0.2}},
                                       {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  return {{geometry::Sphere{size(rng)}, pose()},
          {geometry::Capsule{size(rng), size(rng)}, pose()},
          {geometry::Cylinder{size(rng), size(rng)}, pose()},
          {geometry::Box{Eigen::Vector3d(size(rng), size(rng), size(rng))}, pose()},
          {tetra, pose()}};
}

TEST(ShapeFilter, ContainsExactlyThePointsWithinThePaddingOfAShape) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> at(-1.0, 1.0);
  ShapeFilter filter;
  EXPECT_FALSE(filter.contains(Eigen::Vector3d::Zero()));  // no shapes
  long inside = 0;
  long total = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<geometry::PlacedShape> shapes = random_shapes(rng);
    const double padding = trial % 2 == 0 ? 0.0 : 0.05;
    filter.assign(shapes, padding);  // replaces the previous trial's shapes
    ASSERT_EQ(filter.size(), shapes.size());
    for (int i = 0; i < 5000; ++i) {
      const Eigen::Vector3d p(at(rng), at(rng), at(rng));
      const bool expected = inside_any(shapes, p, padding);
      ASSERT_EQ(filter.contains(p), expected) << "seed " << kSeed << " trial " << trial << " at " << p.transpose();
      inside += expected;
      ++total;
    }
  }
  // A representative mix of points inside and outside.
  EXPECT_GT(inside, total / 50);
  EXPECT_LT(inside, total / 2);
}

// The robot of the synthetic cell: points on its padded links are inside, the person's are not.
TEST(ShapeFilter, RobotLinksAreFilteredWithTheirPadding) {
  const test::SyntheticScene scene = test::make_scene(test::Body::kTwoArms);
  ShapeFilter filter;
  filter.assign(scene.robot, 0.03);
  for (const auto& link : scene.robot) {
    const Eigen::Vector3d centre = link.X_WS.translation();
    EXPECT_TRUE(filter.contains(centre));
  }
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> at(-1.0, 1.5);
  long inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(at(rng), at(rng), at(rng));
    const bool expected = inside_any(scene.robot, p, 0.03);
    ASSERT_EQ(filter.contains(p), expected) << p.transpose();
    inside += expected;
  }
  EXPECT_GT(inside, 0);
  filter.assign({}, 0.03);
  EXPECT_FALSE(filter.contains(scene.robot.front().X_WS.translation()));
}

}  // namespace
}  // namespace veer::perception
