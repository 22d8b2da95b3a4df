// The static background learned from real frames, against a brute-force comparison of every
// pixel of a later frame of the same scene with the learned voxels and their neighbours.
#include "veer/perception/static_background.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "support/test_data.hpp"
#include "veer/geometry/point_containment.hpp"
#include "veer/io/point_cloud_file.hpp"

namespace veer::perception {
namespace {

const char* const kLearnFrames[] = {"clouds/frame_20121214T142255.814212.pcd",
                                    "clouds/frame_20121214T142256.068683.pcd"};
const char* const kLaterFrame = "clouds/frame_20121214T142256.332395.pcd";

// Sensor frame, z forward: the workspace from 0.5 to 4 m ahead.
const Eigen::AlignedBox3d kCrop(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 4.0));

TEST(StaticBackground, LearnedVoxelsAreThoseOfTheEmptyFramesGrownByTheDilation) {
  std::vector<PointCloud> learn;
  for (const char* f : kLearnFrames) {
    const auto path = test::shared_data(f);
    if (path.empty()) GTEST_SKIP();
    learn.push_back(io::read_pcd(path));
  }
  const auto later_path = test::shared_data(kLaterFrame);
  if (later_path.empty()) GTEST_SKIP();
  const PointCloud later = io::read_pcd(later_path);

  for (const auto& [resolution, dilation] : {std::pair{0.02, 1}, std::pair{0.05, 2}, std::pair{0.01, 0}}) {
    const double inv = 1.0 / resolution;
    StaticBackground background(kCrop, resolution, dilation, 0.0);
    EXPECT_EQ(background.voxel_count(), 0);
    // Brute force: the keys of the learning frames' points inside the crop box.
    std::set<VoxelKey> learned;
    for (const PointCloud& cloud : learn) {
      for (const Eigen::Vector3f& p : cloud.points) {
        background.learn(p);  // NaN points are not learned
        VoxelKey k;
        if (kCrop.contains(p.cast<double>()) && voxel_key(p, inv, k)) learned.insert(k);
      }
      background.finish_learning();  // learning frame by frame accumulates
    }
    ASSERT_GT(learned.size(), 1000u);
    std::set<VoxelKey> grown;
    for (const VoxelKey& k : learned) {
      for (int dx = -dilation; dx <= dilation; ++dx)
        for (int dy = -dilation; dy <= dilation; ++dy)
          for (int dz = -dilation; dz <= dilation; ++dz) {
            grown.insert({static_cast<std::uint16_t>(k.x + dx), static_cast<std::uint16_t>(k.y + dy),
                          static_cast<std::uint16_t>(k.z + dz)});
          }
    }
    EXPECT_EQ(background.voxel_count(), static_cast<long>(grown.size())) << "resolution " << resolution;

    // Every pixel of the later frame, and of that frame shifted sideways (as if the scene had
    // moved): background exactly when a learned voxel is within the dilation along each axis.
    long background_pixels[2] = {0, 0};
    long foreground_pixels[2] = {0, 0};
    for (int shifted = 0; shifted < 2; ++shifted) {
      for (const Eigen::Vector3f& point : later.points) {
        const Eigen::Vector3f p = point + Eigen::Vector3f(shifted * 0.25F, 0.0F, 0.0F);
        VoxelKey k;
        if (!voxel_key(p, inv, k)) continue;  // NaN
        bool near = false;
        for (int dx = -dilation; dx <= dilation && !near; ++dx)
          for (int dy = -dilation; dy <= dilation && !near; ++dy)
            for (int dz = -dilation; dz <= dilation && !near; ++dz) {
              near = learned.contains({static_cast<std::uint16_t>(k.x + dx), static_cast<std::uint16_t>(k.y + dy),
                                       static_cast<std::uint16_t>(k.z + dz)});
            }
        ASSERT_EQ(background.contains_voxel(k), near) << "resolution " << resolution;
        ASSERT_EQ(background.contains(k, p.cast<double>()), near);  // no shapes
        (near ? background_pixels : foreground_pixels)[shifted] += 1;
      }
    }
    // The same scene a quarter of a second later is mostly background; shifted, both occur often.
    EXPECT_GT(background_pixels[0], foreground_pixels[0]) << "resolution " << resolution;
    EXPECT_GT(foreground_pixels[1], 10000) << "resolution " << resolution;
    EXPECT_GT(background_pixels[1], 1000) << "resolution " << resolution;
  }
}

TEST(StaticBackground, PointsInsidePaddedShapesAreBackground) {
  StaticBackground background(kCrop, 0.02, 1, 0.05);
  const geometry::PlacedShape table{geometry::Box{Eigen::Vector3d(0.5, 0.4, 0.02)},
                                    Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 1.5))};
  const geometry::PlacedShape post{geometry::Capsule{0.1, 0.6}, Eigen::Isometry3d(Eigen::Translation3d(1.0, 0.0, 2.0))};
  background.add_shapes(std::span(&table, 1));
  background.add_shapes(std::span(&post, 1));  // adds to the first
  int inside = 0;
  for (int i = 0; i < 40000; ++i) {
    // A deterministic grid over the shapes' surroundings.
    const Eigen::Vector3d p(-0.7 + 0.1 * (i % 20), -0.6 + 0.1 * ((i / 20) % 20), 1.0 + 0.012 * (i / 400));
    VoxelKey k;
    ASSERT_TRUE(voxel_key(p.cast<float>(), 50.0, k));
    const bool expected = geometry::contains_point(table, p, 0.05) || geometry::contains_point(post, p, 0.05);
    ASSERT_EQ(background.contains(k, p), expected) << p.transpose();
    EXPECT_FALSE(background.contains_voxel(k));  // nothing learned
    inside += expected;
  }
  EXPECT_GT(inside, 500);
  EXPECT_LT(inside, 30000);
}

}  // namespace
}  // namespace veer::perception
