#include "veer/io/scenario_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/sim/default_scenario.hpp"

namespace veer {
namespace {

// The example of the issue that introduced the format, verbatim.
const std::string kExample = R"(name: crossing-arm
robot: baxter_left            # built-in name, or {urdf: FILE, base: LINK, tip: LINK}
start: [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0]        # rad
goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]        # or path: [[...], [...]] (global waypoints)
speed_scale: 0.5              # fraction of the joint velocity limits
camera: {position: [1.8, 0.3, 0.6], look_at: [0.6, 0.3, 0.0], rate: 30, noise: true}
static:                       # known to the planner, removed as static scene
  - box: {size: [1.0, 1.2, 0.05], position: [0.8, 0.3, -0.2]}
obstacles:                    # moving, known to the pipeline only through the camera
  - capsule: {radius: 0.045, a: [0.7, -0.2, 0.1], b: [0.7, 0.1, 0.1]}
    motion:                   # rigid translation offsets, piecewise linear in time (s)
      - {t: 0.0, offset: [0.0, 0.0, 0.0]}
      - {t: 3.0, offset: [0.0, 0.4, 0.0]}
safe_distance: 0.10
duration: 20.0
seed: 1
)";

sim::Scenario parse(const std::string& yaml) { return io::parse_scenario(yaml, "test.yaml", "."); }

// Replaces the first occurrence of `from` in the example by `to` (the test fails if `from` is absent).
std::string example_with(const std::string& from, const std::string& to) {
  std::string s = kExample;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The message of the InputError that parsing `yaml` throws ("" when it does not throw).
std::string error_of(const std::string& yaml) {
  try {
    (void)parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& yaml, const std::string& message) {
  const std::string e = error_of(yaml);
  EXPECT_EQ(e.find('\n'), std::string::npos) << "error must be one line: " << e;
  EXPECT_NE(e.find(message), std::string::npos) << "got: '" << e << "', want it to contain '" << message << "'";
}

TEST(ScenarioFile, ParsesTheExampleOfTheFormat) {
  const sim::Scenario s = parse(kExample);
  EXPECT_EQ(s.name, "crossing-arm");
  EXPECT_EQ(s.robot_source.builtin, "baxter_left");
  ASSERT_EQ(s.robot.chain.dof(), 7);
  ASSERT_EQ(s.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(s.waypoints[0][1], -0.5);
  EXPECT_DOUBLE_EQ(s.waypoints[1][0], 0.8);
  EXPECT_DOUBLE_EQ(s.goal()[5], 0.9);
  EXPECT_DOUBLE_EQ(s.speed_scale, 0.5);
  EXPECT_EQ(s.camera.position, Eigen::Vector3d(1.8, 0.3, 0.6));
  EXPECT_EQ(s.camera.look_at, Eigen::Vector3d(0.6, 0.3, 0.0));
  EXPECT_DOUBLE_EQ(s.camera.rate_hz, 30.0);
  EXPECT_TRUE(s.camera.noise.axial);
  EXPECT_EQ(s.camera.width, 512);
  EXPECT_EQ(s.camera.height, 424);
  ASSERT_EQ(s.scene.statics().size(), 1u);
  const auto& box = std::get<geometry::Box>(s.scene.statics()[0].shape.shape);
  EXPECT_TRUE(box.half_extents.isApprox(Eigen::Vector3d(0.5, 0.6, 0.025)));
  EXPECT_TRUE(s.scene.statics()[0].shape.X_WS.translation().isApprox(Eigen::Vector3d(0.8, 0.3, -0.2)));
  ASSERT_EQ(s.scene.obstacles().size(), 1u);
  const auto& obstacle = s.scene.obstacles()[0];
  EXPECT_EQ(obstacle.name, "obstacles[0]");
  const auto& capsule = std::get<geometry::Capsule>(obstacle.shape.shape);
  EXPECT_DOUBLE_EQ(capsule.radius, 0.045);
  EXPECT_NEAR(capsule.length, 0.3, 1e-12);
  // Half way through the motion the capsule's centre has moved by half the final offset.
  const geometry::PlacedShape mid = obstacle.at(1.5);
  EXPECT_TRUE(mid.X_WS.translation().isApprox(Eigen::Vector3d(0.7, -0.05 + 0.2, 0.1), 1e-12));
  // The end points are where the file put them: a = centre - length/2 along the local z axis.
  const Eigen::Vector3d a = obstacle.shape.X_WS * Eigen::Vector3d(0, 0, -0.15);
  const Eigen::Vector3d b = obstacle.shape.X_WS * Eigen::Vector3d(0, 0, 0.15);
  EXPECT_TRUE(a.isApprox(Eigen::Vector3d(0.7, -0.2, 0.1), 1e-12));
  EXPECT_TRUE(b.isApprox(Eigen::Vector3d(0.7, 0.1, 0.1), 1e-12));
  EXPECT_DOUBLE_EQ(s.safe_distance, 0.10);
  EXPECT_DOUBLE_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.seed, 1u);
  // Defaults of the optional fields.
  EXPECT_DOUBLE_EQ(s.control_rate_hz, 100.0);
  EXPECT_EQ(s.delay.mode, sim::DelayMode::kNone);
  EXPECT_FALSE(s.controller.has_value());
  EXPECT_FALSE(s.plan.has_value());
  EXPECT_EQ(s.max_acceleration.size(), 7);
}

TEST(ScenarioFile, ReadsOptionalFields) {
  const sim::Scenario s = parse(kExample +
                                "control_rate: 200\nsimulate_delay: 0.02\nmax_acceleration: 3.0\n"
                                "workspace: {min: [-1, -1, -0.5], max: [1.5, 1.5, 1.2]}\n"
                                "perception: {resolution: 0.03, min_cluster_voxels: 4}\n"
                                "controller: {plan_budget: 0.05, evade: false}\n"
                                "expect: {feasible: false, baseline_collides: false}\n"
                                "description: a test\n");
  EXPECT_DOUBLE_EQ(s.control_rate_hz, 200.0);
  EXPECT_EQ(s.delay.mode, sim::DelayMode::kFixed);
  EXPECT_DOUBLE_EQ(s.delay.fixed_s, 0.02);
  EXPECT_DOUBLE_EQ(s.max_acceleration[6], 3.0);
  EXPECT_EQ(s.perception.crop_W.max(), Eigen::Vector3d(1.5, 1.5, 1.2));
  EXPECT_DOUBLE_EQ(s.perception.resolution_m, 0.03);
  EXPECT_EQ(s.perception.min_cluster_voxels, 4);
  ASSERT_TRUE(s.controller.has_value());
  EXPECT_EQ(s.controller->plan_budget_s, 0.05);
  EXPECT_FALSE(s.controller->evade);
  EXPECT_EQ(s.controller->safe_distance_m, s.safe_distance);
  EXPECT_FALSE(s.expect.feasible);
  EXPECT_FALSE(s.expect.baseline_collides);
  EXPECT_EQ(s.description, "a test");
  EXPECT_EQ(parse(kExample + "simulate_delay: true\n").delay.mode, sim::DelayMode::kMeasured);
  EXPECT_EQ(parse(kExample + "simulate_delay: false\n").delay.mode, sim::DelayMode::kNone);
}

TEST(ScenarioFile, ReadsAPathOfWaypointsAfterTheStart) {
  const sim::Scenario s = parse(example_with("goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]",
                                             "path: [[0.4, -0.4, 0, 1, 0, 0.7, 0], [0.8, -0.3, 0, 0.9, 0, 0.9, 0]]"));
  ASSERT_EQ(s.waypoints.size(), 3u);
  EXPECT_DOUBLE_EQ(s.waypoints[1][0], 0.4);
  EXPECT_DOUBLE_EQ(s.goal()[0], 0.8);
}

TEST(ScenarioFile, ReadsEveryShapeType) {
  const sim::Scenario s =
      parse(example_with("obstacles:                    # moving, known to the pipeline only "
                         "through the camera\n  - capsule:",
                         "obstacles:\n"
                         "  - sphere: {radius: 0.05, center: [0.5, 0.5, 0.2]}\n"
                         "  - box: {size: [0.1, 0.2, 0.3], position: [0.5, 0, 0.2], rotation: "
                         "[0, 0, 0.7071068, 0.7071068]}\n"
                         "  - cylinder: {radius: 0.04, a: [0.5, 0, 0], b: [0.5, 0, 0.3]}\n"
                         "  - name: hand\n    capsule:"));
  ASSERT_EQ(s.scene.obstacles().size(), 4u);
  EXPECT_TRUE(std::holds_alternative<geometry::Sphere>(s.scene.obstacles()[0].shape.shape));
  const auto& box = s.scene.obstacles()[1].shape;
  EXPECT_TRUE((box.X_WS.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-6));
  const auto& cylinder = std::get<geometry::Cylinder>(s.scene.obstacles()[2].shape.shape);
  EXPECT_NEAR(cylinder.length, 0.3, 1e-12);
  EXPECT_TRUE(s.scene.obstacles()[2].shape.X_WS.translation().isApprox(Eigen::Vector3d(0.5, 0, 0.15)));
  EXPECT_EQ(s.scene.obstacles()[3].name, "hand");
}

TEST(ScenarioFile, RejectsUnknownFields) {
  expect_error(kExample + "colour: red\n", "test.yaml: colour: unknown field");
  expect_error(example_with("rate: 30", "rate: 30, fov: 60"), "test.yaml: camera.fov: unknown field");
  expect_error(example_with("radius: 0.045", "radius: 0.045, colour: 1"),
               "test.yaml: obstacles[0].capsule.colour: unknown field");
  expect_error(example_with("{t: 3.0,", "{when: 1, t: 3.0,"), "obstacles[0].motion[1].when: unknown field");
}

TEST(ScenarioFile, RejectsWrongTypes) {
  expect_error(example_with("duration: 20.0", "duration: long"), "test.yaml: duration: must be a number, got 'long'");
  expect_error(example_with("duration: 20.0", "duration: [20]"), "test.yaml: duration: must be a number");
  expect_error(example_with("name: crossing-arm", "name: [a, b]"), "test.yaml: name: must be a string");
  expect_error(example_with("noise: true", "noise: maybe"), "test.yaml: camera.noise: must be true or false");
  expect_error(example_with("seed: 1", "seed: -3"), "test.yaml: seed: must be a non-negative integer, got '-3'");
  expect_error(
      example_with("camera: {position: [1.8, 0.3, 0.6], look_at: [0.6, 0.3, 0.0], rate: 30, noise: true}", "camera: 5"),
      "test.yaml: camera: must be a map");
  expect_error(example_with("position: [1.8, 0.3, 0.6]", "position: [1.8, 0.3]"),
               "test.yaml: camera.position: 2 values, need 3");
  expect_error(example_with("start: [0.0, -0.5,", "start: [0.0, x,"), "test.yaml: start[1]: must be a number, got 'x'");
  expect_error(example_with("radius: 0.045", "radius: .nan"), "obstacles[0].capsule.radius: must be finite");
}

TEST(ScenarioFile, RejectsJointVectorsOfTheWrongLength) {
  expect_error(example_with("start: [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0]", "start: [0.0, -0.5, 0.0, 1.0, 0.0, 0.5]"),
               "test.yaml: start: 6 values, need 7");
  expect_error(example_with("goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]", "goal: [0, 0, 0, 0, 0, 0, 0, 0]"),
               "test.yaml: goal: 8 values, need 7");
  expect_error(example_with("goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]", "path: [[0, 0, 0, 1, 0, 0, 0], [0, 0]]"),
               "test.yaml: path[1]: 2 values, need 7");
}

TEST(ScenarioFile, RejectsJointValuesOutsideTheLimits) {
  // left_e1 may bend in [-0.05, 2.618] rad.
  expect_error(example_with("goal:  [0.8, -0.3, 0.0, 0.9,", "goal:  [0.8, -0.3, 0.0, 3.0,"),
               "test.yaml: goal[3]: 3 is outside the limits [-0.05, 2.618] of joint left_e1");
  expect_error(example_with("start: [0.0,", "start: [-1.8,"), "test.yaml: start[0]: -1.8 is outside the limits");
}

TEST(ScenarioFile, RejectsMissingAndInconsistentFields) {
  expect_error(example_with("name: crossing-arm\n", ""), "test.yaml: name: missing");
  expect_error(example_with("duration: 20.0\n", ""), "test.yaml: duration: missing");
  expect_error(example_with("goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]", ""), "test.yaml: goal: missing");
  expect_error(
      example_with("goal:  [0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0]", "goal: [0.0, -0.5, 0.0, 1.0, 0.0, 0.5, 0.0]"),
      "test.yaml: goal: the path has zero length");
  expect_error(example_with("robot: baxter_left", "robot: baxter_middle"),
               "test.yaml: robot: unknown built-in robot 'baxter_middle'");
  expect_error(example_with("{t: 3.0,", "{t: 0.0,"),
               "test.yaml: obstacles[0].motion[1].t: times must strictly increase");
  expect_error(example_with("safe_distance: 0.10", "safe_distance: 0"), "test.yaml: safe_distance: must be positive");
  expect_error(example_with("look_at: [0.6, 0.3, 0.0]", "look_at: [1.8, 0.3, 0.6]"), "test.yaml: camera.look_at:");
  expect_error(example_with("size: [1.0, 1.2, 0.05]", "size: [1.0, -1.2, 0.05]"),
               "test.yaml: static[0].box.size[1]: must be positive");
  expect_error(kExample + "control_rate: 10\n", "test.yaml: control_rate: must be at least the camera rate");
  expect_error(example_with("- capsule: {radius", "- sphere: {radius: 0.1, center: [0, 0, 0]}\n    capsule: {radius"),
               "test.yaml: obstacles[0]: needs exactly one shape");
}

TEST(ScenarioFile, ReportsYamlSyntaxErrorsWithTheirPosition) {
  expect_error("name: [unclosed\n", "test.yaml:");
  expect_error("name: [unclosed\n", "YAML syntax error");
  expect_error("", "test.yaml: top level: must be a map");
  expect_error("- a\n- b\n", "test.yaml: top level: must be a map");
}

TEST(ScenarioFile, NamesTheFileWhenItCannotBeRead) {
  try {
    (void)io::read_scenario_file("/nonexistent/scenario.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scenario.yaml: cannot open file"), std::string::npos);
  }
}

TEST(ScenarioFile, ReadsAUrdfRobot) {
  const auto urdf = test::shared_data("robots/baxter.urdf");
  if (urdf.empty()) GTEST_SKIP() << "shared data not available";
  const sim::Scenario s =
      parse(example_with("robot: baxter_left", "robot: {urdf: " + urdf.string() + ", base: base, tip: left_hand}"));
  EXPECT_EQ(s.robot.chain.dof(), 7);
  EXPECT_EQ(s.robot_source.urdf, urdf);
  expect_error(example_with("robot: baxter_left", "robot: {urdf: missing.urdf, base: base, tip: left_hand}"),
               "test.yaml: robot: ");
}

TEST(ScenarioFile, TheBuiltInDefaultParses) {
  const sim::Scenario s = io::parse_scenario(sim::default_scenario_yaml(), "default", ".");
  EXPECT_EQ(s.name, "crossing-arm");
  EXPECT_EQ(s.robot_source.builtin, "baxter_left");
  // It is the text of data/scenarios/crossing.yaml.
  const sim::Scenario file = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  EXPECT_EQ(file.waypoints.back(), s.waypoints.back());
  EXPECT_EQ(file.duration_s, s.duration_s);
}

}  // namespace
}  // namespace veer
