// check-path scenes (`veer check-path SCENE.yaml`): the example files of data/check_path and the messages of
// bad ones.
#include "veer/io/path_check_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_data.hpp"
#include "veer/error.hpp"

namespace veer::io {
namespace {

using ::testing::HasSubstr;

TEST(PathCheckFile, ReadsThePlateExample) {
  const PathCheckScene s = read_path_check_file(test::source_file("data/check_path/plate.yaml"));
  EXPECT_EQ(s.robot.chain.name(), "baxter_left_arm");
  ASSERT_EQ(s.path.size(), 2u);
  EXPECT_EQ(s.path[0][0], -0.6);
  EXPECT_EQ(s.path[1][0], 0.6);
  EXPECT_EQ(s.start.segment, 0);
  EXPECT_EQ(s.start.t, 0.0);
  EXPECT_EQ(s.perception.resolution_m, 0.01);
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_EQ(s.shapes[0].field, "obstacles.shapes[0]");
  const auto& box = std::get<geometry::Box>(s.shapes[0].shape.shape);
  EXPECT_TRUE(box.half_extents.isApprox(Eigen::Vector3d(0.005, 0.1, 0.1), 1e-15));
  EXPECT_EQ(s.shapes[0].shape.X_WS.translation(), Eigen::Vector3d(0.745, 0.935, 0.095));
  EXPECT_FALSE(s.cloud.has_value());
  EXPECT_EQ(s.options.method, collision::StepMethod::kAdaptive);
  EXPECT_EQ(s.options.required_clearance_m, 0.0);
  EXPECT_EQ(s.options.min_step, 0.001);
  EXPECT_TRUE(s.options.use_octree);
  EXPECT_FALSE(s.options.record_profile);
}

TEST(PathCheckFile, ReadsTheFixedStepAndCloudExamples) {
  const PathCheckScene fixed = read_path_check_file(test::source_file("data/check_path/plate_fixed_coarse.yaml"));
  EXPECT_EQ(fixed.options.method, collision::StepMethod::kFixedStep);
  const PathCheckScene cloud = read_path_check_file(test::source_file("data/check_path/cloud.yaml"));
  ASSERT_TRUE(cloud.cloud.has_value());
  EXPECT_GT(cloud.cloud->points.points.size(), 0u);
  EXPECT_TRUE(cloud.cloud->X_WS.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(cloud.perception.resolution_m, 0.02);
  EXPECT_EQ(cloud.options.required_clearance_m, 0.02);
  EXPECT_TRUE(cloud.shapes.empty());
}

std::string error_of(const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "veer_path_check_file_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scene.yaml") << text;
  try {
    (void)read_path_check_file(dir / "scene.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PathCheckFile, BadScenesNameTheFileAndTheField) {
  const std::string head = "robot: baxter_left\npath:\n  - [0, 0, 0, 0, 0, 0, 0]\n  - [0.5, 0, 0, 0, 0, 0, 0]\n";
  const std::string box = "obstacles:\n  shapes:\n    - {type: box, size: [0.1, 0.1, 0.1]}\n";
  EXPECT_THAT(error_of("robot: baxter_left\npath:\n  - [0, 0, 0]\n" + box),
              HasSubstr("scene.yaml: path[0]: 3 values, need 7"));
  EXPECT_THAT(error_of("robot: puma\npath: [[0]]\n" + box),
              HasSubstr("scene.yaml: robot: unknown built-in robot 'puma'"));
  EXPECT_THAT(error_of(head + "obstacles:\n  shapes:\n    - {type: torus}\n"),
              HasSubstr("scene.yaml: obstacles.shapes[0].type: unknown shape type 'torus'"));
  EXPECT_THAT(error_of(head + box + "check: {max_checks: 2.5}\n"),
              HasSubstr("scene.yaml: check.max_checks: must be an integer, got '2.5'"));
  EXPECT_THAT(error_of(head + box + "check: {octree: sometimes}\n"),
              HasSubstr("scene.yaml: check.octree: must be true or false, got 'sometimes'"));
  EXPECT_THAT(error_of(head + box + "start: {segment: 1}\n"),
              HasSubstr("scene.yaml: start.segment: must be a whole number in [0, 0], got '1'"));
  EXPECT_THAT(error_of(head + box + "start: {t: 2}\n"), HasSubstr("scene.yaml: start.t: must be in [0, 1]"));
  EXPECT_THAT(error_of(head + "obstacles: {resolution: 0.01}\n"),
              HasSubstr("scene.yaml: obstacles: needs 'shapes' or 'cloud'"));
  EXPECT_THAT(error_of(head + "obstacles: {shapes: [], voxels: 3}\n"),
              HasSubstr("scene.yaml: obstacles.voxels: unknown field"));
  EXPECT_THAT(error_of(head + box + "padding: -1\n"), HasSubstr("scene.yaml: padding: must be >= 0"));
  EXPECT_THAT(error_of(head), HasSubstr("scene.yaml: obstacles: missing"));
}

}  // namespace
}  // namespace veer::io
