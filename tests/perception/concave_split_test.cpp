#include "veer/perception/concave_split.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "veer/error.hpp"
#include "veer/geometry/point_containment.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "voxel_test_support.hpp"

namespace veer::perception {
namespace {

constexpr double kRes = 0.02;
constexpr int kO = kVoxelKeyOffset;

VoxelKey key(int x, int y, int z) {
  return {static_cast<std::uint16_t>(kO + x), static_cast<std::uint16_t>(kO + y), static_cast<std::uint16_t>(kO + z)};
}

// A V (an L) of two bars 2 x 2 voxels thick and `length` voxels long, meeting at the origin: along +x and +y.
std::vector<VoxelKey> v_shape(int length) {
  std::vector<VoxelKey> keys;
  for (int i = 0; i < length; ++i) {
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) {
        keys.push_back(key(i, a, b));
        if (i >= 2) keys.push_back(key(a, i, b));
      }
    }
  }
  return keys;
}

// A solid box of voxels.
std::vector<VoxelKey> box_shape(int nx, int ny, int nz) {
  std::vector<VoxelKey> keys;
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y)
      for (int z = 0; z < nz; ++z) keys.push_back(key(x, y, z));
  return keys;
}

SplitOptions gap(double max_gap_m) {
  SplitOptions o;
  o.max_gap_m = max_gap_m;
  return o;
}

// What a sensor at +x, +y, +z sees of a solid cube of n voxels: the three faces turned towards it.
std::vector<VoxelKey> cube_front(int n) {
  std::vector<VoxelKey> keys;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z)
        if (x == n - 1 || y == n - 1 || z == n - 1) keys.push_back(key(x, y, z));
  return keys;
}

// Brute force: the largest distance from a hull's sample points to the nearest voxel cube.
bool hull_contains_cubes(const geometry::ConvexPolytope& hull, std::span<const VoxelKey> voxels) {
  for (const VoxelKey& v : voxels) {
    const Eigen::Vector3d c = voxel_centre(v, kRes);
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d p =
          c + 0.5 * kRes * Eigen::Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
      if (geometry::distance_to_shape(hull, p) > 1e-9) return false;
    }
  }
  return true;
}

TEST(ConcaveSplit, AConvexBoxAndAStraightBarAreNotConcave) {
  ConcaveSplit split(InnerDeletion::kFast, HullMethod::kExact);
  for (const auto& keys : {box_shape(20, 10, 5), box_shape(40, 2, 2)}) {
    const geometry::ConvexPolytope hull = voxel_hull(keys, kRes);
    EXPECT_FALSE(split.concave(hull, keys, keys, kRes, gap(0.05)));
  }
}

TEST(ConcaveSplit, AVIsConcaveAtGapsBelowItsOpeningAndNotAbove) {
  // Legs of 40 voxels (0.8 m): the hull's far edge, tip to tip, has its midpoint about 0.28 m from both legs.
  const std::vector<VoxelKey> keys = v_shape(40);
  const geometry::ConvexPolytope hull = voxel_hull(keys, kRes);
  ConcaveSplit split(InnerDeletion::kFast, HullMethod::kExact);
  EXPECT_TRUE(split.concave(hull, keys, keys, kRes, gap(0.12)));
  EXPECT_TRUE(split.concave(hull, keys, keys, kRes, gap(0.25)));
  EXPECT_FALSE(split.concave(hull, keys, keys, kRes, gap(0.40)));
  EXPECT_FALSE(split.concave(hull, keys, keys, kRes, gap(std::numeric_limits<double>::infinity())));
}

TEST(ConcaveSplit, TheUnseenBackOfASolidObjectIsNoConcavity) {
  // A 40 cm cube seen from one corner: the hull of its three front faces closes over the hidden inside, 20 cm and
  // more from every seen voxel. Judged without a viewpoint that is a gap; seen from the sensor it lies behind the
  // faces, so it is not.
  const std::vector<VoxelKey> keys = cube_front(20);
  const geometry::ConvexPolytope hull = voxel_hull(keys, kRes);
  ConcaveSplit split(InnerDeletion::kFast, HullMethod::kExact);
  SplitOptions seen = gap(0.12);
  EXPECT_TRUE(split.concave(hull, keys, keys, kRes, seen));
  seen.viewpoint_W = Eigen::Vector3d(2.0, 2.5, 3.0);
  EXPECT_FALSE(split.concave(hull, keys, keys, kRes, seen));
  // The V seen from above: the space between its legs is seen free, so it stays concave.
  const std::vector<VoxelKey> v = v_shape(40);
  SplitOptions above = gap(0.12);
  above.viewpoint_W = Eigen::Vector3d(0.3, 0.3, 2.0);
  EXPECT_TRUE(split.concave(voxel_hull(v, kRes), v, v, kRes, above));
}

TEST(ConcaveSplit, AHoleWhereTheArmHidesTheFrontIsNoWindowButAHoleWithNothingBeforeItIs) {
  // The cube's front with a 20 cm hole in its +x face: through the hole the sensor would see the cube's inside as
  // free. When a shape (the arm, whose points were removed) stands before the hole, the inside is hidden.
  std::vector<VoxelKey> keys;
  for (const VoxelKey& k : cube_front(20)) {
    const int y = k.y - kO, z = k.z - kO;
    if (k.x - kO == 19 && y >= 5 && y < 15 && z >= 5 && z < 15) continue;
    keys.push_back(k);
  }
  const geometry::ConvexPolytope hull = voxel_hull(keys, kRes);
  ConcaveSplit split(InnerDeletion::kFast, HullMethod::kExact);
  SplitOptions seen = gap(0.12);
  seen.viewpoint_W = Eigen::Vector3d(3.0, 0.2, 0.2);  // straight in front of the +x face
  EXPECT_TRUE(split.concave(hull, keys, keys, kRes, seen));
  ShapeFilter arm;
  const std::vector<geometry::PlacedShape> before_the_hole = {
      {geometry::Sphere{0.2}, Eigen::Isometry3d(Eigen::Translation3d(0.7, 0.2, 0.2)), 0.0}};
  arm.assign(before_the_hole, 0.0);
  seen.hiding = &arm;
  EXPECT_FALSE(split.concave(hull, keys, keys, kRes, seen));
}

TEST(ConcaveSplit, TheVsPartsCoverEveryVoxelOnceHugThemAndLeaveTheOpeningFree) {
  std::vector<VoxelKey> keys = v_shape(40);
  const std::vector<VoxelKey> before = test::sorted(keys);
  ConcaveSplit split(InnerDeletion::kFast, HullMethod::kExact);
  SplitOptions options;
  options.max_gap_m = 0.12;
  std::vector<ClusterPart> parts;
  split.run(keys, kRes, options, parts);
  ASSERT_GE(parts.size(), 2u);
  EXPECT_EQ(test::sorted(keys), before);  // reordered, nothing lost or added
  int next = 0;
  for (const ClusterPart& part : parts) {
    EXPECT_EQ(part.first_voxel, next);  // contiguous ranges in order
    next += part.voxel_count;
    const std::span<const VoxelKey> members(keys.data() + part.first_voxel, static_cast<std::size_t>(part.voxel_count));
    EXPECT_TRUE(hull_contains_cubes(part.hull_W, members));
    EXPECT_FALSE(part.hull_fallback);
    EXPECT_FALSE(split.concave(part.hull_W, members, keys, kRes, options));
  }
  EXPECT_EQ(next, static_cast<int>(keys.size()));
  // The whole hull covers points between the legs; no part's hull does.
  const geometry::ConvexPolytope whole = voxel_hull(keys, kRes);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.3, 0.3, 0.02), Eigen::Vector3d(0.2, 0.4, 0.02)}) {
    EXPECT_LE(geometry::distance_to_shape(whole, p), 0.0);
    for (const ClusterPart& part : parts) EXPECT_GT(geometry::distance_to_shape(part.hull_W, p), 0.1);
  }
}

TEST(ConcaveSplit, RandomBlobsKeepEveryVoxelInExactlyOnePart) {
  for (unsigned seed : {3u, 17u, 29u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    std::vector<VoxelKey> keys = test::random_blob(seed, 6);
    const std::vector<VoxelKey> before = test::sorted(keys);
    ConcaveSplit split(InnerDeletion::kFast, HullMethod::kExact);
    SplitOptions options;
    options.max_gap_m = 0.04;
    options.max_parts = 5;
    std::vector<ClusterPart> parts;
    split.run(keys, kRes, options, parts);
    EXPECT_EQ(test::sorted(keys), before);
    int total = 0;
    for (const ClusterPart& part : parts) {
      const std::span<const VoxelKey> members(keys.data() + part.first_voxel,
                                              static_cast<std::size_t>(part.voxel_count));
      EXPECT_TRUE(hull_contains_cubes(part.hull_W, members));
      total += part.voxel_count;
    }
    EXPECT_EQ(total, static_cast<int>(keys.size()));
    EXPECT_LE(parts.size(), 6u);  // max_parts, plus at most one extra component of the last cut
  }
}

// A cloud of the voxels' centres, half a metre up.
PointCloud cloud_of(const std::vector<VoxelKey>& keys) {
  PointCloud cloud;
  for (const VoxelKey& k : keys)
    cloud.points.push_back((voxel_centre(k, kRes) + Eigen::Vector3d(0, 0, 0.5)).cast<float>());
  return cloud;
}

TEST(ConcaveSplit, ThePipelineSplitsAVShapedCloudAndNotABar) {
  for (double gap : {0.12, std::numeric_limits<double>::infinity()}) {
    PipelineParams params;
    params.max_hull_gap_m = gap;
    ObstaclePipeline pipeline(params);
    ObstacleSet set;
    ASSERT_EQ(pipeline.process(cloud_of(v_shape(40)), Eigen::Isometry3d::Identity(), {}, 0.0, set), FrameStatus::kOk);
    EXPECT_EQ(set.counts.clusters, 1);
    if (std::isinf(gap)) {
      EXPECT_EQ(set.obstacles.size(), 1u);
      EXPECT_EQ(set.counts.split_clusters, 0);
    } else {
      EXPECT_GE(set.obstacles.size(), 2u);
      EXPECT_EQ(set.counts.split_clusters, 1);
    }
    int voxels = 0;
    for (const Obstacle& o : set.obstacles) {
      EXPECT_TRUE(hull_contains_cubes(o.hull_W, set.voxels_of(o)));
      voxels += o.voxel_count;
    }
    EXPECT_EQ(voxels, static_cast<int>(set.voxels.size()));
    ObstacleSet bar;
    ASSERT_EQ(pipeline.process(cloud_of(box_shape(40, 2, 2)), Eigen::Isometry3d::Identity(), {}, 1.0, bar),
              FrameStatus::kOk);
    EXPECT_EQ(bar.obstacles.size(), 1u);
  }
}

// With the default settings, an L whose hull would overstate it by more than a safe distance (its legs 0.36 m long:
// the hull's far edge passes 0.14 m from the nearest voxel) is split; a shorter one (0.2 m legs, 0.06 m) is not.
TEST(ConcaveSplit, TheDefaultGapSplitsAnLWhoseHullWouldAddMoreThanASafeDistance) {
  const PipelineParams params;
  ObstaclePipeline pipeline(params);
  ObstacleSet set;
  ASSERT_EQ(pipeline.process(cloud_of(v_shape(18)), Eigen::Isometry3d::Identity(), {}, 0.0, set), FrameStatus::kOk);
  EXPECT_EQ(set.counts.split_clusters, 1) << "default max_hull_gap_m " << params.max_hull_gap_m;
  ObstacleSet small;
  ASSERT_EQ(pipeline.process(cloud_of(v_shape(10)), Eigen::Isometry3d::Identity(), {}, 1.0, small), FrameStatus::kOk);
  EXPECT_EQ(small.counts.split_clusters, 0);
}

TEST(ConcaveSplit, BadSettingsAreRefused) {
  PipelineParams params;
  params.max_hull_gap_m = 0.0;
  EXPECT_THROW(params.validate(), InputError);
  params.max_hull_gap_m = std::nan("");
  EXPECT_THROW(params.validate(), InputError);
  params = {};
  params.max_hull_parts = 0;
  EXPECT_THROW(params.validate(), InputError);
}

}  // namespace
}  // namespace veer::perception
