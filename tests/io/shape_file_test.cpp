// Shape files (`veer distance A.json B.json`): every type, its pose and margin.
#include "veer/io/shape_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "veer/geometry/convex_polytope.hpp"

namespace veer::io {
namespace {

geometry::PlacedShape read(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "veer_shape_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return read_shape_file(path);
}

TEST(ShapeFile, ReadsEveryTypeWithItsSizes) {
  EXPECT_EQ(std::get<geometry::Sphere>(read("s.json", R"({"type": "sphere", "radius": 0.25})").shape).radius, 0.25);
  const auto capsule = std::get<geometry::Capsule>(read("c.json", R"({"type": "capsule", "radius": 0.05,
      "length": 0.4})")
                                                       .shape);
  EXPECT_EQ(capsule.radius, 0.05);
  EXPECT_EQ(capsule.length, 0.4);
  const auto cylinder = std::get<geometry::Cylinder>(read("y.json", R"({"type": "cylinder", "radius": 0.1,
      "length": 0.5})")
                                                         .shape);
  EXPECT_EQ(cylinder.radius, 0.1);
  EXPECT_EQ(cylinder.length, 0.5);
  const auto box = std::get<geometry::Box>(read("b.json", R"({"type": "box", "size": [0.2, 0.4, 0.6]})").shape);
  EXPECT_TRUE(box.half_extents.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3), 1e-15));
  // The hull of a cube's corners and its centre: the centre is not a vertex.
  const auto hull = std::get<geometry::ConvexPolytope>(
      read("h.json", R"({"type": "convex", "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0],[0,0,1],[1,0,1],[0,1,1],
      [1,1,1],[0.5,0.5,0.5]]})")
          .shape);
  EXPECT_EQ(hull.vertices().size(), 8u);
}

TEST(ShapeFile, ReadsThePoseAndTheMargin) {
  const geometry::PlacedShape s = read("p.json", R"({"type": "cylinder", "radius": 0.1, "length": 0.5, "margin": 0.01,
          "pose": {"position": [0.5, 0.5, 1.5], "rotation": [0.7071068, 0, 0, 0.7071068]}})");
  EXPECT_EQ(s.X_WS.translation(), Eigen::Vector3d(0.5, 0.5, 1.5));
  // A quarter turn about x takes the cylinder's axis (z) to -y.
  EXPECT_TRUE((s.X_WS.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_EQ(s.margin, 0.01);
  const geometry::PlacedShape plain = read("q.json", R"({"type": "sphere", "radius": 1})");
  EXPECT_TRUE(plain.X_WS.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(plain.margin, 0.0);
}

TEST(ShapeFile, ReadsTheSameSchemaInYaml) {
  const geometry::PlacedShape s = read("s.yaml", "{type: box, size: [1, 2, 3], pose: {position: [1, 0, 0]}}");
  EXPECT_TRUE(std::get<geometry::Box>(s.shape).half_extents.isApprox(Eigen::Vector3d(0.5, 1, 1.5)));
  EXPECT_EQ(s.X_WS.translation(), Eigen::Vector3d(1, 0, 0));
}

}  // namespace
}  // namespace veer::io
