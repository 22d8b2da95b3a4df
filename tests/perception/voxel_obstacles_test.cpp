// An obstacle set built from occupied voxels by add_voxel_obstacle() against the pipeline's own output on the
// same voxels: hulls, centroids, boxes, counts and voxel lists must be identical.
#include "veer/perception/voxel_obstacles.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "support/synthetic_scene.hpp"
#include "veer/error.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/perception/voxel_hull.hpp"

namespace veer::perception {
namespace {

void expect_same_polytope(const geometry::ConvexPolytope& a, const geometry::ConvexPolytope& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  for (std::size_t i = 0; i < a.vertices().size(); ++i) EXPECT_EQ(a.vertices()[i], b.vertices()[i]) << "vertex " << i;
  ASSERT_EQ(a.triangles().size(), b.triangles().size());
  for (std::size_t i = 0; i < a.triangles().size(); ++i) EXPECT_EQ(a.triangles()[i], b.triangles()[i]) << i;
}

TEST(ObstacleSet, EverySetAndEveryRewriteHasItsOwnFrameIdAndAMoveKeepsIt) {
  ObstacleSet a;
  ObstacleSet b;
  EXPECT_NE(a.frame_id(), b.frame_id());
  const auto before = a.frame_id();
  a.resolution_m = 0.02;
  const VoxelKey key{kVoxelKeyOffset, kVoxelKeyOffset, kVoxelKeyOffset};
  add_voxel_obstacle(std::span(&key, 1), a);
  EXPECT_NE(a.frame_id(), before) << "writing a new frame gives a new id";
  const auto written = a.frame_id();
  const ObstacleSet moved = std::move(a);
  EXPECT_EQ(moved.frame_id(), written);
}

TEST(VoxelObstacles, GiveThePipelinesObstaclesForThePipelinesClusters) {
  const auto scene = test::make_scene(test::Body::kTwoArms);
  const CameraModel camera = CameraModel::kinect_v2();
  PipelineParams params;
  params.resolution_m = 0.01;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(test::render_depth(camera, scene.X_WC, scene.static_shapes, 2), camera, scene.X_WC);
  ObstacleSet out;
  ASSERT_EQ(pipeline.process(test::render_depth(camera, scene.X_WC, test::all_shapes(scene), 3), camera, scene.X_WC,
                             scene.robot, 0.0, out),
            FrameStatus::kOk);
  ASSERT_EQ(out.obstacles.size(), 2u);

  ObstacleSet set;
  set.resolution_m = out.resolution_m;
  for (const Obstacle& o : out.obstacles) add_voxel_obstacle(out.voxels_of(o), set);
  EXPECT_EQ(set.voxels, out.voxels);
  ASSERT_EQ(set.obstacles.size(), out.obstacles.size());
  for (std::size_t i = 0; i < set.obstacles.size(); ++i) {
    const Obstacle& mine = set.obstacles[i];
    const Obstacle& theirs = out.obstacles[i];
    EXPECT_GT(theirs.voxel_count, theirs.voxels_after_deletion);  // deletion did remove inner voxels
    EXPECT_EQ(mine.voxel_count, theirs.voxel_count);
    EXPECT_EQ(mine.voxels_after_deletion, theirs.voxels_after_deletion);
    EXPECT_EQ(mine.first_voxel, theirs.first_voxel);
    EXPECT_EQ(mine.centroid_W, theirs.centroid_W);
    EXPECT_EQ(mine.aabb_W.min(), theirs.aabb_W.min());
    EXPECT_EQ(mine.aabb_W.max(), theirs.aabb_W.max());
    expect_same_polytope(mine.hull_W, theirs.hull_W);
    // Inner-voxel deletion leaves the hull as it is, vertex for vertex: the hull of all the voxels.
    expect_same_polytope(mine.hull_W, voxel_hull(out.voxels_of(theirs), out.resolution_m));
  }
  EXPECT_EQ(set.counts.clusters, out.counts.clusters);
  EXPECT_EQ(set.counts.voxels, out.counts.voxels - out.counts.noise_voxels);
  EXPECT_EQ(set.counts.voxels_after_deletion, out.counts.voxels_after_deletion);
  EXPECT_EQ(set.counts.hull_vertices, out.counts.hull_vertices);
}

TEST(VoxelObstacles, OneVoxelIsItsCube) {
  ObstacleSet set;
  set.resolution_m = 0.02;
  const VoxelKey k{kVoxelKeyOffset + 3, kVoxelKeyOffset - 2, kVoxelKeyOffset};
  add_voxel_obstacle(std::vector<VoxelKey>{k}, set);
  ASSERT_EQ(set.obstacles.size(), 1u);
  const Obstacle& o = set.obstacles[0];
  EXPECT_EQ(o.hull_W.vertex_count(), 8);
  EXPECT_NEAR(o.hull_W.volume(), 0.02 * 0.02 * 0.02, 1e-15);
  EXPECT_TRUE(o.centroid_W.isApprox(Eigen::Vector3d(0.07, -0.03, 0.01)));
  EXPECT_TRUE(o.aabb_W.min().isApprox(Eigen::Vector3d(0.06, -0.04, 0.0)));
  EXPECT_TRUE(o.aabb_W.max().isApprox(Eigen::Vector3d(0.08, -0.02, 0.02)));
  EXPECT_EQ(o.voxel_count, 1);
  EXPECT_EQ(o.voxels_after_deletion, 1);
}

TEST(VoxelObstacles, AppendAfterTheVoxelsAlreadyThereEvenFromAViewOfThem) {
  ObstacleSet set;
  set.resolution_m = 0.01;
  std::vector<VoxelKey> line;
  for (int i = 0; i < 5; ++i) line.push_back({static_cast<std::uint16_t>(kVoxelKeyOffset + i), kVoxelKeyOffset, 0});
  add_voxel_obstacle(line, set);
  add_voxel_obstacle(set.voxels_of(set.obstacles[0]), set);  // the same voxels again, read from the set itself
  ASSERT_EQ(set.obstacles.size(), 2u);
  EXPECT_EQ(set.obstacles[1].first_voxel, 5);
  EXPECT_EQ(set.voxels.size(), 10u);
  EXPECT_TRUE(std::equal(line.begin(), line.end(), set.voxels.begin() + 5));
  EXPECT_EQ(set.counts.clusters, 2);
  EXPECT_EQ(set.counts.voxels, 10);
}

TEST(VoxelObstacles, RejectEmptyRepeatedAndUngriddedInput) {
  ObstacleSet set;
  set.resolution_m = 0.01;
  EXPECT_THROW(add_voxel_obstacle({}, set), InputError);
  const VoxelKey k{kVoxelKeyOffset, kVoxelKeyOffset, kVoxelKeyOffset};
  try {
    add_voxel_obstacle(std::vector<VoxelKey>{k, k}, set);
    ADD_FAILURE() << "a repeated key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("twice"), std::string::npos) << e.what();
  }
  set.resolution_m = 0.0;
  EXPECT_THROW(add_voxel_obstacle(std::vector<VoxelKey>{k}, set), InputError);
  EXPECT_TRUE(set.obstacles.empty());
  EXPECT_TRUE(set.voxels.empty());
}

}  // namespace
}  // namespace veer::perception
