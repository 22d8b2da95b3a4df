// A depth image view of float metres against the 16-bit view of the same depths rounded to millimetres: the
// rounding rule against std::lround, and the pipeline's obstacles on real Kinect frames, bit for bit.
#include "veer/perception/depth_image_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/perception/depth_projection.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace veer::perception {
namespace {

constexpr unsigned kSeed = 2026;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The rule written out independently: millimetres to nearest, half away from zero, 0 for a missing return.
int reference_millimetres(float z) {
  if (!std::isfinite(z) || z <= 0.0f) return 0;
  const long mm = std::lround(1000.0 * static_cast<double>(z));
  return mm < 1 ? 1 : mm > 65535 ? 65535 : static_cast<int>(mm);
}

TEST(DepthUnits, FloatMetresRoundToMillimetresAsTheSixteenBitFrameStoresThem) {
  const DepthUnits mm;
  EXPECT_EQ(mm(std::uint16_t{1234}), 1234);
  EXPECT_EQ(mm(1.0f), 1000);
  EXPECT_EQ(mm(0.5f), 500);
  EXPECT_EQ(mm(0.0625f), 63);  // exactly 62.5 mm: half away from zero (not to even)
  EXPECT_EQ(mm(0.1875f), 188);
  for (const float invalid : {kNaN, kInf, -kInf, 0.0f, -0.0f, -1.0f}) EXPECT_EQ(mm(invalid), 0) << invalid;
  EXPECT_EQ(mm(1e-9f), 1);                   // a valid return saturates at 1 ...
  EXPECT_EQ(mm(70.0f), 65535);               // ... and at 65535, both outside any camera's range
  EXPECT_EQ(DepthUnits{100.0}(0.125f), 13);  // centimetres
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<float> depth(0.0f, 9.0f);
  for (int i = 0; i < 200000; ++i) {
    const float z = depth(rng);
    ASSERT_EQ(mm(z), reference_millimetres(z)) << "z " << z << ", seed " << kSeed;
  }
}

TEST(DepthImageView, CompleteWhenOneKindOfPixelsCoversEveryRow) {
  const std::vector<std::uint16_t> units(12, 1000);
  const std::vector<float> metres(12, 1.0f);
  EXPECT_TRUE(DepthImageView(4, 3, units).complete());
  EXPECT_FALSE(DepthImageView(4, 3, std::span(units).first(11)).complete());
  EXPECT_FALSE(DepthImageView(4, 2, units).complete());  // packed rows: exactly width * height values
  EXPECT_TRUE(DepthImageView(4, 2, units, 0.001, 6).complete());
  EXPECT_TRUE(DepthImageView(3, 3, std::span(units).first(11), 0.001, 4).complete());  // last row: 3 values
  EXPECT_FALSE(DepthImageView(4, 3, units, 0.001, 3).complete());                      // stride below the width
  EXPECT_TRUE(DepthImageView::of_metres(4, 3, metres).complete());
  EXPECT_TRUE(DepthImageView::of_metres(2, 2, metres, 5).complete());
  DepthImageView both = DepthImageView::of_metres(4, 3, metres);
  both.pixels = units;
  EXPECT_FALSE(both.complete());
  EXPECT_FALSE(DepthImageView().complete());
  const DepthImageView strided = DepthImageView::of_metres(2, 2, metres, 5);
  std::vector<float> values = {1.0f, 2.0f, 9.0f, 9.0f, 9.0f, 3.0f, 4.0f};
  const DepthImageView padded = DepthImageView::of_metres(2, 2, values, 5);
  EXPECT_EQ(padded.at(0, 0), 1000);
  EXPECT_EQ(padded.at(1, 0), 2000);
  EXPECT_EQ(padded.at(0, 1), 3000);
  EXPECT_EQ(padded.at(1, 1), 4000);
  EXPECT_EQ(strided.stride(), 5u);
}

// A Kinect (v1) organised cloud as the float depth frame it came from (z per pixel, NaN where the sensor saw
// nothing), with the sensor's nominal intrinsics (see workspace_view_test.cpp, which checks them).
std::vector<float> metres_of(const PointCloud& cloud) {
  std::vector<float> z(cloud.points.size(), kNaN);
  for (std::size_t i = 0; i < z.size(); ++i) z[i] = cloud.points[i].z();
  return z;
}

DepthImage millimetres_of(const std::vector<float>& metres, int width, int height) {
  DepthImage image{width, height, std::vector<std::uint16_t>(metres.size()), 0.001};
  for (std::size_t i = 0; i < metres.size(); ++i)
    image.pixels[i] = static_cast<std::uint16_t>(reference_millimetres(metres[i]));
  return image;
}

void expect_same_obstacles(const ObstacleSet& a, const ObstacleSet& b, const char* what) {
  ASSERT_EQ(a.status, b.status) << what;
  const auto counts = [](const FrameCounts& c) {
    return std::vector<long>{c.points_in,        c.invalid,        c.out_of_range,          c.valid,
                             c.cropped,          c.static_removed, c.obstacle_points,       c.voxels,
                             c.clusters,         c.noise_voxels,   c.voxels_after_deletion, c.hull_vertices,
                             c.workspace_pixels, c.unseen_pixels};
  };
  EXPECT_EQ(counts(a.counts), counts(b.counts)) << what;
  EXPECT_EQ(a.voxels, b.voxels) << what;
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size()) << what;
  for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
    const auto va = a.obstacles[k].hull_W.vertices();
    const auto vb = b.obstacles[k].hull_W.vertices();
    ASSERT_EQ(va.size(), vb.size()) << what << ", obstacle " << k;
    for (std::size_t i = 0; i < va.size(); ++i) EXPECT_EQ(va[i], vb[i]) << what << ", obstacle " << k;
  }
}

// Three real frames of people walking past a Kinect: the first learnt as the static scene (16-bit), the last
// processed as 16-bit millimetres, as float metres and as float metres in rows padded apart: the same obstacle set,
// with the learnt table settling the static pixels of each.
TEST(DepthImageView, FloatAndSixteenBitFramesOfRealDepthGiveTheSameObstacles) {
  const auto empty_path = test::shared_data("clouds/frame_20121214T142255.814212.pcd");
  const auto frame_path = test::shared_data("clouds/frame_20121214T142256.332395.pcd");
  if (empty_path.empty() || frame_path.empty()) GTEST_SKIP();
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  const CameraModel camera{kWidth, kHeight, 525.0, 525.0, 319.5, 239.5, 0.5, 8.0};
  const DepthImage empty = millimetres_of(metres_of(io::read_pcd(empty_path)), kWidth, kHeight);
  const std::vector<float> metres = metres_of(io::read_pcd(frame_path));
  ASSERT_EQ(metres.size(), static_cast<std::size_t>(kWidth) * kHeight);
  const DepthImage millimetres = millimetres_of(metres, kWidth, kHeight);
  constexpr std::size_t kStride = kWidth + 13;
  std::vector<float> padded(kStride * kHeight, 1.0f);
  for (int v = 0; v < kHeight; ++v) {
    std::copy_n(metres.begin() + static_cast<std::ptrdiff_t>(v) * kWidth, kWidth,
                padded.begin() + static_cast<std::ptrdiff_t>(v * kStride));
  }
  PipelineParams params;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 4.0));
  params.resolution_m = 0.05;
  params.static_dilation_voxels = 0;  // the people move little between the frames
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(empty, camera, X_WC);
  ObstacleSet from_units;
  ObstacleSet from_metres;
  ObstacleSet from_padded;
  ASSERT_EQ(pipeline.process(millimetres, camera, X_WC, {}, 0.0, from_units), FrameStatus::kOk);
  const std::vector<Eigen::Vector3f> points_units(pipeline.obstacle_points().begin(), pipeline.obstacle_points().end());
  ASSERT_EQ(pipeline.process(DepthImageView::of_metres(kWidth, kHeight, metres), camera, X_WC, {}, 0.0, from_metres),
            FrameStatus::kOk);
  const std::vector<Eigen::Vector3f> points_metres(pipeline.obstacle_points().begin(),
                                                   pipeline.obstacle_points().end());
  ASSERT_EQ(
      pipeline.process(DepthImageView::of_metres(kWidth, kHeight, padded, kStride), camera, X_WC, {}, 0.0, from_padded),
      FrameStatus::kOk);
  std::printf("real frame: %zu obstacles, %ld obstacle points, %ld static, %ld invalid of %ld pixels\n",
              from_units.obstacles.size(), from_units.counts.obstacle_points, from_units.counts.static_removed,
              from_units.counts.invalid, from_units.counts.points_in);
  ASSERT_GE(from_units.obstacles.size(), 5u);
  ASSERT_GT(from_units.counts.static_removed, 10000);
  ASSERT_GT(from_units.counts.invalid, 1000);
  expect_same_obstacles(from_units, from_metres, "float metres");
  expect_same_obstacles(from_units, from_padded, "float metres, padded rows");
  EXPECT_EQ(points_units, points_metres);
  // A 16-bit view in padded rows reads the same too.
  std::vector<std::uint16_t> padded_units(kStride * kHeight, 1);
  for (int v = 0; v < kHeight; ++v) {
    std::copy_n(millimetres.pixels.begin() + static_cast<std::ptrdiff_t>(v) * kWidth, kWidth,
                padded_units.begin() + static_cast<std::ptrdiff_t>(v * kStride));
  }
  ObstacleSet from_padded_units;
  ASSERT_EQ(pipeline.process(DepthImageView(kWidth, kHeight, padded_units, 0.001, kStride), camera, X_WC, {}, 0.0,
                             from_padded_units),
            FrameStatus::kOk);
  expect_same_obstacles(from_units, from_padded_units, "16-bit, padded rows");
}

TEST(DepthImageView, IncompleteViewsAreBadInput) {
  const CameraModel camera{4, 3, 3.0, 3.0, 1.5, 1.0, 0.5, 8.0};
  const std::vector<float> metres(12, 1.0f);
  const std::vector<std::uint16_t> units(12, 1000);
  ObstaclePipeline pipeline(PipelineParams{});
  ObstacleSet out;
  DepthImageView both = DepthImageView::of_metres(4, 3, metres);
  both.pixels = units;
  EXPECT_EQ(pipeline.process(both, camera, Eigen::Isometry3d::Identity(), {}, 0.0, out), FrameStatus::kBadInput);
  const DepthImageView short_rows = DepthImageView::of_metres(4, 3, std::span(metres).first(11));
  EXPECT_EQ(pipeline.process(short_rows, camera, Eigen::Isometry3d::Identity(), {}, 0.0, out), FrameStatus::kBadInput);
  EXPECT_THROW(require_projectable(short_rows, camera, "here"), InputError);
  DepthImageView unscaled = DepthImageView::of_metres(4, 3, metres);
  unscaled.metres_per_unit = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(require_projectable(unscaled, camera, "here"), InputError);
}

}  // namespace
}  // namespace veer::perception
