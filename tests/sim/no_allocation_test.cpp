// The camera's per-frame path must not allocate after its first frame (the simulator renders 30 frames per
// simulated second). The allocation counter linked into this program counts allocations.

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/scene.hpp"

namespace veer::sim {
namespace {

TEST(DepthCameraSim, RendersWithoutAllocatingAfterTheFirstFrame) {
  Scene scene;
  scene.add_static("table", box_at({1.0, 1.2, 0.05}, Eigen::Isometry3d(Eigen::Translation3d(0.8, 0.3, -0.2)), "table"));
  scene.add_obstacle("hand", capsule_between({0.7, -0.2, 0.1}, {0.7, 0.1, 0.1}, 0.045, "hand"),
                     Motion({{0.0, Eigen::Vector3d::Zero()}, {3.0, Eigen::Vector3d(0, 0.4, 0)}}, "hand.motion"));
  scene.add_obstacle("ball", {geometry::Sphere{0.1}, Eigen::Isometry3d(Eigen::Translation3d(0.6, 0.5, 0.1))}, Motion());
  const Eigen::Isometry3d X_WC = perception::look_at({1.8, 0.3, 0.6}, {0.6, 0.3, 0.0});
  DepthCameraSim camera(perception::CameraModel::kinect_v2(), DepthNoise::kinect_v2());
  std::vector<geometry::PlacedShape> shapes;
  std::vector<Eigen::Vector3d> velocities;
  std::vector<float> metres;
  perception::DepthImage millimetres;
  scene.shapes_at(0.0, shapes);
  scene.obstacle_velocities_at(0.0, velocities);
  camera.render(shapes, X_WC, frame_seed(1, 0), metres);
  camera.render(shapes, X_WC, frame_seed(1, 0), millimetres);
  int valid = 0;
  {
    test::ExpectNoAllocation guard("frames 1-4");
    for (int frame = 1; frame < 5; ++frame) {
      const double t = frame / 30.0;
      scene.shapes_at(t, shapes);
      scene.obstacle_velocities_at(t, velocities);
      valid += camera.render(shapes, X_WC, frame_seed(1, frame), metres).valid_pixels;
      valid += camera.render(shapes, X_WC, frame_seed(1, frame), millimetres).valid_pixels;
    }
  }
  EXPECT_GT(valid, 8 * 10000);  // the frames did render something
}

}  // namespace
}  // namespace veer::sim
