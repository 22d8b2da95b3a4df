// Controller::step allocates nothing on its per-frame branches once warm: the monitor-only branch (nothing within
// the check distance) and the path-check branch (an obstacle near, the path ahead free). The re-plan and step-aside
// branches allocate (new paths, OMPL); docs/avoidance.md lists which branch does what.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <span>

#include "arm_sweep.hpp"
#include "support/allocation_counter.hpp"
#include "support/voxel_boxes.hpp"
#include "veer/avoidance/controller.hpp"

namespace veer::avoidance {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kResolution = 0.01;

using Scene = test_scene::ArmSweep;

ControllerConfig config() {
  ControllerConfig c;
  c.deadline_s = 0.0;
  return c;
}

// Runs `steps` steps of the arm at rest along the path from s0 (a new frame every other step) after a warm-up
// of the same steps, and returns the allocations of the counted run; `check` sees every counted decision.
template <class Check>
long allocations_of_steps(Controller& c, const Scene& scene, const perception::ObstacleSet& set, double s0,
                          const Check& check) {
  constexpr int kSteps = 20;
  VectorXd q = scene.path.at(s0);
  const VectorXd qdot = VectorXd::Zero(7);
  ControllerInput in;
  in.qdot = std::span<const double>(qdot.data(), 7);
  in.path = &scene.path;
  in.obstacles = &set;
  long counted = 0;
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = 0; i < kSteps; ++i) {
      in.path_s = s0 + 0.002 * i;
      q = scene.path.at(in.path_s);  // allocates here, outside the counted calls
      in.q = std::span<const double>(q.data(), 7);
      in.new_frame = i % 2 == 0;
      const long before = test::allocation_count();
      const Decision d = c.step(in);
      const long after = test::allocation_count();
      if (pass == 1) {
        counted += after - before;
        check(d);
      }
    }
  }
  return counted;
}

TEST(ControllerAllocation, MonitorOnlyBranchDoesNotAllocate) {
  const Scene scene;
  const test::VoxelBox far = test::voxel_box(Vector3d(2.0, 2.0, 2.0), Vector3d(2.1, 2.1, 2.1), kResolution);
  const perception::ObstacleSet set = test::make_obstacles(std::span(&far, 1), kResolution);
  Controller c(scene.robot, {}, config());
  const long n = allocations_of_steps(c, scene, set, 0.1, [](const Decision& d) {
    EXPECT_EQ(d.reason, Reason::kClear);
    EXPECT_FALSE(d.path_checked);
  });
  EXPECT_EQ(n, 0);
}

TEST(ControllerAllocation, PathCheckBranchWithAFreePathDoesNotAllocate) {
  const Scene scene;
  // A cube where the hand was 0.2 rad ago: near (the path ahead is checked), but the sweep moves away from it.
  const double s = 0.4;
  const Vector3d c_W = scene.hand_at(scene.path.at(s - 0.2));
  const test::VoxelBox behind =
      test::voxel_box(c_W - Vector3d::Constant(0.03), c_W + Vector3d::Constant(0.03), kResolution);
  const perception::ObstacleSet set = test::make_obstacles(std::span(&behind, 1), kResolution);
  Controller c(scene.robot, {}, config());
  const long n = allocations_of_steps(c, scene, set, s, [](const Decision& d) {
    EXPECT_TRUE(d.path_checked);
    EXPECT_FALSE(d.predicted.has_value());
    EXPECT_TRUE(d.reason == Reason::kPathFree || d.reason == Reason::kApproaching) << to_string(d.reason);
  });
  EXPECT_EQ(n, 0);
}

}  // namespace
}  // namespace veer::avoidance
