#include "replay_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "veer/error.hpp"
#include "veer/geometry/shape.hpp"

namespace veer::cli {
namespace {

using Eigen::Vector3d;
using nlohmann::json;

Vector3d vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The pose as a reader of the file rebuilds it: rotation given as [qx, qy, qz, qw].
Eigen::Isometry3d pose_from(const json& pose) {
  const json& r = pose["rotation"];
  const Eigen::Quaterniond q(r[3].get<double>(), r[0].get<double>(), r[1].get<double>(), r[2].get<double>());
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = vec(pose["position"]);
  return X;
}

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  X.translation() = Vector3d(u(rng), u(rng), u(rng));
  return X;
}

TEST(ReplayJson, ShapesKeepTheirSizesAndPlaceLocalPointsWhereTheWorldPoseDoes) {
  const unsigned seed = 11;
  std::mt19937 rng(seed);
  const geometry::Shape shapes[] = {geometry::Sphere{0.1}, geometry::Capsule{0.05, 0.3}, geometry::Cylinder{0.06, 0.4},
                                    geometry::Box::from_size(Vector3d(0.2, 0.4, 0.6))};
  for (int trial = 0; trial < 20; ++trial) {
    for (const auto& s : shapes) {
      const geometry::PlacedShape placed{s, random_pose(rng)};
      const json j = replay_shape(placed);
      const Eigen::Isometry3d X = pose_from(j["pose"]);
      for (const Vector3d& p_S : {Vector3d(0.3, -0.2, 0.5), Vector3d(0, 0, 1), Vector3d(-1, 0.5, 0)}) {
        EXPECT_LT((X * p_S - placed.X_WS * p_S).norm(), 1e-12) << "seed " << seed << " trial " << trial;
      }
    }
  }
  const auto at = [](const geometry::Shape& s) { return replay_shape({s, Eigen::Isometry3d::Identity()}); };
  EXPECT_EQ(at(shapes[0])["type"], "sphere");
  EXPECT_DOUBLE_EQ(at(shapes[0])["radius"].get<double>(), 0.1);
  EXPECT_EQ(at(shapes[1])["type"], "capsule");
  EXPECT_DOUBLE_EQ(at(shapes[1])["length"].get<double>(), 0.3);
  EXPECT_EQ(at(shapes[2])["type"], "cylinder");
  EXPECT_DOUBLE_EQ(at(shapes[2])["radius"].get<double>(), 0.06);
  EXPECT_DOUBLE_EQ(at(shapes[2])["length"].get<double>(), 0.4);
  EXPECT_EQ(at(shapes[3])["type"], "box");
  EXPECT_LT((vec(at(shapes[3])["size"]) - Vector3d(0.2, 0.4, 0.6)).norm(), 1e-15);
}

TEST(ReplayJson, PolytopesAreHullsNotShapes) {
  const geometry::ConvexPolytope tetra({Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)},
                                       {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  EXPECT_THROW((void)replay_shape({tetra, Eigen::Isometry3d::Identity()}), InputError);

  std::mt19937 rng(3);
  const Eigen::Isometry3d X_WH = random_pose(rng);
  const json hull = replay_hull(tetra, X_WH);
  ASSERT_EQ(hull["vertices"].size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT((vec(hull["vertices"][i]) - X_WH * tetra.vertices()[i]).norm(), 1e-12) << "vertex " << i;
  }
  ASSERT_EQ(hull["triangles"].size(), 4u);
  for (int t = 0; t < 4; ++t) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(hull["triangles"][t][k], tetra.triangles()[t][k]);
  }
}

}  // namespace
}  // namespace veer::cli
