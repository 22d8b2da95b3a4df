// Depth pixels and cloud points to world points, against the camera model's closed form
// (X_WC back_project(u, v, z)) and a brute-force count of the pixels' fates.
#include "veer/perception/depth_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "support/synthetic_scene.hpp"
#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/io/point_cloud_file.hpp"

namespace veer::perception {
namespace {

constexpr unsigned kSeed = 31;

struct Pixel {
  int u;
  int v;
  double z;
};

// The pixels a projection must visit, in order: valid depth within the camera's range.
std::vector<Pixel> pixels_in_range(const DepthImage& image, const CameraModel& camera, long& invalid,
                                   long& out_of_range) {
  std::vector<Pixel> in_range;
  invalid = 0;
  out_of_range = 0;
  for (int v = 0; v < image.height; ++v) {
    for (int u = 0; u < image.width; ++u) {
      const int d = image.at(u, v);
      const double z = d * image.metres_per_unit;
      if (d == 0) {
        ++invalid;
      } else if (z < camera.min_depth || z > camera.max_depth) {
        ++out_of_range;
      } else {
        in_range.push_back({u, v, z});
      }
    }
  }
  return in_range;
}

TEST(DepthProjection, EveryPixelInRangeLandsOnTheCameraModelsBackProjection) {
  const test::SyntheticScene scene = test::make_scene(test::Body::kUpperBody);
  const CameraModel camera = CameraModel::kinect_v2();
  DepthImage image = test::render_depth(camera, scene.X_WC, test::all_shapes(scene), kSeed);
  // Some pixels beyond and before the range, so that every fate occurs.
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<std::size_t> any(0, image.pixels.size() - 1);
  for (int k = 0; k < 500; ++k) image.pixels[any(rng)] = 9000;
  for (int k = 0; k < 500; ++k) image.pixels[any(rng)] = 300;
  long invalid = 0;
  long out_of_range = 0;
  const std::vector<Pixel> expected = pixels_in_range(image, camera, invalid, out_of_range);
  ASSERT_GT(invalid, 1000);
  ASSERT_GE(out_of_range, 900);
  ASSERT_GT(expected.size(), 100000u);

  DepthProjection projection;
  for (int run = 0; run < 2; ++run) {  // the per-column table is reused
    FrameCounts counts;
    std::vector<Eigen::Vector3f> points;
    projection.for_each_point(image, camera, scene.X_WC, nullptr, counts,
                              [&](const Eigen::Vector3f& p_W) { points.push_back(p_W); });
    EXPECT_EQ(counts.points_in, 512 * 424);
    EXPECT_EQ(counts.invalid, invalid);
    EXPECT_EQ(counts.out_of_range, out_of_range);
    EXPECT_EQ(counts.valid, static_cast<long>(expected.size()));
    ASSERT_EQ(points.size(), expected.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Pixel& px = expected[i];
      const Eigen::Vector3d p_W = scene.X_WC * camera.back_project(px.u, px.v, px.z);
      // The result is float: a few float roundings of coordinates of at most a few metres.
      worst = std::max(worst, (points[i].cast<double>() - p_W).norm());
      ASSERT_LT((points[i].cast<double>() - p_W).norm(), 1e-6) << "pixel " << px.u << ", " << px.v;
    }
    EXPECT_GT(worst, 0.0);  // float results, not a copy of the closed form
  }
}

TEST(DepthProjection, ProjectableFramesMatchTheirCameraAndPose) {
  const CameraModel camera = CameraModel::kinect_v2();
  DepthImage image;
  image.width = camera.width;
  image.height = camera.height;
  image.pixels.assign(static_cast<std::size_t>(camera.width) * camera.height, 1000);
  const Eigen::Isometry3d X_WC = look_at(Eigen::Vector3d(2, 0, 1), Eigen::Vector3d::Zero());
  EXPECT_TRUE(projectable(image, camera, X_WC));
  EXPECT_NO_THROW(require_projectable(image, camera, "here"));
  DepthImage narrow = image;
  narrow.width = 100;
  EXPECT_FALSE(projectable(narrow, camera, X_WC));
  try {
    require_projectable(narrow, camera, "here");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "here: depth image is 100x424, camera is 512x424");
  }
  DepthImage short_of_pixels = image;
  short_of_pixels.pixels.pop_back();
  EXPECT_FALSE(projectable(short_of_pixels, camera, X_WC));
  EXPECT_THROW(require_projectable(short_of_pixels, camera, "here"), InputError);
  DepthImage unscaled = image;
  unscaled.metres_per_unit = 0.0;
  EXPECT_FALSE(projectable(unscaled, camera, X_WC));
  EXPECT_THROW(require_projectable(unscaled, camera, "here"), InputError);
  unscaled.metres_per_unit = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(projectable(unscaled, camera, X_WC));
  Eigen::Isometry3d nan_pose = X_WC;
  nan_pose.translation().z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(projectable(image, camera, nan_pose));
  CameraModel flat = camera;
  flat.fx = 0.0;
  EXPECT_THROW(require_projectable(image, flat, "here"), InputError);
}

// A real organised cloud (NaN where the sensor saw nothing) moved to a world pose, with a range
// window: every finite point within it, in order, at X_WS p_S.
TEST(CloudProjection, PointsWithinRangeAreTransformedInOrder) {
  const auto path = test::shared_data("clouds/table_scene_mug_stereo_textured.pcd");
  if (path.empty()) GTEST_SKIP();
  const PointCloud cloud = io::read_pcd(path);
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X_WS.translation() = Eigen::Vector3d(0.3, -1.2, 0.8);
  const double min_range = 0.9;
  const double max_range = 1.3;
  long invalid = 0;
  long out_of_range = 0;
  std::vector<Eigen::Vector3d> expected;
  for (const Eigen::Vector3f& p : cloud.points) {
    const Eigen::Vector3d p_S = p.cast<double>();
    if (!p_S.allFinite() || p_S.norm() == 0.0) {
      ++invalid;
    } else if (p_S.norm() < min_range || p_S.norm() > max_range) {
      ++out_of_range;
    } else {
      expected.push_back(X_WS * p_S);
    }
  }
  ASSERT_GT(invalid, 1000);
  ASSERT_GT(out_of_range, 1000);
  ASSERT_GT(expected.size(), 1000u);
  FrameCounts counts;
  std::vector<Eigen::Vector3f> points;
  for_each_cloud_point(cloud, X_WS, min_range, max_range, counts,
                       [&](const Eigen::Vector3f& p_W) { points.push_back(p_W); });
  EXPECT_EQ(counts.points_in, static_cast<long>(cloud.points.size()));
  EXPECT_EQ(counts.invalid, invalid);
  EXPECT_EQ(counts.out_of_range, out_of_range);
  EXPECT_EQ(counts.valid, static_cast<long>(expected.size()));
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_LT((points[i].cast<double>() - expected[i]).norm(), 1e-6);
}

}  // namespace
}  // namespace veer::perception
