// Voxel boxes: the grid snapping, and the three descriptions of one box obstacle (voxels, hull, shape)
// agree.
#include "support/voxel_boxes.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "veer/perception/voxel_hull.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::test {
namespace {

constexpr double kResolution = 0.01;

TEST(VoxelBoxes, SnapOutwardsToTheGrid) {
  const VoxelBox b = voxel_box(Eigen::Vector3d(0.012, -0.031, 0.0), Eigen::Vector3d(0.048, 0.001, 0.02), kResolution);
  EXPECT_TRUE(b.min_W(kResolution).isApprox(Eigen::Vector3d(0.01, -0.04, 0.0)));
  EXPECT_TRUE(b.max_W(kResolution).isApprox(Eigen::Vector3d(0.05, 0.01, 0.02)));
  EXPECT_EQ(b.lo.x(), perception::kVoxelKeyOffset + 1);
  EXPECT_EQ(b.hi.x(), perception::kVoxelKeyOffset + 4);
  // A flat box still has one layer of voxels.
  const VoxelBox flat = voxel_box(Eigen::Vector3d(0.0, 0.0, 0.02), Eigen::Vector3d(0.01, 0.01, 0.02), kResolution);
  EXPECT_EQ(flat.lo.z(), flat.hi.z());
}

TEST(VoxelBoxes, VoxelsHullAndShapeDescribeTheSameBox) {
  const VoxelBox boxes[] = {voxel_box(Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(0.36, -0.1, 0.13), kResolution),
                            voxel_box(Eigen::Vector3d(-0.5, 0.2, 0.0), Eigen::Vector3d(-0.49, 0.4, 0.05), kResolution)};
  const perception::ObstacleSet set = make_obstacles(boxes, kResolution);
  EXPECT_EQ(set.status, perception::FrameStatus::kOk);
  ASSERT_EQ(set.obstacles.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const VoxelBox& b = boxes[i];
    const perception::Obstacle& o = set.obstacles[i];
    const Eigen::Vector3d size = b.max_W(kResolution) - b.min_W(kResolution);
    const Eigen::Vector3i cells = b.hi - b.lo + Eigen::Vector3i::Ones();
    EXPECT_EQ(o.voxel_count, cells.prod());
    EXPECT_EQ(o.hull_W.vertex_count(), 8);
    EXPECT_NEAR(o.hull_W.volume(), size.prod(), 1e-12);
    EXPECT_TRUE(o.aabb_W.min().isApprox(b.min_W(kResolution), 1e-12));
    EXPECT_TRUE(o.aabb_W.max().isApprox(b.max_W(kResolution), 1e-12));
    const geometry::PlacedShape shape = b.shape(kResolution);
    EXPECT_TRUE(shape.X_WS.translation().isApprox(o.centroid_W, 1e-12));
    EXPECT_TRUE((2.0 * std::get<geometry::Box>(shape.shape).half_extents).isApprox(size, 1e-12));
    // The same hull, vertex for vertex, as the hull of every voxel (the copies this replaced built that one).
    const geometry::ConvexPolytope all = perception::voxel_hull(set.voxels_of(o), kResolution);
    ASSERT_EQ(all.vertex_count(), o.hull_W.vertex_count());
    for (int v = 0; v < all.vertex_count(); ++v) EXPECT_EQ(all.vertices()[v], o.hull_W.vertices()[v]);
    EXPECT_TRUE(std::ranges::equal(all.triangles(), o.hull_W.triangles()));
    for (const perception::VoxelKey& k : set.voxels_of(o)) {
      const Eigen::Vector3d c = perception::voxel_centre(k, kResolution);
      EXPECT_TRUE(o.aabb_W.contains(c));
    }
  }
}

}  // namespace
}  // namespace veer::test
