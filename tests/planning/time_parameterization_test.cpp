// Time parameterisation against closed forms (trapezoid, triangle, braking distance) and against
// its own finite differences under dense sampling: no joint limit is ever exceeded, q(t) stays
// on the path, and velocity is continuous (so the arm stops at every corner).
#include "veer/planning/time_parameterization.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "veer/error.hpp"

namespace veer::planning {
namespace {

constexpr unsigned kSeed = 5;

JointMotionLimits limits7() {
  JointMotionLimits l;
  l.max_velocity = (Eigen::VectorXd(7) << 2.0, 2.0, 2.0, 2.0, 4.0, 4.0, 4.0).finished();
  l.max_acceleration = (Eigen::VectorXd(7) << 4.0, 4.0, 6.0, 6.0, 8.0, 8.0, 8.0).finished();
  return l;
}

JointPath random_path7(std::mt19937& rng, int waypoints) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<Eigen::VectorXd> w;
  for (int i = 0; i < waypoints; ++i) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q(j) = u(rng);
    w.push_back(q);
  }
  return JointPath(w);
}

// Dense sampling with finite differences: positions on the path, |qdot| <= v, |qddot| <= a, and
// velocity increments bounded by a*h (which fails on any velocity jump, e.g. at an unstopped corner).
void expect_within_limits(const TimeParameterization& tp, double v_bound_scale, int samples) {
  const JointMotionLimits& lim = tp.limits();
  const double h = tp.duration() / samples;
  const double tol = 1e-9;
  TrajectoryPoint prev = tp.state_at(tp.start_time());
  for (int i = 1; i <= samples; ++i) {
    const TrajectoryPoint now = tp.state_at(tp.start_time() + i * h);
    for (int j = 0; j < tp.path().dimension(); ++j) {
      const double v = lim.max_velocity(j) * v_bound_scale;
      const double a = lim.max_acceleration(j);
      ASSERT_LE(std::abs(now.qdot(j)), v * (1 + tol)) << "joint " << j << " t " << now.t;
      ASSERT_LE(std::abs(now.qddot(j)), a * (1 + tol)) << "joint " << j << " t " << now.t;
      ASSERT_LE(std::abs(now.q(j) - prev.q(j)), v * h * (1 + tol) + 1e-12) << "joint " << j << " t " << now.t;
      ASSERT_LE(std::abs(now.qdot(j) - prev.qdot(j)), a * h * (1 + 1e-6) + 1e-12) << "joint " << j << " t " << now.t;
    }
    const double off_path = (tp.path().at(tp.path().closest_position(now.q)) - now.q).norm();
    ASSERT_LE(off_path, 1e-9) << "t " << now.t;
    ASSERT_GE(now.path.s, prev.path.s) << "t " << now.t;
    prev = now;
  }
}

TEST(TimeParameterization, SingleSegmentTrapezoidMatchesClosedForm) {
  // Direction (3, 4)/5: path speed limited by joint 1 (v 2 / 0.8 = 2.5), acceleration by
  // joint 0 (a 1.5 / 0.6 = 2.5) -> V = 2.5, A = 2.5.
  JointMotionLimits lim{Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(1.5, 5.0)};
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 8)});  // L = 10
  const TimeParameterization tp(p, lim);
  const double V = 2.5, A = 2.5, L = 10.0;
  ASSERT_GE(L, V * V / A);
  EXPECT_NEAR(tp.duration(), L / V + V / A, 1e-12);
  EXPECT_NEAR(tp.state_at(V / A).path.sdot, V, 1e-12);  // cruise reached at V/A
  EXPECT_NEAR(tp.state_at(V / A).path.s, V * V / (2 * A), 1e-12);
  expect_within_limits(tp, 1.0, 2000);
}

TEST(TimeParameterization, ShortSegmentTriangleMatchesClosedForm) {
  JointMotionLimits lim{Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(2.0, 2.0)};
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(0.5, 0)});  // A = 2, peak below V
  const TimeParameterization tp(p, lim);
  EXPECT_NEAR(tp.duration(), 2.0 * std::sqrt(0.5 / 2.0), 1e-12);
  EXPECT_NEAR(tp.state_at(tp.duration() / 2).path.sdot, 1.0, 1e-12);
}

TEST(TimeParameterization, EndpointsAreExactAndRandomPathsRespectLimits) {
  std::mt19937 rng(kSeed);
  for (int trial = 0; trial < 5; ++trial) {
    const JointPath p = random_path7(rng, 6);
    const TimeParameterization tp(p, limits7(), 1.0, 3.0);
    EXPECT_EQ(tp.state_at(3.0).q, p.front()) << "seed " << kSeed;
    EXPECT_EQ(tp.state_at(tp.end_time()).q, p.back()) << "seed " << kSeed;
    EXPECT_EQ(tp.state_at(tp.end_time() + 5.0).q, p.back()) << "seed " << kSeed;
    EXPECT_TRUE(tp.state_at(tp.end_time()).qdot.isZero()) << "seed " << kSeed;
    EXPECT_TRUE(tp.reaches_goal());
    expect_within_limits(tp, 1.0, 4000);
    // Corners are passed at rest: the state at each waypoint's arc length has zero speed.
    double sum = 0.0;
    for (int k = 0; k < p.segment_count(); ++k) {
      // Each corner-to-corner run is an independent rest-to-rest profile: sum its closed form.
      const Eigen::VectorXd u = (p.waypoint(k + 1) - p.waypoint(k)).normalized();
      double V = 1e300, A = 1e300;
      for (int j = 0; j < 7; ++j) {
        V = std::min(V, limits7().max_velocity(j) / std::abs(u(j)));
        A = std::min(A, limits7().max_acceleration(j) / std::abs(u(j)));
      }
      const double L = p.segment_length(k);
      sum += L >= V * V / A ? L / V + V / A : 2.0 * std::sqrt(L / A);
    }
    EXPECT_NEAR(tp.duration(), sum, 1e-9) << "seed " << kSeed;
  }
}

TEST(TimeParameterization, CollinearWaypointsDoNotStop) {
  JointMotionLimits lim{Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(1.0, 1.0)};
  const JointPath straight({Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 0)});
  const JointPath split({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(4, 0)});
  EXPECT_NEAR(TimeParameterization(split, lim).duration(), TimeParameterization(straight, lim).duration(), 1e-12);
  EXPECT_NEAR(TimeParameterization(straight, lim).duration(), 4.0 / 1.0 + 1.0 / 1.0, 1e-12);
}

TEST(TimeParameterization, SpeedScaleSlowsWithoutLeavingThePath) {
  JointMotionLimits lim{Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(4.0, 4.0)};
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0)});
  for (const double scale : {1.0, 0.5, 0.1}) {
    const TimeParameterization tp(p, lim, scale);
    const double V = 2.0 * scale, A = 4.0;
    EXPECT_NEAR(tp.duration(), 10.0 / V + V / A, 1e-9) << "scale " << scale;
    expect_within_limits(tp, scale, 1000);
  }
  const TimeParameterization stopped(p, lim, 0.0);
  EXPECT_EQ(stopped.duration(), 0.0);
  EXPECT_FALSE(stopped.reaches_goal());
  EXPECT_EQ(stopped.state_at(100.0).q, p.front());
}

TEST(TimeParameterization, RetimingIsContinuousAndBrakesWithinLimits) {
  std::mt19937 rng(kSeed);
  const JointPath p = random_path7(rng, 4);
  const TimeParameterization fast(p, limits7());
  const double t1 = 0.3 * fast.duration();
  const TimeParameterization slow = fast.retimed(t1, 0.3);
  const TrajectoryPoint a = fast.state_at(t1);
  const TrajectoryPoint b = slow.state_at(t1);
  EXPECT_EQ(a.path.s, b.path.s);
  EXPECT_EQ(a.path.sdot, b.path.sdot);
  EXPECT_EQ(slow.start_time(), t1);
  EXPECT_EQ(slow.state_at(slow.end_time()).q, p.back());
  expect_within_limits(slow, 1.0, 4000);
  // Once the lower cap is reached (and after the current segment), speeds stay below it.
  const TimeParameterization later = slow.retimed(slow.end_time() - 0.5 * (slow.end_time() - t1), 0.3);
  expect_within_limits(later, 0.3, 2000);
  EXPECT_THROW((void)fast.retimed(t1, 1.5), InputError);
}

TEST(TimeParameterization, ProtectiveStopMatchesBrakingClosedForm) {
  JointMotionLimits lim{Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(3.0, 3.0)};
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 20)});
  const TimeParameterization tp(p, lim);
  const double t1 = 2.0;  // cruising at 2 rad/s since t = 2/3
  const StopEstimate stop = tp.stop_estimate(t1);
  const PathState now = tp.path_state_at(t1);
  ASSERT_NEAR(now.sdot, 2.0, 1e-12);
  EXPECT_NEAR(stop.time_s, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(stop.distance, 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(stop.s_stop, now.s + 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(stop.joint_travel(1), 4.0 / 6.0, 1e-12);
  EXPECT_EQ(stop.joint_travel(0), 0.0);
  // Executing the stop (scale 0) takes exactly that time and distance, and stays there.
  const TimeParameterization halted = tp.retimed(t1, 0.0);
  EXPECT_NEAR(halted.end_time() - t1, stop.time_s, 1e-12);
  EXPECT_NEAR(halted.state_at(halted.end_time()).path.s, stop.s_stop, 1e-12);
  EXPECT_FALSE(halted.reaches_goal());
  EXPECT_TRUE(halted.state_at(halted.end_time() + 1.0).qdot.isZero());
  expect_within_limits(halted, 1.0, 500);
  // Resumed a second after coming to rest: it starts from that rest then, not back when it stopped.
  const double t_resume = halted.end_time() + 1.0;
  const TimeParameterization resumed = halted.retimed(t_resume, 1.0);
  EXPECT_EQ(resumed.start_time(), t_resume);
  EXPECT_NEAR(resumed.path_state_at(t_resume).s, stop.s_stop, 1e-12);
  EXPECT_EQ(resumed.path_state_at(t_resume).sdot, 0.0);
  EXPECT_NEAR(resumed.duration(), halted.retimed(halted.end_time(), 1.0).duration(), 1e-12);
  // A stop started while already braking into the goal ends at the goal.
  const StopEstimate late = tp.stop_estimate(tp.end_time() - 0.1);
  EXPECT_NEAR(late.s_stop, p.length(), 1e-9);
}

TEST(TimeParameterization, StartStateIsChecked) {
  JointMotionLimits lim{Eigen::Vector2d(2.0, 2.0), Eigen::Vector2d(3.0, 3.0)};
  const JointPath p({Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1)});
  // Stop-in-time bound before the corner at s = 1: sqrt(2 * 3 * (1 - s)), capped at 2.
  EXPECT_NEAR(TimeParameterization::max_start_speed(p, lim, 0.9), std::sqrt(0.6), 1e-12);
  EXPECT_NEAR(TimeParameterization::max_start_speed(p, lim, 0.0), 2.0, 1e-12);
  EXPECT_EQ(TimeParameterization::max_start_speed(p, lim, 1.0), 0.0);
  EXPECT_NO_THROW(TimeParameterization(p, lim, 1.0, 0.0, {0.9, std::sqrt(0.6)}));
  EXPECT_THROW(TimeParameterization(p, lim, 1.0, 0.0, {0.9, 1.0}), InputError);
  EXPECT_THROW(TimeParameterization(p, lim, 1.0, 0.0, {0.1, -1.0}), InputError);
  EXPECT_THROW(TimeParameterization(p, lim, 1.0, 0.0, {2.5, 0.0}), InputError);
  EXPECT_THROW(TimeParameterization(p, lim, 1.2), InputError);
  EXPECT_THROW(TimeParameterization(p, JointMotionLimits{Eigen::Vector3d(1, 1, 1), Eigen::Vector2d(1, 1)}), InputError);
  EXPECT_THROW(TimeParameterization(p, JointMotionLimits{Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)}), InputError);
  // A start at the bound brakes exactly into the corner.
  const TimeParameterization edge(p, lim, 1.0, 0.0, {0.9, std::sqrt(0.6)});
  EXPECT_EQ(edge.state_at(edge.end_time()).q, p.back());
  expect_within_limits(edge, 1.0, 2000);
}

}  // namespace
}  // namespace veer::planning
