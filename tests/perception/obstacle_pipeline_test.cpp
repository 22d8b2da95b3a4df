// The whole chain on synthetic Kinect V2 frames (with known ground truth) and the real clouds.
#include "veer/perception/obstacle_pipeline.hpp"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <limits>

#include "support/synthetic_scene.hpp"
#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/geometry/point_containment.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/perception/voxel_octree.hpp"

namespace veer::perception {
namespace {

constexpr unsigned kSeed = 9;

PipelineParams cell_params(double res) {
  PipelineParams p;
  p.resolution_m = res;
  p.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));
  return p;
}

struct Frame {
  test::SyntheticScene scene;
  CameraModel camera = CameraModel::kinect_v2();
  DepthImage empty;
  DepthImage image;
};

Frame make_frame(test::Body body) {
  Frame f;
  f.scene = test::make_scene(body);
  f.empty = test::render_depth(f.camera, f.scene.X_WC, f.scene.static_shapes, kSeed + 1);
  f.image = test::render_depth(f.camera, f.scene.X_WC, test::all_shapes(f.scene), kSeed);
  return f;
}

bool inside_hull(const geometry::ConvexPolytope& hull, const Eigen::Vector3d& p) {
  const auto v = hull.vertices();
  for (const auto& t : hull.triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    if (n.dot(p - v[t[0]]) > 1e-9) return false;
  }
  return true;
}

TEST(ObstaclePipeline, OneArmBecomesOneConservativeObstacle) {
  const Frame f = make_frame(test::Body::kOneArm);
  ObstaclePipeline pipeline(cell_params(0.01));
  pipeline.learn_static(f.empty, f.camera, f.scene.X_WC);
  EXPECT_GT(pipeline.static_voxel_count(), 1000);
  ObstacleSet out;
  ASSERT_EQ(pipeline.process(f.image, f.camera, f.scene.X_WC, f.scene.robot, 12.5, out), FrameStatus::kOk);
  const FrameCounts& c = out.counts;
  // Counts add up, and the invalid pixels are exactly the zeros of the image.
  long zeros = 0;
  for (auto p : f.image.pixels) zeros += p == 0;
  EXPECT_EQ(c.points_in, 512 * 424);
  EXPECT_EQ(c.invalid, zeros);
  EXPECT_EQ(c.valid, c.points_in - c.invalid - c.out_of_range);
  EXPECT_EQ(c.valid, c.cropped + c.static_removed + c.self_removed + c.obstacle_points);
  EXPECT_GT(c.static_removed, 10000);
  EXPECT_GT(c.self_removed, 500);
  ASSERT_EQ(out.obstacles.size(), 1u) << "seed " << kSeed;
  EXPECT_EQ(out.timestamp_s, 12.5);
  EXPECT_EQ(out.resolution_m, 0.01);
  const Obstacle& arm = out.obstacles[0];
  EXPECT_GT(arm.voxel_count, 500);
  EXPECT_LT(arm.voxels_after_deletion, arm.voxel_count);
  EXPECT_EQ(c.voxels, arm.voxel_count + c.noise_voxels);
  // Every point of the cluster's voxels lies in the hull and the AABB (conservative), and every
  // voxel is on the true arm surface (within noise and a voxel): nothing of the table or robot got
  // through.
  const std::span<const VoxelKey> arm_voxels = out.voxels_of(arm);
  std::vector<VoxelKey> members(arm_voxels.begin(), arm_voxels.end());
  std::sort(members.begin(), members.end());
  long checked = 0;
  for (const Eigen::Vector3f& p : pipeline.obstacle_points()) {
    VoxelKey k;
    ASSERT_TRUE(voxel_key(p, 1.0 / 0.01, k));
    if (!std::binary_search(members.begin(), members.end(), k)) continue;
    ++checked;
    ASSERT_TRUE(inside_hull(arm.hull_W, p.cast<double>()));
    ASSERT_TRUE(arm.aabb_W.contains(p.cast<double>()));
  }
  EXPECT_GE(checked, arm.voxel_count);
  for (const VoxelKey& k : members) {
    const Eigen::Vector3d q = voxel_centre(k, 0.01);
    double d = std::numeric_limits<double>::infinity();
    for (const auto& s : f.scene.person) d = std::min(d, geometry::distance_to_shape(s.shape, s.X_WS.inverse() * q));
    ASSERT_LE(d, 0.02) << "seed " << kSeed;
  }
  EXPECT_TRUE(arm.aabb_W.contains(arm.centroid_W));
  EXPECT_GT(out.timings.total_s, 0.0);
  // The octree is built on demand and its occupied leaves are the obstacle voxels.
  EXPECT_EQ(out.octree_build_s(), 0.0);
  const auto tree = out.octree();
  ASSERT_NE(tree, nullptr);
  std::vector<VoxelKey> expected = out.voxels;
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(occupied_voxels(*tree), expected);
  EXPECT_EQ(tree->getResolution(), 0.01);
  EXPECT_EQ(out.octree(), tree);  // cached until the next frame
}

TEST(ObstaclePipeline, TwoArmsStayTwoObstaclesAndMethodsAgree) {
  const Frame f = make_frame(test::Body::kTwoArms);
  ObstacleSet results[3];
  const InnerDeletion methods[3] = {InnerDeletion::kPaper, InnerDeletion::kFast, InnerDeletion::kNone};
  for (int m = 0; m < 3; ++m) {
    PipelineParams params = cell_params(0.02);
    params.inner_deletion = methods[m];
    ObstaclePipeline pipeline(params);
    pipeline.learn_static(f.empty, f.camera, f.scene.X_WC);
    ASSERT_EQ(pipeline.process(f.image, f.camera, f.scene.X_WC, f.scene.robot, 0.0, results[m]), FrameStatus::kOk);
    ASSERT_EQ(results[m].obstacles.size(), 2u) << inner_deletion_name(methods[m]) << " seed " << kSeed;
  }
  // The two hands are far apart: the hulls do not overlap (their AABBs are disjoint in y).
  const auto& a = results[1].obstacles[0].aabb_W;
  const auto& b = results[1].obstacles[1].aabb_W;
  EXPECT_FALSE(a.intersects(b));
  // Same hulls whichever deletion ran; fewer points given to QuickHull with deletion.
  for (int k = 0; k < 2; ++k) {
    const auto& paper = results[0].obstacles[k];
    const auto& fast = results[1].obstacles[k];
    const auto& none = results[2].obstacles[k];
    EXPECT_EQ(paper.voxels_after_deletion, fast.voxels_after_deletion);
    EXPECT_LT(fast.voxels_after_deletion, none.voxels_after_deletion);
    EXPECT_EQ(fast.hull_W.vertex_count(), none.hull_W.vertex_count());
    // Equal up to the summation order over QuickHull's triangulation of coplanar faces.
    EXPECT_NEAR(fast.hull_W.volume(), none.hull_W.volume(), 1e-12 * none.hull_W.volume());
    EXPECT_NEAR(paper.hull_W.volume(), none.hull_W.volume(), 1e-12 * none.hull_W.volume());
  }
}

// Voxels are found on a bitmap over the crop box when it is small enough, with a hash set
// otherwise: the same points (a frame's obstacle points) through both give the same voxels in the
// same order, so the same clusters and hulls.
TEST(ObstaclePipeline, CropBoxBitmapAndHashSetGiveTheSameVoxels) {
  const Frame f = make_frame(test::Body::kUpperBody);
  ObstaclePipeline filter(cell_params(0.01));
  filter.learn_static(f.empty, f.camera, f.scene.X_WC);
  ObstacleSet filtered;
  ASSERT_EQ(filter.process(f.image, f.camera, f.scene.X_WC, f.scene.robot, 0.0, filtered), FrameStatus::kOk);
  const std::vector<Eigen::Vector3f> points(filter.obstacle_points().begin(), filter.obstacle_points().end());
  ASSERT_GT(points.size(), 1000u);
  const PointCloud cloud{points, static_cast<int>(points.size()), 1};
  PipelineParams small = cell_params(0.01);
  small.cloud_min_range_m = 0.0;
  PipelineParams huge = small;
  huge.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-300.0), Eigen::Vector3d::Constant(300.0));
  ObstacleSet a;
  ObstacleSet b;
  ObstaclePipeline dense(small);
  ObstaclePipeline hashed(huge);
  for (int frame = 0; frame < 2; ++frame) {  // the bitmap is clear again for the next frame
    ASSERT_EQ(dense.process(cloud, Eigen::Isometry3d::Identity(), {}, 0.0, a), FrameStatus::kOk);
    ASSERT_EQ(hashed.process(cloud, Eigen::Isometry3d::Identity(), {}, 0.0, b), FrameStatus::kOk);
    EXPECT_EQ(a.counts.obstacle_points, static_cast<long>(points.size()));
    EXPECT_EQ(a.counts.voxels, b.counts.voxels);
    EXPECT_EQ(a.voxels, b.voxels);
    ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
    for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
      const auto va = a.obstacles[k].hull_W.vertices();
      const auto vb = b.obstacles[k].hull_W.vertices();
      ASSERT_EQ(va.size(), vb.size());
      for (std::size_t i = 0; i < va.size(); ++i) EXPECT_EQ(va[i], vb[i]);
    }
  }
}

// Frames from the pose the static scene was learned at settle most pixels by their depth value
// alone (out of range, cropped, known background). A second pipeline whose known-background pixels belong to another
// pose (learned from an image without a single valid pixel, so its static map is the same) takes the full path for
// every pixel: both must give exactly the same result.
TEST(ObstaclePipeline, KnownBackgroundPixelsChangeNothing) {
  const std::pair<test::Body, double> cases[] = {{test::Body::kOneArm, 0.01}, {test::Body::kUpperBody, 0.02}};
  for (const auto& [body, res] : cases) {
    {
      const Frame f = make_frame(body);
      // `full` forgets the empty cell's view of the workspace too, so that a third of its rays, which return
      // nothing in this floorless cell, count as unseen: blindness is not what this test compares.
      PipelineParams params = cell_params(res);
      params.max_blind_fraction = 1.0;
      ObstaclePipeline fast(params);
      ObstaclePipeline full(params);
      fast.learn_static(f.empty, f.camera, f.scene.X_WC);
      full.learn_static(f.empty, f.camera, f.scene.X_WC);
      DepthImage blind = f.empty;
      std::fill(blind.pixels.begin(), blind.pixels.end(), 0);
      Eigen::Isometry3d elsewhere = f.scene.X_WC;
      elsewhere.translation().x() += 1.0;
      full.learn_static(blind, f.camera, elsewhere);
      ASSERT_EQ(fast.static_voxel_count(), full.static_voxel_count());
      for (const unsigned seed : {kSeed, kSeed + 20, kSeed + 21}) {
        const DepthImage image = test::render_depth(f.camera, f.scene.X_WC, test::all_shapes(f.scene), seed);
        ObstacleSet a;
        ObstacleSet b;
        ASSERT_EQ(fast.process(image, f.camera, f.scene.X_WC, f.scene.robot, 0.0, a), FrameStatus::kOk);
        ASSERT_EQ(full.process(image, f.camera, f.scene.X_WC, f.scene.robot, 0.0, b), FrameStatus::kOk);
        EXPECT_EQ(a.counts.invalid, b.counts.invalid) << "seed " << seed;
        EXPECT_EQ(a.counts.out_of_range, b.counts.out_of_range) << "seed " << seed;
        EXPECT_EQ(a.counts.cropped, b.counts.cropped) << "seed " << seed;
        EXPECT_EQ(a.counts.static_removed, b.counts.static_removed) << "seed " << seed;
        EXPECT_EQ(a.counts.self_removed, b.counts.self_removed) << "seed " << seed;
        EXPECT_GT(a.counts.static_removed, 10000) << "seed " << seed;
        ASSERT_TRUE(std::equal(fast.obstacle_points().begin(), fast.obstacle_points().end(),
                               full.obstacle_points().begin(), full.obstacle_points().end()))
            << "seed " << seed;
        EXPECT_EQ(a.voxels, b.voxels) << "seed " << seed;
        ASSERT_EQ(a.obstacles.size(), b.obstacles.size()) << "seed " << seed;
        for (std::size_t k = 0; k < a.obstacles.size(); ++k) {
          const auto va = a.obstacles[k].hull_W.vertices();
          const auto vb = b.obstacles[k].hull_W.vertices();
          EXPECT_TRUE(std::equal(va.begin(), va.end(), vb.begin(), vb.end())) << "seed " << seed;
        }
      }
    }
  }
}

TEST(ObstaclePipeline, StaticShapesCropAndBadFrames) {
  const Frame f = make_frame(test::Body::kOneArm);
  PipelineParams params = cell_params(0.02);
  // Without a learned empty cell every missing return is unseen workspace: a third of this floorless cell's.
  params.max_blind_fraction = 1.0;
  ObstaclePipeline pipeline(params);
  // Known shapes instead of learning: the table and wall go, the arm stays.
  pipeline.add_static_shapes(f.scene.static_shapes);
  ObstacleSet out;
  ASSERT_EQ(pipeline.process(f.image, f.camera, f.scene.X_WC, f.scene.robot, 0.0, out), FrameStatus::kOk);
  EXPECT_EQ(out.obstacles.size(), 1u);
  // Without self filtering, the robot becomes an obstacle of its own (a concave one, split into parts).
  ASSERT_EQ(pipeline.process(f.image, f.camera, f.scene.X_WC, {}, 0.0, out), FrameStatus::kOk);
  EXPECT_EQ(out.counts.clusters, 2);
  EXPECT_GE(out.obstacles.size(), 2u);
  EXPECT_EQ(out.counts.self_removed, 0);

  DepthImage wrong = f.image;
  wrong.width = 100;
  EXPECT_EQ(pipeline.process(wrong, f.camera, f.scene.X_WC, {}, 0.0, out), FrameStatus::kBadInput);
  EXPECT_TRUE(out.obstacles.empty());
  DepthImage blind = f.image;
  std::fill(blind.pixels.begin(), blind.pixels.end(), 0);
  EXPECT_EQ(pipeline.process(blind, f.camera, f.scene.X_WC, {}, 0.0, out), FrameStatus::kNoValidPoints);
  DepthImage far = f.image;
  std::fill(far.pixels.begin(), far.pixels.end(), 9000);  // 9 m: beyond the Kinect's 4.5 m
  EXPECT_EQ(pipeline.process(far, f.camera, f.scene.X_WC, {}, 0.0, out), FrameStatus::kNoValidPoints);
  EXPECT_EQ(out.counts.out_of_range, 512 * 424);
  Eigen::Isometry3d nan_pose = f.scene.X_WC;
  nan_pose.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(pipeline.process(f.image, f.camera, nan_pose, {}, 0.0, out), FrameStatus::kBadInput);
  EXPECT_EQ(pipeline.process(PointCloud{}, Eigen::Isometry3d::Identity(), {}, 0.0, out), FrameStatus::kBadInput);
  PointCloud nan_cloud{
      {Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()), Eigen::Vector3f::Zero()}, 2, 1};
  EXPECT_EQ(pipeline.process(nan_cloud, Eigen::Isometry3d::Identity(), {}, 0.0, out), FrameStatus::kNoValidPoints);
  EXPECT_EQ(out.counts.invalid, 2);
}

TEST(ObstaclePipeline, RejectsBadParameters) {
  auto expect_bad = [](auto edit) {
    PipelineParams p;
    edit(p);
    EXPECT_THROW(ObstaclePipeline{p}, InputError);
  };
  expect_bad([](PipelineParams& p) { p.resolution_m = 0.0; });
  expect_bad([](PipelineParams& p) { p.resolution_m = std::numeric_limits<double>::quiet_NaN(); });
  expect_bad(
      [](PipelineParams& p) { p.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1)); });
  expect_bad([](PipelineParams& p) {
    p.resolution_m = 0.001;
    p.crop_W.max().x() = 40.0;  // beyond 32.768 m, the key range at 1 mm
  });
  expect_bad([](PipelineParams& p) { p.min_cluster_voxels = 0; });
  expect_bad([](PipelineParams& p) { p.self_padding_m = -0.1; });
}

TEST(ObstaclePipeline, FivePeopleCloudGivesSeveralObstacles) {
  const auto path = test::shared_data("clouds/five_people.pcd");
  if (path.empty()) GTEST_SKIP();
  const PointCloud cloud = io::read_pcd(path);
  PipelineParams params;
  params.resolution_m = 0.05;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-3, -3, 0.5), Eigen::Vector3d(3, 3, 6));
  params.min_cluster_voxels = 20;
  ObstaclePipeline pipeline(params);
  ObstacleSet out;
  ASSERT_EQ(pipeline.process(cloud, Eigen::Isometry3d::Identity(), {}, 0.0, out), FrameStatus::kOk);
  EXPECT_EQ(out.counts.invalid, 68125);  // the NaN points of the file
  EXPECT_GE(out.obstacles.size(), 2u);
  long voxels = 0;
  for (const auto& o : out.obstacles) {
    voxels += o.voxel_count;
    for (const VoxelKey& k : out.voxels_of(o)) ASSERT_TRUE(inside_hull(o.hull_W, voxel_centre(k, 0.05)));
  }
  EXPECT_EQ(voxels + out.counts.noise_voxels, out.counts.voxels);

  // Qhull, as the published method runs it, gives every cluster the same hull vertices as the exact default
  // (whole clusters: the two triangulate coplanar faces differently, so a split could differ).
  params.max_hull_gap_m = std::numeric_limits<double>::infinity();
  ObstaclePipeline whole(params);
  ASSERT_EQ(whole.process(cloud, Eigen::Isometry3d::Identity(), {}, 0.0, out), FrameStatus::kOk);
  params.hull_method = HullMethod::kQhull;
  ObstaclePipeline with_qhull(params);
  ObstacleSet q;
  ASSERT_EQ(with_qhull.process(cloud, Eigen::Isometry3d::Identity(), {}, 0.0, q), FrameStatus::kOk);
  ASSERT_EQ(q.obstacles.size(), out.obstacles.size());
  auto sorted_vertices = [](const geometry::ConvexPolytope& hull) {
    std::vector<std::array<double, 3>> v;
    for (const Eigen::Vector3d& p : hull.vertices()) v.push_back({p.x(), p.y(), p.z()});
    std::sort(v.begin(), v.end());
    return v;
  };
  for (std::size_t i = 0; i < out.obstacles.size(); ++i) {
    EXPECT_EQ(sorted_vertices(q.obstacles[i].hull_W), sorted_vertices(out.obstacles[i].hull_W)) << "cluster " << i;
  }
}

}  // namespace
}  // namespace veer::perception
