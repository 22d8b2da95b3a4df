// What the obstacle tracker (avoidance::ObstacleTracker) makes of perception's centroids when the arm hides part of
// an obstacle: the centroid is that of the visible voxels, so a still box whose visible part shrinks seems to move.
// These cases measure the figures against closed forms (the mean of the visible voxel columns, the tracker's
// exponential smoothing); an estimator that is not fooled must bring the still box's speed to zero, give the
// emerging forearm its full speed and keep the moving hand's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "veer/avoidance/obstacle_motion.hpp"
#include "veer/perception/voxel_obstacles.hpp"

namespace veer::perception {
namespace {

constexpr double kVoxel = 0.01;     // m
constexpr double kDt = 1.0 / 30.0;  // s, a Kinect V2's frame interval
constexpr int kFrames = 8;

// The voxels a depth camera sees of a box face `width` x `height` voxels (one voxel thick), shifted by `shift`
// voxels along x, without its first `hidden` columns (behind the arm).
ObstacleSet face(int width, int height, int shift, int hidden, double t) {
  ObstacleSet set;
  set.resolution_m = kVoxel;
  set.status = FrameStatus::kOk;
  set.timestamp_s = t;
  std::vector<VoxelKey> keys;
  for (int i = hidden; i < width; ++i) {
    for (int k = 0; k < height; ++k) {
      keys.push_back({static_cast<std::uint16_t>(kVoxelKeyOffset + 50 + shift + i),
                      static_cast<std::uint16_t>(kVoxelKeyOffset + 80),
                      static_cast<std::uint16_t>(kVoxelKeyOffset + k)});
    }
  }
  add_voxel_obstacle(keys, set);
  return set;
}

// The tracker's smoothed estimate after each measured centroid speed (m/s) of `measured`, starting from zero.
std::vector<double> smoothed(const std::vector<double>& measured, double weight) {
  std::vector<double> out;
  double v = 0.0;
  for (double m : measured) out.push_back(v += weight * (m - v));
  return out;
}

// Feeds the frames to a tracker with the default options; returns the reported velocity of the one obstacle of each
// frame after the first.
std::vector<Eigen::Vector3d> track(const std::vector<ObstacleSet>& frames) {
  avoidance::ObstacleTracker tracker;
  std::vector<Eigen::Vector3d> v;
  for (const ObstacleSet& f : frames) {
    const auto velocities = tracker.update(f);
    EXPECT_EQ(velocities.size(), 1u);
    EXPECT_EQ(tracker.tracked()[0], &f == &frames.front() ? 0 : 1);
    if (&f != &frames.front()) v.push_back(velocities[0]);
  }
  return v;
}

TEST(PartlyHiddenVelocity, AStillBoxWhoseVisiblePartShrinksSeemsToMoveAtHalfTheHidingEdgesSpeed) {
  // A 40 x 20 cm face; the arm's edge sweeps across it at 3 voxels a frame (0.9 m/s), hiding column after column.
  constexpr int kEdgeVoxelsPerFrame = 3;
  std::vector<ObstacleSet> frames;
  for (int f = 0; f < kFrames; ++f) frames.push_back(face(40, 20, 0, kEdgeVoxelsPerFrame * f, f * kDt));
  // Closed form: the visible columns are [3f, 40), their mean moves 1.5 voxels a frame.
  const double centroid_speed = 0.5 * kEdgeVoxelsPerFrame * kVoxel / kDt;
  const std::vector<double> expected =
      smoothed(std::vector<double>(kFrames - 1, centroid_speed), avoidance::TrackerOptions{}.smoothing);
  const std::vector<Eigen::Vector3d> v = track(frames);
  ASSERT_EQ(v.size(), expected.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_NEAR(v[k].x(), expected[k], 1e-9) << "frame " << k + 1;
    EXPECT_NEAR(v[k].y(), 0.0, 1e-9);
    EXPECT_NEAR(v[k].z(), 0.0, 1e-9);
    std::printf("still box, edge hiding it at %.2f m/s: frame %zu reports %.4f m/s (truth 0)\n",
                kEdgeVoxelsPerFrame * kVoxel / kDt, k + 1, v[k].norm());
  }
}

TEST(PartlyHiddenVelocity, AForearmComingOutFromBehindTheArmSeemsToMoveAtHalfItsSpeed) {
  // A 30 x 8 cm forearm moving +x at 3 voxels a frame (0.9 m/s); the arm hides every column left of column 24, so
  // only the part beyond it shows: its trailing end stays at the arm's edge while its leading end moves.
  constexpr int kVoxelsPerFrame = 3;
  constexpr int kEdge = 24;
  std::vector<ObstacleSet> frames;
  for (int f = 0; f < kFrames; ++f) {
    const int shift = kVoxelsPerFrame * f;
    frames.push_back(face(30, 8, shift, std::max(0, kEdge - shift), f * kDt));
  }
  // Closed form: the visible columns are [24, 3f + 30), their mean moves 1.5 voxels a frame.
  const double true_speed = kVoxelsPerFrame * kVoxel / kDt;
  const std::vector<double> expected =
      smoothed(std::vector<double>(kFrames - 1, 0.5 * true_speed), avoidance::TrackerOptions{}.smoothing);
  const std::vector<Eigen::Vector3d> v = track(frames);
  ASSERT_EQ(v.size(), expected.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_NEAR(v[k].x(), expected[k], 1e-9) << "frame " << k + 1;
    EXPECT_NEAR(v[k].y(), 0.0, 1e-9);
    std::printf("forearm at %.2f m/s coming out from behind the arm: frame %zu reports %.4f m/s\n", true_speed, k + 1,
                v[k].norm());
  }
}

TEST(PartlyHiddenVelocity, AHandMovingOneMetrePerSecondIsTrackedAtItsVoxelisedSpeed) {
  // An 8 cm cube's visible face (8 x 8 voxels) moving 1 m/s along x, in full view; its voxels move by the rounded
  // distance, 3 or 4 voxels a frame.
  constexpr double kSpeed = 1.0;
  std::vector<ObstacleSet> frames;
  std::vector<double> measured;
  int previous_shift = 0;
  for (int f = 0; f < kFrames; ++f) {
    const int shift = static_cast<int>(std::lround(kSpeed * f * kDt / kVoxel));
    frames.push_back(face(8, 8, shift, 0, f * kDt));
    if (f > 0) measured.push_back((shift - previous_shift) * kVoxel / kDt);
    previous_shift = shift;
  }
  const std::vector<double> expected = smoothed(measured, avoidance::TrackerOptions{}.smoothing);
  const std::vector<Eigen::Vector3d> v = track(frames);
  ASSERT_EQ(v.size(), expected.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    EXPECT_NEAR(v[k].x(), expected[k], 1e-9) << "frame " << k + 1;
    EXPECT_NEAR(v[k].y(), 0.0, 1e-9);
    std::printf("hand at %.2f m/s in full view: frame %zu reports %.4f m/s\n", kSpeed, k + 1, v[k].norm());
  }
}

}  // namespace
}  // namespace veer::perception
