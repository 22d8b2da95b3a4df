// Local goal against closed forms (a 1-D obstacle with a known Lipschitz constant) and against a
// dense scan of the planar arm's exact clearance along the path.
#include "veer/planning/local_goal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_spaces.hpp"
#include "veer/error.hpp"

namespace veer::planning {
namespace {

Eigen::VectorXd v1(double x) { return Eigen::VectorXd::Constant(1, x); }

// Obstacle of radius 1 at q = 5 on a line: clearance |q - 5| - 1 changes at most 1 per rad.
double line_clearance(const Eigen::VectorXd& q) { return std::abs(q(0) - 5.0) - 1.0; }

TEST(LocalGoal, SkipsAheadByTheMotionBoundToTheFirstClearConfiguration) {
  const JointPath path({v1(0.0), v1(10.0)});
  LocalGoalOptions o;
  o.safe_distance_m = 0.3;
  o.margin_m = 0.2;  // required clearance 0.5: first clear at q = 6.5
  o.resolution = 0.01;
  const auto bound = [](const Eigen::VectorXd&, double distance) { return distance; };
  const LocalGoal g = find_local_goal(path, path.position_at(4.5), line_clearance, o, bound);
  EXPECT_EQ(g.status, LocalGoalStatus::kFound);
  // 4.5 (clearance -0.5, skip 1.0) -> 5.5 (-0.5, skip 1.0) -> 6.5 (0.5, clear).
  EXPECT_EQ(g.samples, 3u);
  EXPECT_DOUBLE_EQ(g.s, 6.5);
  EXPECT_DOUBLE_EQ(g.clearance_m, 0.5);
  // Without a motion bound the search walks at the resolution and lands within one step of it.
  const LocalGoal slow = find_local_goal(path, path.position_at(4.5), line_clearance, o);
  EXPECT_EQ(slow.status, LocalGoalStatus::kFound);
  EXPECT_GE(slow.s, 6.5 - 1e-9);
  EXPECT_LT(slow.s, 6.5 + o.resolution);
  EXPECT_GT(slow.samples, 150u);
}

TEST(LocalGoal, GoalIsTheCandidateWhenNothingBeforeItIsClear) {
  const JointPath path({v1(0.0), v1(1.0), v1(2.0)});
  LocalGoalOptions o;
  o.safe_distance_m = 0.1;
  o.margin_m = 0.0;
  // Clear only at the very end.
  const auto ramp = [](const Eigen::VectorXd& q) { return q(0) - 1.9; };
  const LocalGoal g = find_local_goal(path, PathPosition{0, 0.5}, ramp, o);
  EXPECT_EQ(g.status, LocalGoalStatus::kGoal);
  EXPECT_EQ(g.q, path.back());
  EXPECT_EQ(g.position.segment, 1);
  EXPECT_EQ(g.position.t, 1.0);
  const auto blocked = [](const Eigen::VectorXd&) { return 0.05; };
  const LocalGoal b = find_local_goal(path, PathPosition{0, 0.5}, blocked, o);
  EXPECT_EQ(b.status, LocalGoalStatus::kGoalBlocked);
  EXPECT_EQ(b.q, path.back());
  const auto unknown = [](const Eigen::VectorXd&) { return std::numeric_limits<double>::quiet_NaN(); };
  EXPECT_EQ(find_local_goal(path, PathPosition{0, 0.5}, unknown, o).status, LocalGoalStatus::kGoalBlocked);
}

TEST(LocalGoal, ThePathsGoalNeedsTheSafeDistanceButNotTheMargin) {
  // The arm stops at the path's goal: a goal between the safe distance and safe distance + margin is reachable,
  // one below the safe distance is not; a configuration before the goal still needs the margin.
  const JointPath path({v1(0.0), v1(1.0), v1(2.0)});
  LocalGoalOptions o;
  o.safe_distance_m = 0.1;
  o.margin_m = 0.05;
  for (const double at_goal : {0.12, 0.1, 0.099}) {
    SCOPED_TRACE(testing::Message() << "clearance at the goal " << at_goal);
    // Rising to `at_goal` at the end: nothing before it reaches safe distance + margin.
    const auto rising = [at_goal](const Eigen::VectorXd& q) { return at_goal - 0.05 * (2.0 - q(0)); };
    const LocalGoal g = find_local_goal(path, PathPosition{0, 0.5}, rising, o);
    EXPECT_EQ(g.status, at_goal >= o.safe_distance_m ? LocalGoalStatus::kGoal : LocalGoalStatus::kGoalBlocked);
    EXPECT_EQ(g.q, path.back());
  }
  const auto wide = [](const Eigen::VectorXd& q) { return q(0) < 1.5 ? 0.0 : 0.16; };
  const LocalGoal before = find_local_goal(path, PathPosition{0, 0.5}, wide, o);
  EXPECT_EQ(before.status, LocalGoalStatus::kFound);
  EXPECT_LT(before.s, 2.0);
}

TEST(LocalGoal, SampleLimitAndBadOptionsFailSafe) {
  const JointPath path({v1(0.0), v1(10.0)});
  LocalGoalOptions o;
  o.max_samples = 3;
  const LocalGoal g = find_local_goal(path, PathPosition{0, 0.45}, line_clearance, o);
  EXPECT_EQ(g.status, LocalGoalStatus::kSampleLimit);
  EXPECT_EQ(g.samples, 3u);
  LocalGoalOptions bad = o;
  bad.resolution = 0.0;
  EXPECT_THROW((void)find_local_goal(path, PathPosition{0, 0.5}, line_clearance, bad), InputError);
  bad = o;
  bad.safe_distance_m = -1.0;
  EXPECT_THROW((void)find_local_goal(path, PathPosition{0, 0.5}, line_clearance, bad), InputError);
  EXPECT_THROW((void)find_local_goal(path, PathPosition{1, 0.5}, line_clearance, o), InputError);
  EXPECT_THROW((void)find_local_goal(path, PathPosition{0, 0.5}, ClearanceFunction{}, o), InputError);
}

TEST(LocalGoal, PlanarArmGoalIsTheFirstClearConfigurationOfADenseScan) {
  const test::PlanarArm arm({0.5, 0.4, 0.3}, {{Eigen::Vector2d(0.0, 0.9), 0.15}}, 0.02);
  const JointPath path({Eigen::Vector3d(0.2, 0.3, 0.2), Eigen::Vector3d(2.6, -0.3, -0.2)});
  const auto clearance = [&](const Eigen::VectorXd& q) { return arm.clearance(q); };
  // The predicted collision (what the path checker reports): first overlap along the path.
  const double fine = 1e-4;
  double s_collision = -1.0;
  for (double s = 0.0; s <= path.length(); s += fine) {
    if (clearance(path.at(s)) < 0.0) {
      s_collision = s;
      break;
    }
  }
  ASSERT_GT(s_collision, 0.0);
  LocalGoalOptions o;
  o.safe_distance_m = 0.08;
  o.margin_m = 0.04;
  o.resolution = 0.005;
  const double required = o.safe_distance_m + o.margin_m;
  double s_ref = -1.0;
  for (double s = s_collision; s <= path.length(); s += fine) {
    if (clearance(path.at(s)) >= required) {
      s_ref = s;
      break;
    }
  }
  ASSERT_GT(s_ref, s_collision);
  const auto bound = [&](const Eigen::VectorXd&, double distance) { return arm.safe_step(distance); };
  for (const bool with_bound : {true, false}) {
    const LocalGoal g = with_bound ? find_local_goal(path, path.position_at(s_collision), clearance, o, bound)
                                   : find_local_goal(path, path.position_at(s_collision), clearance, o);
    ASSERT_EQ(g.status, LocalGoalStatus::kFound) << "bound " << with_bound;
    EXPECT_GE(g.clearance_m, required);
    EXPECT_GE(g.s, s_ref - fine) << "bound " << with_bound;
    EXPECT_LT(g.s, s_ref + o.resolution) << "bound " << with_bound;
    EXPECT_EQ(g.q, path.at(g.position));
  }
}

}  // namespace
}  // namespace veer::planning
