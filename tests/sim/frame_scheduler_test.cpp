#include "frame_scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "veer/sim/scene.hpp"

namespace veer::sim {
namespace {

ScenarioCamera small_camera() {
  ScenarioCamera c;
  c.width = 64;
  c.height = 53;
  c.rate_hz = 30.0;
  return c;
}

// A ball on the optical axis, a static box beside it, one arm shape.
struct Shapes {
  std::vector<geometry::PlacedShape> statics{
      box_at({0.3, 0.3, 0.3}, Eigen::Isometry3d(Eigen::Translation3d(0.9, 0.0, 0.0)), "box")};
  std::vector<geometry::PlacedShape> obstacles{
      {geometry::Sphere{0.1}, Eigen::Isometry3d(Eigen::Translation3d(1.2, 0.45, 0.3)), 0.0}};
  std::vector<geometry::PlacedShape> arm{capsule_between({0.6, 0.6, 0.0}, {0.6, 0.3, 0.2}, 0.05, "arm")};
};

TEST(FrameScheduler, CapturesEachFrameAtTheFirstControlStepAtOrAfterItsTime) {
  const Shapes w;
  FrameScheduler frames(small_camera(), 7);
  std::vector<long> capture_steps;
  for (long k = 0; k <= 100; ++k) {  // 1 s at 100 Hz
    const double t = 0.01 * static_cast<double>(k);
    if (frames.due(t)) {
      (void)frames.capture(t, w.statics, w.obstacles, w.arm, 0.5);
      capture_steps.push_back(k);
    }
  }
  // Frame i is due at i / 30 s: step ceil(100 i / 30) (exact multiples of 3 land on a step).
  std::vector<long> expected;
  for (long i = 0; i <= 30; ++i) expected.push_back((100 * i + 29) / 30);
  EXPECT_EQ(capture_steps, expected);
  EXPECT_EQ(frames.captured(), 31);
}

TEST(FrameScheduler, KeepsOnlyTheNewestFrameUntilThePipelineTakesIt) {
  const Shapes w;
  FrameScheduler frames(small_camera(), 7);
  EXPECT_EQ(frames.take(0.0), nullptr);
  (void)frames.capture(0.0, w.statics, w.obstacles, w.arm, 0.5);
  (void)frames.capture(0.04, w.statics, w.obstacles, w.arm, 0.25);
  const CapturedFrame* f = frames.take(0.04);
  EXPECT_EQ(frames.skipped(), 1);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->t_s, 0.04);
  EXPECT_EQ(f->clearance_true, 0.25);
  ASSERT_EQ(f->arm_W.size(), 1u);
  ASSERT_EQ(f->obstacles_W.size(), 1u);
  EXPECT_EQ(f->obstacles_W[0].X_WS.translation(), w.obstacles[0].X_WS.translation());
  EXPECT_EQ(frames.take(0.05), nullptr);  // taken: no frame waits
  (void)frames.capture(0.07, w.statics, w.obstacles, w.arm, 0.5);
  EXPECT_NE(frames.take(0.07), nullptr);
  EXPECT_EQ(frames.skipped(), 1);  // the previous one was taken, so nothing was lost
}

TEST(FrameScheduler, AFrameArrivesTheCameraLatencyAfterItsExposure) {
  const Shapes w;
  FrameScheduler frames(small_camera(), 7, 0.06);
  // Exposures every 1/30 s; with 60 ms latency two frames are in flight at once and none is lost.
  std::vector<double> arrivals;
  for (int k = 0; k <= 30; ++k) {
    const double t = 0.01 * k;
    if (frames.due(t)) (void)frames.capture(t, w.statics, w.obstacles, w.arm, 0.5);
    if (const CapturedFrame* f = frames.take(t)) {
      EXPECT_NEAR(t - f->t_s, 0.06, 0.01 + 1e-9) << "exposed at " << f->t_s;  // arrives at the first step after
      arrivals.push_back(f->t_s);
    }
  }
  EXPECT_EQ(frames.skipped(), 0);
  ASSERT_GE(arrivals.size(), 7u);
  EXPECT_EQ(arrivals.front(), 0.0);
  for (std::size_t i = 1; i < arrivals.size(); ++i) EXPECT_GT(arrivals[i], arrivals[i - 1]);  // in order
}

TEST(FrameScheduler, RendersTheTrueSceneWithEachFramesOwnSeed) {
  const Shapes w;
  const ScenarioCamera camera = small_camera();
  FrameScheduler frames(camera, 7);
  std::vector<geometry::PlacedShape> scene = w.statics;
  scene.insert(scene.end(), w.obstacles.begin(), w.obstacles.end());
  scene.insert(scene.end(), w.arm.begin(), w.arm.end());
  DepthCameraSim reference(camera.model(), camera.noise);
  for (std::uint64_t i = 0; i < 2; ++i) {
    (void)frames.capture(0.1 * static_cast<double>(i), w.statics, w.obstacles, w.arm, 0.5);
    perception::DepthImage expected;
    (void)reference.render(scene, camera.pose(), frame_seed(7, i), expected);
    const CapturedFrame* f = frames.take(0.1 * static_cast<double>(i));
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->image.width, expected.width);
    EXPECT_EQ(f->image.pixels, expected.pixels) << "frame " << i;
    EXPECT_GT(std::count_if(expected.pixels.begin(), expected.pixels.end(), [](auto p) { return p != 0; }), 0);
  }
  EXPECT_EQ(frames.model().width, 64);
  EXPECT_TRUE(frames.X_WC().isApprox(camera.pose()));
}

}  // namespace
}  // namespace veer::sim
