#include "arm_executor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"

namespace veer::sim {
namespace {

Scenario crossing() { return io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml")); }

ArmExecutor executor_for(const Scenario& s) {
  return ArmExecutor(s.robot.chain, planning::JointPath(s.waypoints), plant_limits(s), s.speed_scale);
}

// The scenario's undisturbed motion, built directly (the reference the executor must reproduce).
planning::TimeParameterization undisturbed(const Scenario& s) {
  const planning::JointMotionLimits limits{
      Eigen::Map<const Eigen::VectorXd>(s.robot.chain.velocity_limits().data(), s.robot.chain.dof()),
      plant_limits(s).max_acceleration};
  return planning::TimeParameterization(planning::JointPath(s.waypoints), limits, s.speed_scale);
}

Decision with_action(Action action, double speed_factor = 1.0) {
  Decision d;
  d.action = action;
  d.speed_factor = speed_factor;
  return d;
}

TEST(ArmExecutor, TheArmTracksItsCommandWithinThePlantLimits) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  const PlantLimits limits = plant_limits(s);
  const double end = arm.trajectory().end_time();
  double worst_error = 0.0;
  for (double t = 0.01; t < end + 1.0; t += 0.01) {
    arm.advance_to(t);
    const planning::TrajectoryPoint p = arm.state();
    for (Eigen::Index j = 0; j < p.q.size(); ++j) {
      ASSERT_LE(std::abs(p.qdot[j]), limits.max_velocity[j] + 1e-9) << "t " << t;
      ASSERT_LE(std::abs(p.qddot[j]), limits.max_acceleration[j] + 1e-9) << "t " << t;
    }
    worst_error = std::max(worst_error, (p.q - arm.trajectory().state_at(t).q).cwiseAbs().maxCoeff());
  }
  EXPECT_LE(arm.plant().max_abs_jerk(), limits.max_jerk.maxCoeff() + 1e-9);
  EXPECT_GT(worst_error, 0.0);                                        // a real arm lags its command
  EXPECT_LT(worst_error, 0.05);                                       // by little
  EXPECT_LT((arm.state().q - s.goal()).cwiseAbs().maxCoeff(), 1e-4);  // and settles on the goal
}

TEST(ArmExecutor, AStopBrakesTheArmItselfAndHoldsWhereItComesToRest) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  const PlantLimits limits = plant_limits(s);
  arm.advance_to(0.8);
  const Eigen::VectorXd moving = arm.state().qdot;
  const Eigen::VectorXd at_stop = arm.state().q;
  ASSERT_GT(moving.cwiseAbs().maxCoeff(), 0.1) << "the stop must come at speed";
  arm.apply(with_action(Action::kStop, 0.0), 0.8);
  for (double t = 0.81; t < 2.5; t += 0.01) {
    arm.advance_to(t);
    const planning::TrajectoryPoint p = arm.state();
    for (Eigen::Index j = 0; j < p.q.size(); ++j) {
      ASSERT_LE(std::abs(p.qddot[j]), limits.max_acceleration[j] + 1e-9) << "t " << t;
      // Braking never reverses a joint.
      ASSERT_GE(p.qdot[j] * moving[j], -1e-9) << "t " << t << " joint " << j;
    }
  }
  EXPECT_LE(arm.plant().max_abs_jerk(), limits.max_jerk.maxCoeff() + 1e-9);
  const Eigen::VectorXd rest = arm.state().q;
  EXPECT_LT(arm.state().qdot.cwiseAbs().maxCoeff(), 1e-6);
  arm.advance_to(3.5);
  EXPECT_LT((arm.state().q - rest).cwiseAbs().maxCoeff(), 1e-6);  // it holds there
  // Each joint comes to rest on in the direction it moved, no farther than braking at the deceleration limit
  // takes it once the jerk limit has built the deceleration up (a closed form).
  for (Eigen::Index j = 0; j < rest.size(); ++j) {
    const double v = moving[j];
    const double a = limits.max_acceleration[j];
    const double ramp = a / limits.max_jerk[j];
    EXPECT_GE((rest[j] - at_stop[j]) * v, -1e-9) << "joint " << j;
    EXPECT_LE(std::abs(rest[j] - at_stop[j]), v * v / (2.0 * a) + std::abs(v) * ramp + 1e-6) << "joint " << j;
  }
}

TEST(ArmExecutor, FollowsTheScenarioPathUntilADecisionChangesIt) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  const planning::TimeParameterization reference = undisturbed(s);
  for (double t : {0.0, 0.3, 1.1, reference.end_time()}) {
    EXPECT_EQ(arm.trajectory().state_at(t).q, reference.state_at(t).q) << "t " << t;
  }
  arm.apply(Decision(), 0.5);  // follow while following: nothing changes
  EXPECT_EQ(arm.trajectory().state_at(1.1).q, reference.state_at(1.1).q);
  EXPECT_FALSE(arm.stopping());
  EXPECT_EQ(arm.counts().stops + arm.counts().slowdowns + arm.counts().replans, 0);
}

TEST(ArmExecutor, StopBrakesFromWhereTheArmIsAndCountsOnce) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  arm.apply(with_action(Action::kStop, 0.0), 0.5);
  arm.apply(with_action(Action::kStop, 0.0), 0.6);  // already stopping
  EXPECT_TRUE(arm.stopping());
  EXPECT_EQ(arm.counts().stops, 1);
  // The command brakes along the path from where the arm is (a little behind the reference it lagged).
  const planning::TimeParameterization stop = undisturbed(s).retimed(0.5, 0.0);
  const double rest_time = stop.end_time() + 1.0;
  arm.advance_to(rest_time);
  EXPECT_LT((arm.trajectory().state_at(rest_time).q - stop.state_at(stop.end_time()).q).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_LT((arm.state().q - arm.trajectory().state_at(rest_time).q).cwiseAbs().maxCoeff(), 0.05);
  // Follow resumes from where the arm rests, at the scenario's speed: it reaches the goal.
  arm.apply(Decision(), rest_time);
  EXPECT_FALSE(arm.stopping());
  EXPECT_TRUE(arm.trajectory().reaches_goal());
  EXPECT_LT((arm.trajectory().state_at(arm.trajectory().end_time()).q - s.goal()).cwiseAbs().maxCoeff(), 1e-12);
  arm.advance_to(arm.trajectory().end_time() + 1.0);
  EXPECT_LT((arm.state().q - s.goal()).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(ArmExecutor, CountsASlowdownOnlyWhenTheSpeedDrops) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  arm.apply(with_action(Action::kScaleSpeed, 1.0), 0.1);  // full speed while nominal: nothing to do
  EXPECT_EQ(arm.counts().slowdowns, 0);
  const Eigen::VectorXd before = arm.trajectory().state_at(0.2).q;
  arm.apply(with_action(Action::kScaleSpeed, 0.5), 0.2);
  EXPECT_EQ(arm.counts().slowdowns, 1);
  EXPECT_LT((arm.trajectory().state_at(0.2).q - before).cwiseAbs().maxCoeff(), 1e-12);  // continuous in position
  // The retimed motion of the reference at half the scenario's speed.
  const planning::TimeParameterization half = undisturbed(s).retimed(0.2, 0.5 * s.speed_scale);
  EXPECT_EQ(arm.trajectory().state_at(0.9).q, half.state_at(0.9).q);
  arm.apply(with_action(Action::kScaleSpeed, 0.5), 0.3);   // the same factor: nothing changes
  arm.apply(with_action(Action::kScaleSpeed, 0.75), 0.4);  // faster: not a slowdown
  EXPECT_EQ(arm.counts().slowdowns, 1);
  arm.apply(with_action(Action::kScaleSpeed, 0.25), 0.5);  // slower again
  EXPECT_EQ(arm.counts().slowdowns, 2);
  // A factor that is not a number brakes (factor 0) instead of moving at an unknown speed.
  arm.apply(with_action(Action::kScaleSpeed, std::numeric_limits<double>::quiet_NaN()), 0.6);
  EXPECT_EQ(arm.counts().slowdowns, 3);
  EXPECT_FALSE(arm.stopping());
  const double rest = arm.trajectory().end_time();
  EXPECT_EQ(arm.trajectory().state_at(rest).qdot.cwiseAbs().maxCoeff(), 0.0);
}

TEST(ArmExecutor, TakesANewPathFromTheArmAndRefusesOneThatStartsElsewhere) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  arm.advance_to(0.5);
  const Eigen::VectorXd here = arm.state().q;  // the arm, a little behind its command
  Decision home = with_action(Action::kNewPath);
  home.path = planning::JointPath({here, s.waypoints.front()});
  arm.apply(home, 0.5);
  EXPECT_EQ(arm.counts().replans, 1);
  EXPECT_EQ(arm.counts().rejected_decisions, 0);
  EXPECT_EQ(arm.trajectory().state_at(0.5).q, here);
  EXPECT_EQ(arm.trajectory().state_at(arm.trajectory().end_time()).q, s.waypoints.front());

  arm.advance_to(0.6);
  Eigen::VectorXd elsewhere = arm.state().q;
  elsewhere[0] += 10.0 * kPathStartTolerance;
  Decision wrong = with_action(Action::kNewPath);
  wrong.path = planning::JointPath({elsewhere, s.goal()});
  arm.apply(wrong, 0.6);
  EXPECT_EQ(arm.counts().replans, 1);
  EXPECT_EQ(arm.counts().rejected_decisions, 1);
  EXPECT_EQ(arm.counts().stops, 1);  // fail safe
  EXPECT_TRUE(arm.stopping());

  arm.apply(with_action(Action::kNewPath), 0.7);  // no path at all
  EXPECT_EQ(arm.counts().rejected_decisions, 2);
  EXPECT_EQ(arm.counts().stops, 1);  // was stopping already
}

TEST(ArmExecutor, FollowsANewPathAtItsOwnSpeedScaleUntilTheNextOne) {
  const Scenario s = crossing();
  ArmExecutor arm = executor_for(s);
  const Eigen::VectorXd here = arm.trajectory().state_at(0.0).q;
  Decision fast = with_action(Action::kNewPath);
  fast.path = planning::JointPath({here, s.goal()});
  fast.path_speed_scale = 1.0;
  arm.apply(fast, 0.0);
  // From rest the new path starts at rest: the same motion as a parameterisation at full speed from t = 0.
  const planning::JointMotionLimits limits{
      Eigen::Map<const Eigen::VectorXd>(s.robot.chain.velocity_limits().data(), s.robot.chain.dof()),
      plant_limits(s).max_acceleration};
  const planning::TimeParameterization full(planning::JointPath({here, s.goal()}), limits, 1.0);
  EXPECT_NEAR(arm.trajectory().end_time(), full.end_time(), 1e-12);
}

}  // namespace
}  // namespace veer::sim
