// The field reads every file format shares: one message format "FILE: field.path: problem", one way to read
// numbers, integers and quaternions (tested through the public readers that use them).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "veer/error.hpp"
#include "veer/io/controller_config_file.hpp"
#include "veer/io/quaternion.hpp"
#include "veer/io/shape_file.hpp"

namespace veer::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A file in the test's temporary directory holding `text`.
std::filesystem::path write_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "veer_fields_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string shape_error(const std::string& name, const std::string& text) {
  const auto path = write_file(name, text);
  try {
    (void)read_shape_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string controller_error(const std::string& yaml) {
  try {
    (void)parse_controller_config(yaml, "cell.yaml: controller");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(UnitQuaternion, AcceptsNormsWithinOneMillionthOfOne) {
  const double s = std::sqrt(0.5);
  for (const double norm : {1.0, 1.0 + 0.9e-6, 1.0 - 0.9e-6}) {
    const auto q = unit_quaternion_xyzw(norm * Eigen::Vector4d(s, 0, 0, s));
    ASSERT_TRUE(q.has_value()) << norm;
    EXPECT_NEAR(q->norm(), 1.0, 1e-15);
    EXPECT_NEAR(q->x(), s, 1e-15);
    EXPECT_NEAR(q->w(), s, 1e-15);
  }
}

TEST(UnitQuaternion, RejectsNormsFartherThanOneMillionthFromOne) {
  const double s = std::sqrt(0.5);
  for (const double norm : {1.0 + 1.1e-6, 1.0 - 1.1e-6, 1.0005, 2.0, 0.0}) {
    EXPECT_FALSE(unit_quaternion_xyzw(norm * Eigen::Vector4d(s, 0, 0, s)).has_value()) << norm;
  }
  EXPECT_FALSE(unit_quaternion_xyzw(Eigen::Vector4d(NAN, 0, 0, 1)).has_value());
}

// The tolerance of docs/conventions.md, in files: 1e-3 (the old tolerance) is now an error, 7-digit rounding not.
TEST(Fields, FileQuaternionsFollowTheDocumentedTolerance) {
  EXPECT_EQ(shape_error("rounded.json", R"({"type": "sphere", "radius": 1,
      "pose": {"rotation": [0.7071068, 0, 0, 0.7071068]}})"),
            "no error");
  EXPECT_EQ(shape_error("loose.json", R"({"type": "sphere", "radius": 1, "pose": {"rotation": [0, 0, 0, 1.0005]}})"),
            std::string(write_file("loose.json", "").string()) +
                ": pose.rotation: must be a unit quaternion [x, y, z, w], has norm 1.0005");
}

TEST(Fields, EveryMessageNamesTheFileTheFieldAndTheProblem) {
  const std::string file = write_file("m.json", "").string();
  EXPECT_EQ(shape_error("m.json", R"({"type": "sphere"})"), file + ": radius: missing for a sphere");
  EXPECT_EQ(shape_error("m.json", R"({"type": "sphere", "radius": -1})"), file + ": radius: must be positive, got -1");
  EXPECT_EQ(shape_error("m.json", R"({"type": "box", "size": [1, 0, 1]})"),
            file + ": size[1]: must be positive, got 0");
  EXPECT_EQ(shape_error("m.json", R"({"type": "box", "size": [1, 1]})"), file + ": size: 2 values, need 3");
  EXPECT_EQ(shape_error("m.json", R"({"type": "sphere", "radius": 1, "pose": {"position": [0, "x", 0]}})"),
            file + ": pose.position[1]: must be a number, got the string 'x'");
  EXPECT_EQ(shape_error("m.json", R"({"type": "sphere", "radius": 1, "margin": -0.1})"),
            file + ": margin: must be >= 0, got -0.1");
  EXPECT_EQ(shape_error("m.json", R"({"type": "sphere", "radius": 1, "pose": {"place": [0, 0, 0]}})"),
            file + ": pose.place: unknown field");
  EXPECT_EQ(shape_error("m.json", R"([1, 2])"), file + ": top level: must be a map {type, ...}");
  EXPECT_THAT(shape_error("m.json", R"({"type": "sphere", "rad)"),
              StartsWith(file + ": not valid JSON (JSON syntax error at line 1"));
}

// A JSON number too large for a double is a bad field, not a crash or an unnamed library error.
TEST(Fields, ANumberOutOfRangeIsABadField) {
  const std::string file = write_file("huge.json", "").string();
  EXPECT_EQ(shape_error("huge.json", R"({"type": "sphere", "radius": 1e999})"),
            file + ": radius: must be a number, got '1e999'");
  EXPECT_THAT(controller_error("{safe_distance: 1e999}"),
              HasSubstr("cell.yaml: controller: safe_distance: must be a number, got '1e999'"));
}

// In JSON a quoted value is a string; in YAML a scalar's text decides (as before).
TEST(Fields, QuotedNumbersAreStringsInJsonOnly) {
  EXPECT_THAT(shape_error("quoted.json", R"({"type": "sphere", "radius": "0.5"})"),
              HasSubstr("radius: must be a number, got the string '0.5'"));
  EXPECT_EQ(shape_error("quoted.yaml", "{type: sphere, radius: \"0.5\"}"), "no error");
}

// Integers are read one way: whole numbers only, each field with its range.
TEST(Fields, IntegersAreWholeNumbersInTheirRange) {
  EXPECT_THAT(controller_error("{plan_max_iterations: 1.5}"),
              HasSubstr("cell.yaml: controller: plan_max_iterations: must be an integer, got '1.5'"));
  EXPECT_THAT(controller_error("{shortcut_attempts: -1}"),
              HasSubstr("cell.yaml: controller: shortcut_attempts: must be in [0, 2^31), got '-1'"));
  EXPECT_THAT(controller_error("{max_path_checks: 99999999999}"),
              HasSubstr("cell.yaml: controller: max_path_checks: must be in (0, 2^31), got '99999999999'"));
  EXPECT_THAT(controller_error("{seed: 4294967296}"), HasSubstr("seed: must be in [0, 2^32), got '4294967296'"));
  EXPECT_THAT(controller_error("{seed: [1]}"), HasSubstr("seed: must be an integer"));
  EXPECT_EQ(parse_controller_config("{seed: 4294967295, max_path_checks: 2147483647}", "x").seed, 4294967295u);
}

TEST(Fields, UnreadableFilesAreNamed) {
  try {
    (void)read_shape_file("/nonexistent/shape.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith("/nonexistent/shape.json: cannot open file"));
  }
}

}  // namespace
}  // namespace veer::io
