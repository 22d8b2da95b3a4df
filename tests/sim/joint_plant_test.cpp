#include "joint_plant.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "veer/error.hpp"

namespace veer::sim {
namespace {

constexpr double kDt = 0.01;  // control period of the tests, s

PlantLimits two_joint_limits() {
  PlantLimits l;
  l.max_velocity = Eigen::Vector2d(1.5, 4.0);
  l.max_acceleration = Eigen::Vector2d(4.0, 4.0);
  l.max_jerk = Eigen::Vector2d(100.0, 100.0);
  return l;
}

planning::TimeParameterization motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const PlantLimits& l,
                                      double scale, double t0 = 0.0) {
  return planning::TimeParameterization(planning::JointPath({a, b}), {l.max_velocity, l.max_acceleration}, scale, t0);
}

// Runs the plant over [0, t_end] in control periods, checking its limits by finite differences of its own state
// (independent of the plant's bookkeeping): velocity, acceleration and jerk never above the limits.
void run_and_check(JointPlant& plant, const planning::TimeParameterization& reference, double t_end) {
  const PlantLimits& l = plant.limits();
  Eigen::VectorXd a_before = plant.qddot();
  for (double t = 0.0; t < t_end - 1e-12; t += kDt) {
    plant.advance(reference, t, kDt);
    for (Eigen::Index j = 0; j < plant.q().size(); ++j) {
      ASSERT_LE(std::abs(plant.qdot()[j]), l.max_velocity[j] * (1 + 1e-9)) << "joint " << j << " t " << t;
      ASSERT_LE(std::abs(plant.qddot()[j]), l.max_acceleration[j] * (1 + 1e-9)) << "joint " << j << " t " << t;
      // Over one control period the acceleration changes at most by jerk * period.
      ASSERT_LE(std::abs(plant.qddot()[j] - a_before[j]), l.max_jerk[j] * kDt * (1 + 1e-9)) << "joint " << j;
    }
    a_before = plant.qddot();
  }
}

TEST(JointPlant, TracksAFeasibleMotionAndComesToRestAtItsEnd) {
  const PlantLimits l = two_joint_limits();
  const Eigen::Vector2d a(0.0, 0.0), b(1.0, -0.5);
  const planning::TimeParameterization ref = motion(a, b, l, 0.5);
  JointPlant plant(l, a);
  run_and_check(plant, ref, ref.end_time() + 1.0);
  EXPECT_LT((plant.q() - b).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT(plant.qdot().norm(), 1e-3);
  // The reference's acceleration steps are smoothed: the arm lags, but by little.
  EXPECT_LT(plant.max_tracking_error(), 0.05);
  EXPECT_NEAR(plant.max_abs_jerk(), l.max_jerk.maxCoeff(), 1e-9);  // the limit binds at the steps
}

TEST(JointPlant, AJumpInTheCommandIsFollowedWithinTheLimits) {
  // The command jumps from rest to a distant configuration: the arm gets there as fast as its limits allow.
  const PlantLimits l = two_joint_limits();
  const Eigen::Vector2d a(0.0, 0.0), b(0.8, 0.8);
  const planning::TimeParameterization hold = motion(b, Eigen::Vector2d(b + Eigen::Vector2d(1e-9, 0.0)), l, 1.0);
  JointPlant plant(l, a);
  run_and_check(plant, hold, 3.0);
  EXPECT_LT((plant.q() - b).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(JointPlant, BrakesFromFullSpeedWithinTheBrakingDistanceOfItsLimits) {
  // At full speed the command stops dead: the arm brakes. Bang-bang with the jerk ramp travels at most
  // v^2 / (2 a) + v a / j (closed form, upper bound) beyond the stop point.
  PlantLimits l = two_joint_limits();
  const Eigen::Vector2d a(0.0, 0.0), b(3.0, 0.0);
  const planning::TimeParameterization go = motion(a, b, l, 1.0);
  JointPlant plant(l, a);
  run_and_check(plant, go, 1.0);
  const double v = plant.qdot()[0];
  ASSERT_NEAR(v, 1.5, 0.01);
  const Eigen::VectorXd here = plant.q();
  const planning::TimeParameterization hold = motion(here, Eigen::Vector2d(here + Eigen::Vector2d(1e-9, 0.0)), l, 1.0);
  for (int i = 0; i < 200; ++i) plant.advance(hold, 1.0 + i * kDt, kDt);
  const double bound = v * v / (2.0 * l.max_acceleration[0]) + v * l.max_acceleration[0] / l.max_jerk[0];
  EXPECT_GT(plant.max_tracking_error(), 0.1);  // it could not stop where it was told to
  double overshoot = 0.0;
  // Past the stop point, then back to it.
  JointPlant again(l, a);
  run_and_check(again, go, 1.0);
  for (int i = 0; i < 100; ++i) {
    again.advance(hold, 1.0 + i * kDt, kDt);
    overshoot = std::max(overshoot, again.q()[0] - here[0]);
  }
  EXPECT_LE(overshoot, bound);
  EXPECT_GT(overshoot, 0.5 * v * v / (2.0 * l.max_acceleration[0]));
  EXPECT_LT((plant.q() - here).cwiseAbs().maxCoeff(), 1e-3);  // and settles on the command
}

TEST(JointPlant, ABrakeBringsEveryJointToRestWithoutDrivingItBack) {
  // Braking from several speeds, each joint's position only ever moves on in the direction it was moving (a brake
  // does not reverse a joint), and the arm comes to rest.
  const PlantLimits l = two_joint_limits();
  for (const double scale : {0.1, 0.3, 0.6, 1.0}) {
    const Eigen::Vector2d a(0.0, 0.0), b(3.0, -2.0);
    const planning::TimeParameterization go = motion(a, b, l, scale);
    JointPlant plant(l, a);
    run_and_check(plant, go, 0.6);
    const Eigen::Vector2d direction = plant.qdot().cwiseSign();
    plant.set_braking(true);
    Eigen::VectorXd previous = plant.q();
    for (int i = 0; i < 300; ++i) {
      plant.advance(go, 0.6 + i * kDt, kDt);
      for (Eigen::Index j = 0; j < 2; ++j) {
        ASSERT_GE(direction[j] * (plant.q()[j] - previous[j]), -1e-12)
            << "scale " << scale << " joint " << j << " step " << i;
      }
      previous = plant.q();
    }
    EXPECT_LT(plant.qdot().cwiseAbs().maxCoeff(), 1e-6) << "scale " << scale;
  }
}

TEST(JointPlant, ServoLagKeepsTheArmBehindItsCommand) {
  PlantLimits l = two_joint_limits();
  l.tracking_time_constant_s = 0.05;
  const Eigen::Vector2d a(0.0, 0.0), b(1.0, 0.0);
  const planning::TimeParameterization ref = motion(a, b, l, 0.5);
  JointPlant lagged(l, a);
  JointPlant prompt(two_joint_limits(), a);
  run_and_check(lagged, ref, ref.end_time() + 1.0);
  run_and_check(prompt, ref, ref.end_time() + 1.0);
  EXPECT_GT(lagged.max_tracking_error(), 2.0 * prompt.max_tracking_error());
  EXPECT_LT((lagged.q() - b).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(JointPlant, RejectsLimitsThatAreMissingOrNotPositive) {
  PlantLimits l = two_joint_limits();
  l.max_jerk[1] = 0.0;
  EXPECT_THROW(JointPlant(l, Eigen::Vector2d::Zero()), InputError);
  l = two_joint_limits();
  l.max_acceleration = Eigen::VectorXd(1);
  EXPECT_THROW(JointPlant(l, Eigen::Vector2d::Zero()), InputError);
  l = two_joint_limits();
  l.tracking_time_constant_s = std::nan("");
  EXPECT_THROW(JointPlant(l, Eigen::Vector2d::Zero()), InputError);
}

}  // namespace
}  // namespace veer::sim
