// The planners' checkers against brute-force GJK and dense sampling on Baxter's left arm.
#include "veer/avoidance/obstacle_checker.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/dense_truth.hpp"
#include "support/voxel_boxes.hpp"
#include "veer/avoidance/static_obstacles.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/motion_bound.hpp"

namespace veer::avoidance {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kResolution = 0.01;

struct Fixture {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  robot::MotionBound bound{robot.chain, robot.collision};
  test::VoxelBox block = test::voxel_box(Vector3d(0.55, 0.25, -0.05), Vector3d(0.75, 0.45, 0.15), kResolution);
  perception::ObstacleSet set = test::make_obstacles(std::span(&block, 1), kResolution);
  geometry::PlacedShape block_shape = block.shape(kResolution);
  geometry::PlacedShape floor{geometry::Box::from_size(Vector3d(2.0, 2.0, 0.05))};

  Fixture() { floor.X_WS.translation() = Vector3d(0.7, 0.3, -0.3); }

  [[nodiscard]] VectorXd random_q(std::mt19937& rng) const {
    VectorXd q(7);
    for (int j = 0; j < 7; ++j) {
      const double lo = robot.chain.lower_limits()[j];
      const double hi = robot.chain.upper_limits()[j];
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    return q;
  }
  [[nodiscard]] double brute_force(const VectorXd& q, const geometry::PlacedShape& shape, double margin) const {
    robot::LinkPoses poses(robot.chain);
    robot::forward_kinematics(robot.chain, std::span<const double>(q.data(), 7), poses);
    return test::brute_force_distance(robot.collision, poses, std::span(&shape, 1), margin);
  }
};

TEST(ObstacleChecker, ClearancesMatchBruteForce) {
  Fixture f;
  ObstacleChecker owner(f.robot.chain, f.robot.collision, static_obstacle_set(std::span(&f.floor, 1)));
  const double margin = 0.02;
  const ObstacleQuery checker = owner.query({&f.set, 0.05, margin, 0.01});
  const std::uint32_t seed = 11;
  std::mt19937 rng(seed);
  for (int i = 0; i < 60; ++i) {
    const VectorXd q = f.random_q(rng);
    const double dyn = f.brute_force(q, f.block_shape, margin);
    const double stat = f.brute_force(q, f.floor, 0.0);
    // The hull is the voxel union's hull, identical to the box here; GJK tolerances only.
    if (dyn > 1e-4) {
      EXPECT_NEAR(checker.clearance(q), dyn, 1e-6) << "seed " << seed << " sample " << i;
    }
    if (stat > 1e-4) {
      EXPECT_NEAR(checker.static_clearance(q), stat, 1e-6) << "seed " << seed << " sample " << i;
    }
    EXPECT_EQ(checker.is_valid(q), dyn >= 0.05 && stat >= 0.01) << "seed " << seed << " sample " << i;
  }
}

TEST(ObstacleChecker, MotionsAgreeWithDenseGroundTruth) {
  Fixture f;
  ObstacleChecker owner(f.robot.chain, f.robot.collision, static_obstacle_set(std::span(&f.floor, 1)));
  const double required = 0.03;
  const ObstacleQuery checker = owner.query({&f.set, required, 0.0, 0.0});
  const std::uint32_t seed = 17;
  std::mt19937 rng(seed);
  int valid = 0;
  int invalid = 0;
  const std::array<geometry::PlacedShape, 2> shapes = {f.block_shape, f.floor};
  for (int i = 0; i < 40 && (valid < 8 || invalid < 8); ++i) {
    const VectorXd a = f.random_q(rng);
    const VectorXd b = a + 0.3 * (f.random_q(rng) - a);
    if (!checker.is_valid(a)) continue;
    const std::array<VectorXd, 2> segment = {a, b};
    // Ground truth against the block grown by the required clearance and the floor (required 0 there).
    const bool block_hit =
        test::dense_truth(f.robot.chain, f.robot.collision, f.bound, segment, std::span(&shapes[0], 1), required, 5e-4)
            .collides;
    const bool floor_hit =
        test::dense_truth(f.robot.chain, f.robot.collision, f.bound, segment, std::span(&shapes[1], 1), 0.0, 5e-4)
            .collides;
    const bool ok = checker.is_motion_valid(a, b);
    if (block_hit || floor_hit) {
      EXPECT_FALSE(ok) << "seed " << seed << " sample " << i << ": a missed collision";
    }
    (ok ? valid : invalid) += 1;
    const double fraction = checker.valid_fraction(a, b);
    EXPECT_GE(fraction, 0.0);
    EXPECT_LE(fraction, 1.0);
    if (!ok) {
      EXPECT_LT(fraction, 1.0);
      // The proven prefix really is free.
      const std::array<VectorXd, 2> prefix = {a, VectorXd(a + fraction * (b - a))};
      EXPECT_FALSE(
          test::dense_truth(f.robot.chain, f.robot.collision, f.bound, prefix, std::span(&shapes[0], 1), required, 5e-4)
              .collides)
          << "seed " << seed << " sample " << i;
    }
  }
  EXPECT_GT(valid, 0) << "seed " << seed << ": the sample should contain free motions";
  EXPECT_GT(invalid, 0) << "seed " << seed << ": the sample should contain blocked motions";
}

TEST(ObstacleChecker, WithoutObstacleDataNothingIsValid) {
  Fixture f;
  ObstacleChecker owner(f.robot.chain, f.robot.collision, perception::ObstacleSet{});
  const ObstacleQuery checker = owner.query(CheckRequest{});
  const VectorXd q = VectorXd::Zero(7);
  EXPECT_FALSE(checker.is_valid(q));
  EXPECT_EQ(checker.clearance(q), -std::numeric_limits<double>::infinity());
  EXPECT_FALSE(checker.is_motion_valid(q, q));
  EXPECT_EQ(checker.valid_fraction(q, q), 0.0);
  const ObstacleQuery with_set = owner.query({&f.set});
  VectorXd out = q;
  out[1] = 10.0;  // beyond the joint limit
  EXPECT_FALSE(with_set.is_valid(out));
  EXPECT_FALSE(with_set.is_valid(VectorXd::Zero(6)));
}

}  // namespace
}  // namespace veer::avoidance
