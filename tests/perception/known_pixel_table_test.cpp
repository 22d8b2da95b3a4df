// The known-pixel table against the full path, depth value by depth value: every verdict it
// gives (inside the crop box or not, learned background) is the one the frame's own arithmetic
// gives for that pixel and depth.
#include "veer/perception/known_pixel_table.hpp"

#include <gtest/gtest.h>

#include "support/synthetic_scene.hpp"
#include "veer/perception/depth_projection.hpp"
#include "veer/perception/static_background.hpp"

namespace veer::perception {
namespace {

constexpr unsigned kSeed = 41;

struct Cell {
  test::SyntheticScene scene = test::make_scene(test::Body::kOneArm);
  CameraModel camera = CameraModel::kinect_v2();
  DepthImage empty = test::render_depth(camera, scene.X_WC, scene.static_shapes, kSeed);
  Eigen::AlignedBox3d crop_W{Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5)};
};

StaticBackground learned_background(const Cell& cell, double resolution) {
  StaticBackground background(cell.crop_W, resolution, 1, 0.0);
  DepthProjection projection;
  FrameCounts counts;
  projection.for_each_point(cell.empty, cell.camera, cell.scene.X_WC, nullptr, counts,
                            [&](const Eigen::Vector3f& p_W) { background.learn(p_W); });
  background.finish_learning();
  return background;
}

TEST(KnownPixelTable, EveryVerdictIsTheFullPathsVerdict) {
  const Cell cell;
  for (const double resolution : {0.01, 0.02}) {
    const StaticBackground background = learned_background(cell, resolution);
    ASSERT_GT(background.voxel_count(), 1000);
    KnownPixelTable table;
    table.build(cell.empty, cell.camera, cell.scene.X_WC, cell.crop_W, 1.0 / resolution, background);
    ASSERT_TRUE(table.matches(cell.empty, cell.camera, cell.scene.X_WC));
    ASSERT_EQ(table.pixels().size(), cell.empty.pixels.size());
    // Kinect V2 range 0.5 - 4.5 m in millimetres.
    EXPECT_EQ(table.min_depth_units(), 500);
    EXPECT_EQ(table.max_depth_units(), 4500);

    const Eigen::Matrix3d R = cell.scene.X_WC.linear();
    const Eigen::Vector3d t = cell.scene.X_WC.translation();
    long samples = 0;
    long static_pixels = 0;
    long missing_pixels = 0;
    long static_depths = 0;
    // Every 13th pixel (all rows and columns occur), every depth value in range.
    for (std::size_t i = 0; i < table.pixels().size(); i += 13) {
      const int u = static_cast<int>(i % cell.camera.width);
      const int v = static_cast<int>(i / cell.camera.width);
      const Eigen::Vector3d row = R.col(1) * ((v - cell.camera.cy) / cell.camera.fy) + R.col(2);
      const double a_u = (u - cell.camera.cx) / cell.camera.fx;
      const KnownPixel& k = table.pixels()[i];
      ++samples;
      static_pixels += k.static_first > 0;
      missing_pixels += k.inside_first > k.inside_last;
      for (int d = table.min_depth_units(); d <= table.max_depth_units(); ++d) {
        const Eigen::Vector3f p_W = depth_point(row, R.col(0), t, a_u, d * cell.empty.metres_per_unit);
        const bool inside = cell.crop_W.contains(p_W.cast<double>());
        const bool in_static_run = k.static_first > 0 && d >= k.static_first && d <= k.static_first + k.static_length;
        const bool in_crop_interval = d >= k.inside_first && d <= k.inside_last;
        ASSERT_EQ(in_crop_interval, inside) << "pixel " << u << ", " << v << ", depth " << d;
        if (in_static_run) {
          VoxelKey key;
          ASSERT_TRUE(voxel_key(p_W, 1.0 / resolution, key));
          ASSERT_TRUE(background.contains_voxel(key)) << "pixel " << u << ", " << v << ", depth " << d;
          ++static_depths;
        }
      }
    }
    // The table settles much: a fifth of the pixels see learned background, some miss the crop box.
    EXPECT_GT(static_pixels, samples / 5) << "resolution " << resolution;
    EXPECT_GT(missing_pixels, 100) << "resolution " << resolution;
    EXPECT_GT(static_depths, 20 * static_pixels) << "resolution " << resolution;
  }
}

TEST(KnownPixelTable, MatchesOnlyItsCameraPoseAndScale) {
  const Cell cell;
  const StaticBackground background = learned_background(cell, 0.02);
  KnownPixelTable table;
  EXPECT_FALSE(table.matches(cell.empty, cell.camera, cell.scene.X_WC));  // not built
  table.build(cell.empty, cell.camera, cell.scene.X_WC, cell.crop_W, 1.0 / 0.02, background);
  EXPECT_TRUE(table.matches(cell.empty, cell.camera, cell.scene.X_WC));
  Eigen::Isometry3d moved = cell.scene.X_WC;
  moved.translation().x() += 1e-12;
  EXPECT_FALSE(table.matches(cell.empty, cell.camera, moved));
  DepthImage rescaled = cell.empty;
  rescaled.metres_per_unit = 0.0005;
  EXPECT_FALSE(table.matches(rescaled, cell.camera, cell.scene.X_WC));
  CameraModel other = cell.camera;
  other.cx += 0.5;
  EXPECT_FALSE(table.matches(cell.empty, other, cell.scene.X_WC));
  other = cell.camera;
  other.max_depth = 4.0;
  EXPECT_FALSE(table.matches(cell.empty, other, cell.scene.X_WC));
}

// With the table, the projection visits exactly the pixels the table cannot settle, at the same
// points, and its counts add up to those of the full path.
TEST(KnownPixelTable, ProjectionWithTheTableVisitsWhatItCannotSettle) {
  const Cell cell;
  const StaticBackground background = learned_background(cell, 0.01);
  KnownPixelTable table;
  table.build(cell.empty, cell.camera, cell.scene.X_WC, cell.crop_W, 1.0 / 0.01, background);
  const DepthImage frame = test::render_depth(cell.camera, cell.scene.X_WC, test::all_shapes(cell.scene), kSeed + 1);
  DepthProjection projection;
  FrameCounts full;
  std::vector<Eigen::Vector3f> full_points;
  projection.for_each_point(frame, cell.camera, cell.scene.X_WC, nullptr, full,
                            [&](const Eigen::Vector3f& p_W) { full_points.push_back(p_W); });
  FrameCounts fast;
  std::vector<Eigen::Vector3f> fast_points;
  projection.for_each_point(frame, cell.camera, cell.scene.X_WC, &table, fast,
                            [&](const Eigen::Vector3f& p_W) { fast_points.push_back(p_W); });
  EXPECT_EQ(fast.points_in, full.points_in);
  EXPECT_EQ(fast.invalid, full.invalid);
  EXPECT_EQ(fast.out_of_range, full.out_of_range);
  EXPECT_EQ(fast.valid, full.valid);
  EXPECT_GT(fast.static_removed, 10000);
  EXPECT_GT(fast.cropped, 10000);
  // What the table settled, the full path would have classified the same way.
  long cropped = 0;
  long learned = 0;
  std::size_t j = 0;
  for (const Eigen::Vector3f& p : full_points) {
    if (j < fast_points.size() && fast_points[j] == p) {
      ++j;
      continue;
    }
    VoxelKey key;
    if (!cell.crop_W.contains(p.cast<double>())) {
      ++cropped;
    } else {
      ASSERT_TRUE(voxel_key(p, 1.0 / 0.01, key) && background.contains_voxel(key));
      ++learned;
    }
  }
  EXPECT_EQ(j, fast_points.size());  // the visited points are a subsequence of the full path's
  EXPECT_EQ(cropped, fast.cropped);
  EXPECT_EQ(learned, fast.static_removed);
}

}  // namespace
}  // namespace veer::perception
