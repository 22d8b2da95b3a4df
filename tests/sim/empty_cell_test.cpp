#include "veer/sim/empty_cell.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/sim/depth_camera_sim.hpp"

namespace veer::sim {
namespace {

// The crossing scenario's workcell at time t, the arm at its start: the static shapes alone and the whole
// frame (static scene, forearm, arm) as the noisy Kinect V2 model renders it.
struct Workcell {
  Scenario scenario = io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"));
  perception::CameraModel camera = scenario.camera.model();
  Eigen::Isometry3d X_WC = scenario.camera.pose();
  std::vector<geometry::PlacedShape> statics_W;
  std::vector<geometry::PlacedShape> arm_W;

  Workcell() {
    scenario.scene.static_shapes(statics_W);
    robot::LinkPoses poses(scenario.robot.chain);
    const Eigen::VectorXd& q = scenario.waypoints.front();
    robot::forward_kinematics(scenario.robot.chain,
                              std::span<const double>(q.data(), static_cast<std::size_t>(q.size())), poses);
    arm_W = robot::placed_shapes(scenario.robot.collision, poses);
  }

  perception::DepthImage frame(double t, bool with_obstacles, std::uint64_t seed) const {
    std::vector<geometry::PlacedShape> world = statics_W;
    if (with_obstacles) {
      std::vector<geometry::PlacedShape> obstacles;
      scenario.scene.obstacle_shapes_at(t, obstacles);
      world.insert(world.end(), obstacles.begin(), obstacles.end());
    }
    world.insert(world.end(), arm_W.begin(), arm_W.end());
    DepthCameraSim sim(camera, scenario.camera.noise);
    perception::DepthImage image;
    sim.render(world, X_WC, seed, image);
    return image;
  }
};

TEST(EmptyCell, LearnedBackgroundRemovesTheNoisyStaticSceneAndKeepsTheObstacle) {
  const Workcell cell;
  ASSERT_FALSE(cell.statics_W.empty());
  // Without the empty cell every ray that returns nothing counts as unseen workspace (this cell has no floor):
  // blindness is not what this test compares.
  perception::PipelineParams unlearned = cell.scenario.perception;
  unlearned.max_blind_fraction = 1.0;
  perception::ObstaclePipeline shapes_only(unlearned);
  shapes_only.add_static_shapes(cell.statics_W);
  perception::ObstaclePipeline learned(cell.scenario.perception);
  learned.add_static_shapes(cell.statics_W);
  learn_empty_cell(learned, cell.statics_W, cell.camera, cell.X_WC);
  EXPECT_GT(learned.static_voxel_count(), 0);

  for (const std::uint64_t seed : {3u, 4u, 5u}) {
    // Noisy frames of the cell with the arm but no obstacle: nothing is left by either pipeline.
    perception::ObstacleSet set;
    // Frame stamps rise from seed to seed: the pipeline rejects a frame older than the last.
    const double stamp = static_cast<double>(seed);
    ASSERT_EQ(learned.process(cell.frame(0.0, false, seed), cell.camera, cell.X_WC, cell.arm_W, stamp, set),
              perception::FrameStatus::kOk)
        << "seed " << seed;
    EXPECT_TRUE(set.obstacles.empty()) << "seed " << seed;
    EXPECT_GT(set.counts.static_removed, 0) << "seed " << seed;

    // With the forearm in view (t = 1.5 s: it reaches in, well above the table), both pipelines find the
    // same obstacle voxels: learning the background takes nothing of the obstacle.
    const perception::DepthImage image = cell.frame(1.5, true, seed);
    perception::ObstacleSet a;
    perception::ObstacleSet b;
    ASSERT_EQ(shapes_only.process(image, cell.camera, cell.X_WC, cell.arm_W, stamp + 0.5, a),
              perception::FrameStatus::kOk);
    ASSERT_EQ(learned.process(image, cell.camera, cell.X_WC, cell.arm_W, stamp + 0.5, b), perception::FrameStatus::kOk);
    ASSERT_FALSE(a.obstacles.empty()) << "seed " << seed;
    EXPECT_EQ(a.voxels, b.voxels) << "seed " << seed;
    EXPECT_EQ(a.obstacles.size(), b.obstacles.size()) << "seed " << seed;
  }
}

TEST(EmptyCell, NoStaticShapesLearnNothing) {
  const Workcell cell;
  perception::ObstaclePipeline pipeline(cell.scenario.perception);
  learn_empty_cell(pipeline, {}, cell.camera, cell.X_WC);
  EXPECT_EQ(pipeline.static_voxel_count(), 0);
}

}  // namespace
}  // namespace veer::sim
