// Checks of the scenario suite in data/scenarios/: every file parses, its camera sees its obstacles, its path
// keeps clear of the static scene, and following the path without avoidance collides exactly where the scenario
// says avoidance is needed (ground truth, independent of the pipeline).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/planning/time_parameterization.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/ground_truth.hpp"

namespace veer::sim {
namespace {

std::vector<std::filesystem::path> suite_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(test::source_file("data/scenarios"))) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

planning::TimeParameterization planned(const Scenario& s) {
  const planning::JointMotionLimits limits{
      Eigen::Map<const Eigen::VectorXd>(s.robot.chain.velocity_limits().data(), s.robot.chain.dof()),
      plant_limits(s).max_acceleration};
  return planning::TimeParameterization(planning::JointPath(s.waypoints), limits, s.speed_scale);
}

std::vector<geometry::PlacedShape> arm_at(const Scenario& s, const Eigen::VectorXd& q, robot::LinkPoses& poses) {
  robot::forward_kinematics(s.robot.chain, std::span<const double>(q.data(), static_cast<std::size_t>(q.size())),
                            poses);
  return robot::placed_shapes(s.robot.collision, poses);
}

TEST(ScenarioSuite, HasAtLeastTwelveScenariosThatAllParse) {
  const auto files = suite_files();
  EXPECT_GE(files.size(), 12u);
  std::vector<std::string> names;
  for (const auto& f : files) {
    const Scenario s = io::read_scenario_file(f);
    EXPECT_FALSE(s.description.empty()) << f;
    EXPECT_FALSE(s.scene.obstacles().empty()) << f;
    names.push_back(s.name);
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "scenario names must be unique";
}

// Every obstacle of every scenario is seen by the scenario's camera at some time while it is in the workspace:
// pixels where the full scene (static, obstacles, the arm on its path) shows that obstacle's own surface.
TEST(ScenarioSuite, EveryCameraSeesItsObstacles) {
  for (const auto& f : suite_files()) {
    const Scenario s = io::read_scenario_file(f);
    ScenarioCamera camera = s.camera;
    camera.width = 128;  // a quarter of Kinect V2's width (same field of view) keeps the test short
    camera.height = 106;
    DepthCameraSim sim(camera.model(), DepthNoise::none());
    const planning::TimeParameterization tp = planned(s);
    robot::LinkPoses poses(s.robot.chain);
    std::vector<geometry::PlacedShape> statics;
    s.scene.static_shapes(statics);
    std::vector<int> best(s.scene.obstacles().size(), 0);
    std::vector<char> entered(best.size(), 0);
    std::vector<float> full, alone;
    for (double t = 0.0; t <= s.duration_s; t += 0.25) {
      std::vector<geometry::PlacedShape> all = statics;
      const auto obstacles = s.scene.obstacle_shapes_at(t);
      all.insert(all.end(), obstacles.begin(), obstacles.end());
      const auto arm = arm_at(s, tp.state_at(t).q, poses);
      all.insert(all.end(), arm.begin(), arm.end());
      sim.render(all, camera.pose(), 0, full);
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        if (!meets_box(obstacles[i], s.perception.crop_W)) continue;
        entered[i] = 1;
        sim.render(std::span(&obstacles[i], 1), camera.pose(), 0, alone);
        int visible = 0;
        for (std::size_t p = 0; p < full.size(); ++p) visible += std::isfinite(alone[p]) && full[p] == alone[p];
        best[i] = std::max(best[i], visible);
      }
    }
    // An obstacle that never enters the workspace (blinded_camera's box before the lens) only hides it.
    EXPECT_NE(std::count(entered.begin(), entered.end(), 1), 0) << f << ": no obstacle enters the workspace";
    for (std::size_t i = 0; i < best.size(); ++i) {
      if (!entered[i]) continue;
      // At 128 x 106 pixels, 20 pixels are about 320 at Kinect V2 resolution: far above the pipeline's
      // 5-voxel noise threshold.
      EXPECT_GE(best[i], 20) << f << ": " << s.scene.obstacles()[i].name << " is hardly visible";
    }
  }
}

// The global path is free of the static scene, and the baseline (the arm on its planned timing, no avoidance)
// collides with an obstacle exactly in the scenarios that say avoidance is needed; feasible scenarios leave the
// goal free at the end, infeasible ones keep it blocked.
TEST(ScenarioSuite, TheBaselineCollidesWhereAvoidanceIsNeeded) {
  for (const auto& f : suite_files()) {
    const Scenario s = io::read_scenario_file(f);
    const planning::TimeParameterization tp = planned(s);
    robot::LinkPoses poses(s.robot.chain);
    std::vector<geometry::PlacedShape> statics;
    s.scene.static_shapes(statics);
    ClearanceMeter obstacle_meter, static_meter;
    double min_obstacle = INFINITY, min_static = INFINITY;
    const double dt = 1.0 / s.control_rate_hz;
    for (double t = 0.0; t <= s.duration_s; t += dt) {
      const auto arm = arm_at(s, tp.state_at(t).q, poses);
      min_obstacle = std::min(min_obstacle, obstacle_meter.measure(arm, s.scene.obstacle_shapes_at(t)).distance);
      min_static = std::min(min_static, static_meter.measure(arm, statics).distance);
    }
    EXPECT_GT(min_static, 0.0) << f << ": the planned path hits the static scene";
    EXPECT_EQ(min_obstacle <= 0.0, s.expect.baseline_collides) << f << ": baseline min clearance " << min_obstacle;
    EXPECT_LE(tp.duration(), s.duration_s) << f << ": the path cannot finish within the duration";
    const auto goal_arm = arm_at(s, s.goal(), poses);
    const double goal_clearance = ClearanceMeter().measure(goal_arm, s.scene.obstacle_shapes_at(s.duration_s)).distance;
    if (s.expect.feasible) {
      EXPECT_GT(goal_clearance, s.safe_distance) << f << ": goal blocked at the end";
    } else {
      EXPECT_LT(goal_clearance, s.safe_distance) << f << ": an infeasible scenario must keep its goal blocked";
    }
  }
}

}  // namespace
}  // namespace veer::sim
