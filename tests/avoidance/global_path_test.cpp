// The global path against the static scene, checked by dense ground truth; and the scenario files' `plan` field.
#include "veer/avoidance/global_path.hpp"

#include <gtest/gtest.h>

#include "support/dense_truth.hpp"
#include "veer/error.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/motion_bound.hpp"

namespace veer::avoidance {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

VectorXd arm(double s0) {
  VectorXd q(7);
  q << s0, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0;
  return q;
}

// A post where the outstretched hand passes halfway through a sweep about the shoulder.
geometry::PlacedShape post_across(const robot::RobotModel& robot, const VectorXd& q) {
  robot::LinkPoses poses(robot.chain);
  robot::forward_kinematics(robot.chain, std::span<const double>(q.data(), 7), poses);
  const auto& hand = robot.collision.shapes.back();
  geometry::PlacedShape post{geometry::Box::from_size(Vector3d(0.08, 0.08, 0.25))};
  post.X_WS.translation() = (poses.X_WL[hand.link] * hand.X_LS).translation();
  return post;
}

TEST(GlobalPath, GoesAroundTheStaticSceneAndKeepsTheClearance) {
  const robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  const robot::MotionBound bound(robot.chain, robot.collision);
  const VectorXd start = arm(-0.6);
  const VectorXd goal = arm(0.6);
  const geometry::PlacedShape post = post_across(robot, arm(0.0));
  const std::array<VectorXd, 2> straight = {start, goal};
  ASSERT_TRUE(test::dense_truth(robot.chain, robot.collision, bound, straight, std::span(&post, 1), 0.0, 1e-3).collides)
      << "the straight path must hit the post";
  for (std::uint32_t seed : {1u, 2u}) {
    const double clearance = 0.02;
    const planning::PlanResult r =
        plan_global_path(robot, std::span(&post, 1), start, goal, clearance, planning::global_planner_options(), seed);
    ASSERT_EQ(r.status, planning::PlanStatus::kSolved) << "seed " << seed;
    EXPECT_EQ(r.path->front(), start);
    EXPECT_EQ(r.path->back(), goal);
    const test::DenseTruth truth = test::dense_truth(robot.chain, robot.collision, bound, r.path->waypoints(),
                                                     std::span(&post, 1), 0.0, 5e-4, false);
    EXPECT_GT(truth.min_clearance, clearance - 5e-4) << "seed " << seed;
    for (const VectorXd& w : r.path->waypoints()) {
      EXPECT_TRUE(robot.chain.within_limits(std::span<const double>(w.data(), 7))) << "seed " << seed;
    }
  }
  EXPECT_THROW((void)plan_global_path(robot, std::span(&post, 1), start, goal, -1.0), InputError);
}

}  // namespace
}  // namespace veer::avoidance
