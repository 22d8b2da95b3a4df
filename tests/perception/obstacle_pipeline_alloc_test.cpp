// The per-frame stages before the hull allocate nothing after warm-up. This program links the
// allocation counter (it replaces the global operator new), so it is its own test binary.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/synthetic_scene.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace veer::perception {
namespace {

TEST(ObstaclePipelineAllocations, StagesBeforeTheHullAllocateNothingAfterWarmUp) {
  const auto scene = test::make_scene(test::Body::kTwoArms);
  const CameraModel camera = CameraModel::kinect_v2();
  const DepthImage empty = test::render_depth(camera, scene.X_WC, scene.static_shapes, 2);
  const DepthImage a = test::render_depth(camera, scene.X_WC, test::all_shapes(scene), 3);
  const DepthImage b = test::render_depth(camera, scene.X_WC, test::all_shapes(scene), 4);
  PipelineParams params;
  params.resolution_m = 0.01;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(empty, camera, scene.X_WC);
  ObstacleSet out;
  ASSERT_EQ(pipeline.process(a, camera, scene.X_WC, scene.robot, 0.0, out), FrameStatus::kOk);
  ASSERT_EQ(pipeline.process(b, camera, scene.X_WC, scene.robot, 0.0, out), FrameStatus::kOk);
  ASSERT_EQ(out.obstacles.size(), 2u);
  for (const DepthImage* frame : {&a, &b}) {
    {
      test::ExpectNoAllocation guard("prepare()");
      ASSERT_EQ(pipeline.prepare(*frame, camera, scene.X_WC, scene.robot, 1.0, out), FrameStatus::kOk);
    }
    ASSERT_EQ(pipeline.build_hulls(out), FrameStatus::kOk);  // allocates (Qhull, polytopes): not counted
  }
}

// A frame of float metres is read in place: no conversion buffer, so prepare() allocates nothing after warm-up
// either, and finds what the 16-bit frame of the same depths shows.
TEST(ObstaclePipelineAllocations, FloatFramesAreReadWithoutACopy) {
  const auto scene = test::make_scene(test::Body::kTwoArms);
  const CameraModel camera = CameraModel::kinect_v2();
  const DepthImage empty = test::render_depth(camera, scene.X_WC, scene.static_shapes, 2);
  const DepthImage a = test::render_depth(camera, scene.X_WC, test::all_shapes(scene), 3);
  std::vector<float> metres(a.pixels.size());
  for (std::size_t i = 0; i < metres.size(); ++i) {
    metres[i] = a.pixels[i] == 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(a.pixels[i]) / 1000.0f;
  }
  const DepthImageView view = DepthImageView::of_metres(a.width, a.height, metres);
  PipelineParams params;
  params.resolution_m = 0.01;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(empty, camera, scene.X_WC);
  ObstacleSet from_units;
  ObstacleSet out;
  ASSERT_EQ(pipeline.process(a, camera, scene.X_WC, scene.robot, 0.0, from_units), FrameStatus::kOk);
  ASSERT_EQ(pipeline.process(view, camera, scene.X_WC, scene.robot, 0.0, out), FrameStatus::kOk);
  {
    test::ExpectNoAllocation guard("prepare() of a float frame");
    ASSERT_EQ(pipeline.prepare(view, camera, scene.X_WC, scene.robot, 1.0, out), FrameStatus::kOk);
  }
  EXPECT_EQ(out.counts.static_removed, from_units.counts.static_removed);
  EXPECT_EQ(out.counts.obstacle_points, from_units.counts.obstacle_points);
  EXPECT_EQ(out.voxels, from_units.voxels);
}

// The blind check and the timestamp check allocate nothing either, also when the camera's pose changes after
// warm-up (the workspace table is rebuilt in place).
TEST(ObstaclePipelineAllocations, BlindAndRejectedFramesAllocateNothingAfterWarmUp) {
  const auto scene = test::make_scene(test::Body::kOneArm);
  const CameraModel camera = CameraModel::kinect_v2();
  Eigen::Isometry3d X_CB = Eigen::Isometry3d::Identity();
  X_CB.translation().z() = 0.3;  // inside the Kinect's minimum range
  std::vector<geometry::PlacedShape> shapes = test::all_shapes(scene);
  shapes.push_back({geometry::Box{Eigen::Vector3d(0.17, 0.14, 0.01)}, scene.X_WC * X_CB});
  const DepthImage covered = test::render_depth(camera, scene.X_WC, shapes, 3);
  const DepthImage clear = test::render_depth(camera, scene.X_WC, test::all_shapes(scene), 4);
  PipelineParams params;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(test::render_depth(camera, scene.X_WC, scene.static_shapes, 2), camera, scene.X_WC);
  ObstacleSet out;
  Eigen::Isometry3d moved = scene.X_WC;
  moved.translation().y() += 0.01;
  ASSERT_EQ(pipeline.process(clear, camera, scene.X_WC, scene.robot, 0.0, out), FrameStatus::kOk);
  ASSERT_EQ(pipeline.process(covered, camera, moved, scene.robot, 0.0, out), FrameStatus::kBlind);
  test::ExpectNoAllocation guard("prepare() of blind and rejected frames");
  EXPECT_EQ(pipeline.prepare(covered, camera, scene.X_WC, scene.robot, 1.0, out), FrameStatus::kBlind);
  EXPECT_EQ(pipeline.prepare(covered, camera, moved, scene.robot, 1.0, out), FrameStatus::kBlind);
  EXPECT_EQ(pipeline.prepare(clear, camera, scene.X_WC, scene.robot, 0.5, out), FrameStatus::kRejectedTimestamp);
}

}  // namespace
}  // namespace veer::perception
