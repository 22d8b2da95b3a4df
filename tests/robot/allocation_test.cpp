// The per-frame calls of the robot layer never allocate: the allocation counter linked into this
// program counts allocations while a hot loop runs.
#include <gtest/gtest.h>

#include <random>

#include "support/allocation_counter.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/robot/jacobian.hpp"
#include "veer/robot/motion_bound.hpp"

namespace veer::robot {
namespace {

TEST(Allocation, HotPathsDoNotAllocate) {
  const auto robot = baxter_arm(BaxterArm::kLeft, BaxterCollision::kDetailed, 0.02);
  const MotionBound bound(robot.chain, robot.collision);
  LinkPoses poses(robot.chain);
  std::vector<Eigen::Isometry3d> X_WS(robot.collision.shapes.size());
  Eigen::MatrixXd J(6, 7);
  std::vector<double> q(7, 0.1);
  std::vector<double> q_b(7, 0.3);
  std::vector<double> clearance(robot.chain.link_count(), 0.05);
  Eigen::Vector3d v;
  double sink = 0.0;
  {
    test::ExpectNoAllocation guard("the hot loop");
    for (int i = 0; i < 100; ++i) {
      q[i % 7] += 0.01;
      ASSERT_EQ(forward_kinematics(robot.chain, q, poses), KinematicsStatus::kOk);
      ASSERT_EQ(shape_poses(robot.collision, poses, X_WS), KinematicsStatus::kOk);
      ASSERT_EQ(geometric_jacobian(robot.chain, poses, 10, poses.X_WL[10].translation(), J), KinematicsStatus::kOk);
      ASSERT_EQ(point_velocity(robot.chain, poses, 10, poses.X_WL[10].translation(), q_b, v), KinematicsStatus::kOk);
      sink += bound.bound(q, q_b) + bound.bound(poses, q, q_b) + bound.max_step(poses, q, q_b, clearance) +
              bound.max_step(10, poses, q, q_b, 0.05) + v.x() + J(0, 0) + X_WS[3](0, 3);
    }
  }
  EXPECT_TRUE(std::isfinite(sink));
  // The counter works: a vector allocates.
  const long probe = test::allocation_count();
  std::vector<double>* v2 = new std::vector<double>(10);
  delete v2;
  EXPECT_GT(test::allocation_count(), probe);
}

}  // namespace
}  // namespace veer::robot
