// The controller's decisions on Baxter's left arm: re-planning around a blocking obstacle (checked against dense
// ground truth), every fail-safe fallback, resuming, and determinism.
#include "veer/avoidance/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "arm_sweep.hpp"
#include "support/dense_truth.hpp"
#include "support/voxel_boxes.hpp"
#include "veer/avoidance/obstacle_checker.hpp"
#include "veer/avoidance/static_obstacles.hpp"
#include "veer/error.hpp"
#include "veer/planning/time_parameterization.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/motion_bound.hpp"

namespace veer::avoidance {
namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kResolution = 0.01;

using test_scene::arm;

// Generous planning budget: sanitizer builds are slow, and the planner stops at its first solution anyway.
// The stage tests see each stage alone: no latency, and speed and separation monitoring off (it has its own
// tests below, SeparationMonitoring.*).
ControllerConfig test_config() {
  ControllerConfig c;
  c.plan_budget_s = 5.0;
  c.deadline_s = 0.0;
  c.ssm = false;
  c.camera_latency_s = 0.0;
  c.command_latency_s = 0.0;
  return c;
}

// The settings as shipped (monitoring on, latencies on), deterministic.
ControllerConfig ssm_config() {
  ControllerConfig c;
  c.plan_budget_s = 5.0;
  c.deadline_s = 0.0;
  return c;
}

struct Fixture : test_scene::ArmSweep {
  robot::MotionBound bound{robot.chain, robot.collision};

  // A cube of whole voxels, `size` metres, centred on the hand's position at arc length s of the path.
  [[nodiscard]] test::VoxelBox cube_at(double s, double size) const {
    const Vector3d c = hand_at(path.at(s));
    return test::voxel_box(c - Vector3d::Constant(size / 2), c + Vector3d::Constant(size / 2), kResolution);
  }
};

// The controller's input for the arm at rest at arc length s of `path`, at time t (spans into q and qdot).
struct Step {
  Step(const planning::JointPath& path, double s, const perception::ObstacleSet* set, double t = 0.0)
      : q(path.at(s)), qdot(VectorXd::Zero(path.dimension())) {
    input.t_s = t;
    input.q = std::span<const double>(q.data(), static_cast<std::size_t>(q.size()));
    input.qdot = std::span<const double>(qdot.data(), static_cast<std::size_t>(qdot.size()));
    input.path = &path;
    input.path_s = s;
    input.obstacles = set;
    input.new_frame = true;
  }
  Step(const Step&) = delete;
  Step& operator=(const Step&) = delete;
  VectorXd q;
  VectorXd qdot;
  ControllerInput input;
};

Decision step_at(Controller& c, const planning::JointPath& path, double s, const perception::ObstacleSet* set,
                 double t = 0.0) {
  const Step st(path, s, set, t);
  return c.step(st.input);
}

TEST(Controller, FollowsWhenNothingIsNear) {
  Fixture f;
  const test::VoxelBox far = test::voxel_box(Vector3d(2.0, 2.0, 2.0), Vector3d(2.1, 2.1, 2.1), kResolution);
  const auto set = test::make_obstacles(std::span(&far, 1), kResolution);
  Controller c(f.robot, {}, test_config());
  const Decision d = step_at(c, f.path, 0.0, &set);
  EXPECT_EQ(d.action, Action::kFollow);
  EXPECT_EQ(d.reason, Reason::kClear);
  EXPECT_FALSE(d.path_checked);
  ASSERT_TRUE(d.closest.has_value());
  EXPECT_GT(d.closest->distance, c.config().check_distance_m);
}

TEST(Controller, AnotherFrameAtTheSameAddressIsTakenWithoutTheNewFrameFlag) {
  Fixture f;
  const test::VoxelBox far = test::voxel_box(Vector3d(2.0, 2.0, 2.0), Vector3d(2.1, 2.1, 2.1), kResolution);
  const test::VoxelBox on_hand = f.cube_at(0.3, 0.06);
  std::optional<perception::ObstacleSet> storage(test::make_obstacles(std::span(&far, 1), kResolution));
  const perception::ObstacleSet* address = &*storage;
  Controller c(f.robot, {}, test_config());
  Step first(f.path, 0.3, address);
  EXPECT_EQ(c.step(first.input).reason, Reason::kClear);
  // A new frame is written where the old one lived; the caller does not say it is new.
  storage.reset();
  storage.emplace(test::make_obstacles(std::span(&on_hand, 1), kResolution));
  ASSERT_EQ(&*storage, address);
  Step second(f.path, 0.3, address);
  second.input.new_frame = false;
  const Decision d = c.step(second.input);
  EXPECT_NE(d.reason, Reason::kClear) << "the controller kept measuring the frame that was replaced";
  ASSERT_TRUE(d.closest.has_value());
  EXPECT_LT(d.closest->distance, c.config().safe_distance_m);
}

TEST(Controller, ObstacleBehindTheArmOnlySlowsItDown) {
  Fixture f;
  // A cube where the hand was 0.15 rad ago: near, but the rest of the sweep moves away from it.
  const double s = 0.4;
  const test::VoxelBox behind = f.cube_at(s - 0.2, 0.06);
  const auto set = test::make_obstacles(std::span(&behind, 1), kResolution);
  Controller c(f.robot, {}, test_config());
  const Decision d = step_at(c, f.path, s, &set);
  EXPECT_TRUE(d.path_checked);
  EXPECT_FALSE(d.predicted.has_value());
  ASSERT_TRUE(d.closest.has_value());
  if (d.closest->distance < c.config().safe_distance_m) {
    EXPECT_EQ(d.action, Action::kScaleSpeed);
    EXPECT_EQ(d.reason, Reason::kApproaching);
    EXPECT_GT(d.speed_factor, 0.0);
    EXPECT_LT(d.speed_factor, 1.0);
  } else {
    EXPECT_EQ(d.action, Action::kFollow);
    EXPECT_EQ(d.reason, Reason::kPathFree);
  }
}

TEST(Controller, BlockedPathIsReplannedAroundTheObstacleAndRejoinsTheGlobalPath) {
  Fixture f;
  const double s_obstacle = 0.6;  // the middle of the sweep
  const test::VoxelBox cube = f.cube_at(s_obstacle, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  Controller c(f.robot, {}, test_config());
  const double s_arm = 0.3;
  const Decision d = step_at(c, f.path, s_arm, &set);

  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  EXPECT_EQ(d.reason, Reason::kReplanned);
  ASSERT_TRUE(d.predicted.has_value());
  EXPECT_GT(d.predicted->s, s_arm);
  EXPECT_LT(d.predicted->s, s_obstacle);
  EXPECT_TRUE(d.replan_attempted);
  ASSERT_TRUE(d.path.has_value());
  const planning::JointPath& p = *d.path;
  EXPECT_EQ(p.front(), f.path.at(s_arm)) << "the new path starts exactly where the arm is";
  EXPECT_EQ(p.back(), f.path.back()) << "and ends at the global goal";

  // It rejoins the global path: its last part lies on the global path beyond the predicted collision.
  const planning::PathPosition rejoin = f.path.closest_position(p.waypoint(p.waypoint_count() - 2));
  const double s_rejoin = f.path.arc_length(rejoin);
  EXPECT_LT((f.path.at(rejoin) - p.waypoint(p.waypoint_count() - 2)).norm(), 1e-9);
  EXPECT_GT(s_rejoin, d.predicted->s);

  // Dense ground truth: no configuration of the new path touches the cube, at a clearance of at least the one
  // required of it less the dense sampling's resolution.
  const geometry::PlacedShape truth_shape = cube.shape(kResolution);
  const test::DenseTruth truth = test::dense_truth(f.robot.chain, f.robot.collision, f.bound, p.waypoints(),
                                                   std::span(&truth_shape, 1), 0.0, 5e-4, /*stop_at_first=*/false);
  EXPECT_FALSE(truth.collides) << "first contact at s=" << truth.first_s;
  ASSERT_TRUE(d.closest.has_value());
  const double required = std::min(c.config().safe_distance_m, d.closest->distance - 0.005);
  EXPECT_GT(truth.min_clearance, required - 5e-4) << "dense samples: " << truth.samples;

  // The decision says what the re-plan solved: from the arm to the rejoining point, at the required clearance,
  // in a region that holds both ends and stays within the joint limits.
  ASSERT_TRUE(d.replan.has_value());
  EXPECT_EQ(d.replan->start, f.path.at(s_arm));
  EXPECT_EQ(d.replan->local_goal, p.waypoint(p.waypoint_count() - 2));
  EXPECT_DOUBLE_EQ(d.replan->clearance_m, required);
  EXPECT_EQ(d.replan->obstacle_margin_m, c.config().obstacle_margin_m);
  const auto& limits_lower = f.robot.chain.lower_limits();
  const auto& limits_upper = f.robot.chain.upper_limits();
  for (int j = 0; j < f.robot.chain.dof(); ++j) {
    EXPECT_LE(d.replan->region.lower[j], std::min(d.replan->start[j], d.replan->local_goal[j])) << "joint " << j;
    EXPECT_GE(d.replan->region.upper[j], std::max(d.replan->start[j], d.replan->local_goal[j])) << "joint " << j;
    EXPECT_GE(d.replan->region.lower[j], limits_lower[j]) << "joint " << j;
    EXPECT_LE(d.replan->region.upper[j], limits_upper[j]) << "joint " << j;
  }

  // Following the new path from the arm, the path check finds it free.
  const Decision next = step_at(c, p, 0.0, &set);
  EXPECT_NE(next.action, Action::kStop) << to_string(next.reason);
  EXPECT_NE(next.action, Action::kNewPath);
}

// A re-plan issued while the arm moves fast across its new direction: the arm cannot shed that velocity at once, so
// the path first brakes along it (a line the arm follows exactly, as a stop would) and goes on from there; the same
// re-plan from a slow arm keeps the planned start.
TEST(Controller, ARePlanAtSpeedFirstBrakesAlongTheArmsVelocity) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  const ControllerConfig config = test_config();
  const auto replan_with = [&](const VectorXd& qdot) {
    Controller c(f.robot, {}, config);
    Step st(f.path, 0.3, &set);
    st.qdot = qdot;
    return c.step(st.input);
  };
  VectorXd fast = VectorXd::Zero(7);
  fast[1] = -0.8;  // the shoulder pitching up, across the sweep (rad/s)
  fast[3] = 0.6;
  const Decision d = replan_with(fast);
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  ASSERT_GE(d.path->waypoint_count(), 3);
  const planning::JointPath& p = *d.path;
  EXPECT_EQ(p.front(), f.path.at(0.3));
  const VectorXd line = p.waypoint(1) - p.waypoint(0);
  EXPECT_GT(line.normalized().dot(fast.normalized()), 1.0 - 1e-12) << "the first segment is the arm's own direction";
  // Long enough to brake on at the controller's deceleration along that line (the slowest-braking joint's share).
  const double deceleration = config.braking_deceleration / fast.normalized().cwiseAbs().maxCoeff();
  EXPECT_GE(line.norm(), fast.squaredNorm() / (2.0 * deceleration));
  EXPECT_LT(line.norm(), 1.1 * fast.squaredNorm() / (2.0 * deceleration));
  // The arm can be given the path at its speed: a parameterisation that starts with the whole velocity exists.
  planning::JointMotionLimits limits{VectorXd::Constant(7, 10.0), VectorXd::Constant(7, config.braking_deceleration)};
  EXPECT_NO_THROW(planning::TimeParameterization(p, limits, 1.0, 0.0, {0.0, fast.norm()}));
  // Past the braking line the path is clear of the cube (dense ground truth).
  const std::vector<VectorXd> after(p.waypoints().begin() + 1, p.waypoints().end());
  const geometry::PlacedShape cube_shape = cube.shape(kResolution);
  EXPECT_FALSE(test::dense_truth(f.robot.chain, f.robot.collision, f.bound, after, std::span(&cube_shape, 1), 0.0, 5e-4)
                   .collides);

  // Slow (a velocity shed within a few millimetres of joint motion): the path starts as planned.
  const Decision slow = replan_with(0.05 * fast);
  ASSERT_EQ(slow.action, Action::kNewPath) << to_string(slow.reason);
  const VectorXd first = slow.path->waypoint(1) - slow.path->waypoint(0);
  EXPECT_LT(first.normalized().dot(fast.normalized()), 0.99) << "no braking line for a slow arm";
}

TEST(Controller, ReplannedPathKeepsClearOfTheStaticScene) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  // A plate just above the hand's sweep: going over the cube is blocked, the path must go around or under.
  const Vector3d hand = f.hand_at(f.path.at(0.6));
  geometry::PlacedShape plate{geometry::Box::from_size(Vector3d(0.4, 0.4, 0.02))};
  plate.X_WS.translation() = Vector3d(hand.x(), hand.y(), hand.z() + 0.15);
  Controller c(f.robot, std::span(&plate, 1), test_config());
  const Decision d = step_at(c, f.path, 0.3, &set);
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  const test::DenseTruth truth = test::dense_truth(f.robot.chain, f.robot.collision, f.bound, d.path->waypoints(),
                                                   std::span(&plate, 1), 0.0, 5e-4, false);
  EXPECT_FALSE(truth.collides) << "touches the static plate at s=" << truth.first_s;
  const geometry::PlacedShape cube_shape = cube.shape(kResolution);
  EXPECT_FALSE(test::dense_truth(f.robot.chain, f.robot.collision, f.bound, d.path->waypoints(),
                                 std::span(&cube_shape, 1), 0.0, 5e-4)
                   .collides);
}

TEST(Controller, SameSeedSameDecisions) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  for (std::uint32_t seed : {1u, 7u}) {
    ControllerConfig config = test_config();
    config.seed = seed;
    Controller a(f.robot, {}, config);
    Controller b(f.robot, {}, config);
    for (double s : {0.2, 0.3, 0.35}) {
      const Decision da = step_at(a, f.path, s, &set);
      const Decision db = step_at(b, f.path, s, &set);
      ASSERT_EQ(da.action, db.action) << "seed " << seed << " s " << s;
      EXPECT_EQ(da.reason, db.reason) << "seed " << seed << " s " << s;
      ASSERT_EQ(da.path.has_value(), db.path.has_value());
      if (da.path) {
        ASSERT_EQ(da.path->waypoint_count(), db.path->waypoint_count()) << "seed " << seed;
        for (int i = 0; i < da.path->waypoint_count(); ++i) {
          EXPECT_EQ(da.path->waypoint(i), db.path->waypoint(i)) << "seed " << seed << " waypoint " << i;
        }
      }
    }
  }
}

TEST(Controller, NoObstacleDataStops) {
  Fixture f;
  Controller c(f.robot, {}, test_config());
  const Decision d = step_at(c, f.path, 0.0, nullptr);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kNoObstacleData);
  EXPECT_EQ(d.speed_factor, 0.0);
}

TEST(Controller, UnusableFrameStopsAndAUsableOneResumes) {
  Fixture f;
  perception::ObstacleSet blind;
  blind.status = perception::FrameStatus::kNoValidPoints;  // empty, but not "no obstacles"
  Controller c(f.robot, {}, test_config());
  Decision d = step_at(c, f.path, 0.0, &blind);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kUnusableFrame);
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  d = step_at(c, f.path, 0.0, &empty);
  EXPECT_EQ(d.action, Action::kFollow);
  EXPECT_EQ(d.reason, Reason::kClear);
}

TEST(Controller, StaleDataStops) {
  Fixture f;
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  empty.timestamp_s = 1.0;
  Controller c(f.robot, {}, test_config());
  EXPECT_EQ(step_at(c, f.path, 0.0, &empty, 1.0 + 0.9 * c.config().stale_timeout_s).action, Action::kFollow);
  const Decision d = step_at(c, f.path, 0.0, &empty, 1.0 + 1.1 * c.config().stale_timeout_s);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kStaleData);
  // A NaN frame time is never fresh.
  empty.timestamp_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(step_at(c, f.path, 0.0, &empty, 1.0).reason, Reason::kStaleData);
}

TEST(Controller, AFrameStampedInTheFutureStops) {
  Fixture f;
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  empty.timestamp_s = 1.0;
  Controller c(f.robot, {}, test_config());
  EXPECT_EQ(step_at(c, f.path, 0.0, &empty, 1.0).action, Action::kFollow);
  const Decision d = step_at(c, f.path, 0.0, &empty, 0.9);  // the robot's clock is behind the camera's
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kUnusableFrame);
}

TEST(Controller, TooCloseStopsAndResumesOnlyBeyondTheResumeDistance) {
  Fixture f;
  ControllerConfig config = test_config();
  config.evade = false;  // the protective stop alone (the method as published)
  Controller c(f.robot, {}, config);
  const ControllerConfig& cfg = c.config();
  const Vector3d hand = f.hand_at(f.path.at(0.0));
  const double hand_radius = 0.1;  // beyond the hand shape's extent in -z
  // Boxes below the hand at decreasing heights: the measured clearance decides, not the box position.
  const auto below = [&](double gap) {
    return test::voxel_box(hand - Vector3d(0.05, 0.05, hand_radius + gap + 0.05),
                           hand - Vector3d(-0.05, -0.05, hand_radius + gap), kResolution);
  };
  const auto decide = [&](double gap) {
    const test::VoxelBox box = below(gap);
    const auto set = test::make_obstacles(std::span(&box, 1), kResolution);
    return step_at(c, f.path, 0.0, &set);
  };
  // Walk the gap down until the arm stops, then up again until it resumes.
  double gap = 0.3;
  Decision d = decide(gap);
  while (d.action != Action::kStop && gap > -0.1) d = decide(gap -= 0.005);
  ASSERT_EQ(d.reason, Reason::kTooClose);
  ASSERT_TRUE(d.closest.has_value());
  EXPECT_LT(d.closest->distance, cfg.stop_distance_m);
  EXPECT_GT(d.closest->distance, cfg.stop_distance_m - 0.02);
  while (d.action == Action::kStop && gap < 0.5) {
    d = decide(gap += 0.005);
    if (d.action == Action::kStop) {
      ASSERT_EQ(d.reason, Reason::kTooClose);
      EXPECT_LT(d.closest->distance, cfg.resume_distance_m) << "stopped beyond the resume distance";
    }
  }
  ASSERT_TRUE(d.closest.has_value());
  EXPECT_GE(d.closest->distance, cfg.resume_distance_m);
}

TEST(Controller, TooCloseToAStillObstacleStepsAsideToTheSafeDistance) {
  Fixture f;
  ControllerConfig config = test_config();
  config.evade = true;
  Controller c(f.robot, {}, config);
  const Vector3d hand = f.hand_at(f.path.at(0.0));
  // A box 2 cm below the hand's shape (within the stop distance).
  const test::VoxelBox box =
      test::voxel_box(hand - Vector3d(0.05, 0.05, 0.2), hand - Vector3d(-0.05, -0.05, 0.095), kResolution);
  const auto set = test::make_obstacles(std::span(&box, 1), kResolution);
  const Decision d = step_at(c, f.path, 0.0, &set);
  ASSERT_TRUE(d.closest.has_value());
  ASSERT_LT(d.closest->distance, c.config().stop_distance_m) << "the set-up must put the box within the stop distance";
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  EXPECT_EQ(d.reason, Reason::kEvading);
  ASSERT_GE(d.path->waypoint_count(), 3);
  EXPECT_EQ(d.path->front(), f.path.at(0.0));
  EXPECT_EQ(d.path->back(), f.path.back());
  // The step aside ends at the safe distance (brute force, the box grown by the obstacle margin) and gets
  // there without coming closer than the arm was (dense ground truth).
  const geometry::PlacedShape shape = box.shape(kResolution);
  robot::LinkPoses poses(f.robot.chain);
  const VectorXd aside = d.path->waypoint(1);
  robot::forward_kinematics(f.robot.chain, std::span<const double>(aside.data(), 7), poses);
  EXPECT_GE(test::brute_force_distance(f.robot.collision, poses, std::span(&shape, 1), c.config().obstacle_margin_m),
            c.config().safe_distance_m - 1e-6);
  const std::array<VectorXd, 2> motion = {d.path->front(), aside};
  const test::DenseTruth truth = test::dense_truth(f.robot.chain, f.robot.collision, f.bound, motion,
                                                   std::span(&shape, 1), c.config().obstacle_margin_m, 5e-4, false);
  EXPECT_GT(truth.min_clearance, d.closest->distance - 0.005 - 5e-4);
}

TEST(Controller, ObstacleOnTheGoalStopsAndWaits) {
  Fixture f;
  const test::VoxelBox on_goal = f.cube_at(f.path.length(), 0.08);
  const auto set = test::make_obstacles(std::span(&on_goal, 1), kResolution);
  Controller c(f.robot, {}, test_config());
  const Decision d = step_at(c, f.path, f.path.length() - 0.3, &set);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kLocalGoalBlocked);
  ASSERT_TRUE(d.predicted.has_value());
  EXPECT_FALSE(d.replan_attempted) << "no re-plan towards a blocked goal";
  EXPECT_FALSE(d.escalated) << "a blocked goal is waited for";
}

// A cube beyond the path's goal, along its last direction, at which the goal's clearance (as the controller
// measures it) is `clearance` to within a few millimetres; the goal is then the path's closest configuration.
test::VoxelBox cube_beyond_goal(const Fixture& f, double clearance, const ControllerConfig& config) {
  const Vector3d goal = f.hand_at(f.path.at(f.path.length()));
  const Vector3d ahead = (goal - f.hand_at(f.path.at(f.path.length() - 0.05))).normalized();
  ObstacleChecker checker(f.robot.chain, f.robot.collision, {});
  test::VoxelBox best{};
  double best_error = std::numeric_limits<double>::infinity();
  for (double t = 0.05; t < 0.4; t += 0.002) {
    // Off the axis by a fraction of a voxel too: the snapped cube's faces then move in finer steps.
    const Vector3d c = goal + t * ahead + Vector3d(0.37, 0.61, 0.19) * std::fmod(t * 250.0, 1.0) * kResolution;
    const test::VoxelBox cube =
        test::voxel_box(c - Vector3d::Constant(0.03), c + Vector3d::Constant(0.03), kResolution);
    const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
    CheckRequest request;
    request.obstacles = &set;
    request.obstacle_margin_m = config.obstacle_margin_m;
    const double error = std::abs(checker.query(request).dynamic_clearance(f.path.waypoints().back()) - clearance);
    if (error < best_error) {
      best_error = error;
      best = cube;
    }
  }
  EXPECT_LT(best_error, 1.5e-3) << "no cube gives the goal a clearance of " << clearance;
  return best;
}

TEST(Controller, APathToAGoalCloserThanThePathClearanceIsFollowedAsItsRePlanWouldBe) {
  // The goal is farther than monitoring's followable clearance from the cube but closer than the path clearance.
  // A re-plan to it would keep only what the goal has; so is the path that ends there checked, and followed as
  // it is (held to the path clearance, it was re-planned on every step). Closer than followable, it is blocked.
  Fixture f;
  const ControllerConfig config = ssm_config();
  for (const double goal_clearance : {0.122, 0.11}) {
    const test::VoxelBox cube = cube_beyond_goal(f, goal_clearance, config);
    auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
    Controller c(f.robot, {}, config);
    // A few frames first: until the cube is seen to stand still, monitoring counts it as a person walking.
    for (int k = 0; k < 3; ++k) {
      set.timestamp_s = 0.05 * k;
      (void)step_at(c, f.path, f.path.length() - 0.1, &set, set.timestamp_s);
    }
    set.timestamp_s = 0.15;
    const Decision d = step_at(c, f.path, f.path.length() - 0.1, &set, set.timestamp_s);
    ASSERT_TRUE(d.path_checked) << goal_clearance << " " << to_string(d.reason) << " "
                                << (d.closest ? d.closest->distance : -1.0);
    if (goal_clearance > 0.12) {
      EXPECT_FALSE(d.replan_attempted) << "goal clearance " << goal_clearance;
      EXPECT_TRUE(d.action == Action::kFollow || d.action == Action::kScaleSpeed) << to_string(d.reason);
    } else {
      EXPECT_EQ(d.action, Action::kStop) << "goal clearance " << goal_clearance << ": " << to_string(d.reason);
    }
  }
}

TEST(Controller, APathFoundBlockedStaysCheckedAlittleBeyondTheCheckDistance) {
  // A cube on the goal blocks the path. Backing away along the path, the first arm position a fresh controller
  // calls clear is still checked (and stopped for) by one that has just found the path blocked, until the distance
  // has grown by the hysteresis; beyond that both call it clear.
  Fixture f;
  const ControllerConfig config = test_config();
  const test::VoxelBox on_goal = f.cube_at(f.path.length(), 0.08);
  const auto set = test::make_obstacles(std::span(&on_goal, 1), kResolution);
  const auto fresh = [&](double s) {
    Controller c(f.robot, {}, config);
    return step_at(c, f.path, s, &set);
  };
  double s_blocked = f.path.length() - 0.3;
  ASSERT_EQ(fresh(s_blocked).reason, Reason::kLocalGoalBlocked);
  double s_clear = s_blocked;
  while (s_clear > 0.0 && fresh(s_clear).reason != Reason::kClear) s_clear -= 0.002;
  ASSERT_GT(s_clear, 0.0) << "no clear position on the path";
  s_blocked = s_clear + 0.002;
  ASSERT_EQ(fresh(s_blocked).reason, Reason::kLocalGoalBlocked);
  const double clear_distance = fresh(s_clear).closest->distance;

  Controller latched(f.robot, {}, config);
  ASSERT_EQ(step_at(latched, f.path, s_blocked, &set).reason, Reason::kLocalGoalBlocked);
  const Decision next = step_at(latched, f.path, s_clear, &set, 0.01);
  EXPECT_EQ(next.action, Action::kStop);
  EXPECT_EQ(next.reason, Reason::kLocalGoalBlocked);
  // Farther than the hysteresis (5 cm) beyond: clear again.
  double s_far = s_clear;
  while (s_far > 0.0 && fresh(s_far).closest->distance < clear_distance + 0.06) s_far -= 0.01;
  ASSERT_GT(s_far, 0.0);
  EXPECT_EQ(step_at(latched, f.path, s_far, &set, 0.02).reason, Reason::kClear);
}

// Escalation (docs/avoidance.md): a still cube on the path, a local re-plan too small to pass it (one iteration: the
// straight motion to the local goal is blocked), deterministic settings (work budgets only).
ControllerConfig narrow_region_config() {
  ControllerConfig c = test_config();
  c.real_time = false;
  c.plan_max_iterations = 1;
  return c;
}

// Dense ground truth: no configuration of `p` touches `cube`.
void expect_clear_of(const Fixture& f, const planning::JointPath& p, const test::VoxelBox& cube) {
  const geometry::PlacedShape truth_shape = cube.shape(kResolution);
  const test::DenseTruth truth = test::dense_truth(f.robot.chain, f.robot.collision, f.bound, p.waypoints(),
                                                   std::span(&truth_shape, 1), 0.0, 5e-4, /*stop_at_first=*/false);
  EXPECT_FALSE(truth.collides) << "first contact at s=" << truth.first_s;
}

// Dense ground truth: the least clearance from `shape` along the joint path `waypoints` (one configuration twice
// for a single one).
double true_clearance(const Fixture& f, std::span<const VectorXd> waypoints, const geometry::PlacedShape& shape) {
  return test::dense_truth(f.robot.chain, f.robot.collision, f.bound, waypoints, std::span(&shape, 1), 0.0, 5e-4,
                           /*stop_at_first=*/false)
      .min_clearance;
}

TEST(ControllerEscalation, ADeadEndOfTheLocalRePlanIsPassedByAWiderOne) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  ControllerConfig off = narrow_region_config();
  off.escalation.enabled = false;
  Controller without(f.robot, {}, off);
  const Decision stuck = step_at(without, f.path, 0.3, &set);
  ASSERT_EQ(stuck.reason, Reason::kNoLocalPath) << "the small re-plan must fail";
  EXPECT_FALSE(stuck.escalated);

  ControllerConfig on = narrow_region_config();
  on.escalation.widen = 100.0;  // 100 iterations, in a region as large as the joint box
  Controller with(f.robot, {}, on);
  const Decision d = step_at(with, f.path, 0.3, &set);
  EXPECT_TRUE(d.escalated);
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  EXPECT_EQ(d.path->front(), f.path.at(0.3));
  EXPECT_EQ(d.path->back(), f.path.back());
  expect_clear_of(f, *d.path, cube);
}

TEST(ControllerEscalation, TheGlobalRePlanIsTakenUpAFixedNumberOfStepsAfterItsRequest) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  ControllerConfig config = narrow_region_config();
  config.escalation.widen = 1.0;  // the wider re-plan is the local one again: only the global one passes
  const auto take_up_step = static_cast<int>(std::ceil(config.escalation.global_budget_s / config.control_period_s));
  // Two controllers, the same inputs: the same steps, the same path.
  std::vector<planning::JointPath> paths;
  for (int run = 0; run < 2; ++run) {
    Controller c(f.robot, {}, config);
    Decision d = step_at(c, f.path, 0.3, &set);
    EXPECT_TRUE(d.escalated) << "the request";
    EXPECT_EQ(d.action, Action::kStop);
    int k = 1;
    for (; k <= take_up_step && d.action == Action::kStop; ++k) {
      Step st(f.path, 0.3, &set);  // the frame's time: it never goes stale
      st.input.new_frame = false;  // the same frame: no new round of stages
      d = c.step(st.input);
    }
    ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
    EXPECT_EQ(k - 1, take_up_step) << "taken up exactly " << take_up_step << " steps after the request";
    EXPECT_EQ(d.path->front(), f.path.at(0.3));
    EXPECT_EQ(d.path->back(), f.path.back());
    expect_clear_of(f, *d.path, cube);
    paths.push_back(*d.path);
  }
  EXPECT_EQ(paths[0].waypoints(), paths[1].waypoints());
}

// When the global re-plan finds no way either, the arm retreats to more clearance by a motion that never comes
// closer, and at rest there asks for a global re-plan again.
TEST(ControllerEscalation, WithoutAnyRePlanTheArmRetreatsToMoreClearanceAndTriesAgain) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  ControllerConfig config = narrow_region_config();
  config.escalation.widen = 1.0;
  config.escalation.global_iterations = 1;  // the straight motion to the goal is blocked: no global way either
  const auto take_up_step = static_cast<int>(std::ceil(config.escalation.global_budget_s / config.control_period_s));
  Controller c(f.robot, {}, config);
  const double s_arm = 0.3;
  Decision d = step_at(c, f.path, s_arm, &set);
  ASSERT_TRUE(d.closest.has_value());
  const double distance = d.closest->distance;
  for (int k = 1; k <= take_up_step; ++k) {
    Step st(f.path, s_arm, &set);
    st.input.new_frame = false;
    d = c.step(st.input);
  }
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  EXPECT_TRUE(d.escalated);
  const planning::JointPath retreat = *d.path;
  ASSERT_EQ(retreat.waypoint_count(), 2);
  EXPECT_EQ(retreat.front(), f.path.at(s_arm));
  // Dense ground truth along the retreat: never closer to the cube than the arm was (less the DCD's tolerance), and
  // more clearance at its end.
  const geometry::PlacedShape truth_shape = cube.shape(kResolution);
  const test::DenseTruth along = test::dense_truth(f.robot.chain, f.robot.collision, f.bound, retreat.waypoints(),
                                                   std::span(&truth_shape, 1), 0.0, 5e-4, /*stop_at_first=*/false);
  const std::vector<VectorXd> at_start = {retreat.front(), retreat.front()};
  const std::vector<VectorXd> at_end = {retreat.back(), retreat.back()};
  const double before = true_clearance(f, at_start, truth_shape);
  const double after = true_clearance(f, at_end, truth_shape);
  EXPECT_FALSE(along.collides);
  EXPECT_GT(along.min_clearance, before - 0.006) << "the arm had " << distance << " m (perceived)";
  EXPECT_GT(after, before + 0.01);

  // At rest at the retreat's end: a hold while a global re-plan from there runs.
  d = step_at(c, retreat, retreat.length(), &set);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_TRUE(d.escalated) << to_string(d.reason);
}

// The plant's tracking error can leave the arm a fraction of a millimetre inside the static scene's model, where no
// plan can start. At a dead end, at rest there, the arm first steps off the scene by a short joint motion along
// which it only moves away from the scene and keeps its clearance from the obstacle.
TEST(ControllerEscalation, AnArmAtRestInsideTheStaticSceneStepsOffItFirst) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  const double s_arm = 0.3;
  const VectorXd q = f.path.at(s_arm);
  // A plate under the hand, raised until the arm's padded shapes reach 0.5 mm into it.
  geometry::PlacedShape plate{geometry::Box::from_size(Vector3d(0.6, 0.6, 0.02))};
  const Vector3d hand = f.hand_at(q);
  plate.X_WS.translation() = Vector3d(hand.x(), hand.y(), hand.z() - 0.2);
  const auto static_clearance = [&f](const geometry::PlacedShape& shape, const VectorXd& at) {
    return ObstacleChecker(f.robot.chain, f.robot.collision, static_obstacle_set(std::span(&shape, 1)))
        .static_clearance(at);
  };
  plate.X_WS.translation().z() += static_clearance(plate, q) + 5e-4;
  ASSERT_NEAR(static_clearance(plate, q), -5e-4, 1e-6);

  ControllerConfig config = narrow_region_config();
  config.escalation.widen = 1.0;
  Controller c(f.robot, std::span(&plate, 1), config);
  const Decision d = step_at(c, f.path, s_arm, &set);
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  EXPECT_TRUE(d.escalated);
  ASSERT_GE(d.path->waypoint_count(), 3);
  EXPECT_EQ(d.path->front(), q);
  EXPECT_EQ(d.path->back(), f.path.back());
  const std::vector<VectorXd> step = {d.path->waypoint(0), d.path->waypoint(1)};
  EXPECT_GT(static_clearance(plate, step[1]), 0.004) << "off the plate by more than the plant's tracking error";
  EXPECT_LT((step[1] - step[0]).cwiseAbs().maxCoeff(), 0.05) << "a short step";
  // Ground truth along the step: the cube stays at least as far as the path clearance (or as it was).
  const geometry::PlacedShape cube_shape = cube.shape(kResolution);
  const std::vector<VectorXd> at_start = {q, q};
  const double before = true_clearance(f, at_start, cube_shape);
  const double along = true_clearance(f, step, cube_shape);
  EXPECT_GT(along, std::min(before, c.config().safe_distance_m) - 0.006);

  // The same dead end with the arm clear of the plate (1 cm lower): no step off, escalation as usual.
  plate.X_WS.translation().z() -= 0.01;
  Controller clear(f.robot, std::span(&plate, 1), config);
  const Decision held = step_at(clear, f.path, s_arm, &set);
  EXPECT_EQ(held.action, Action::kStop) << to_string(held.reason);
}

TEST(Controller, NoLocalPathWithinTheBudgetStopsAndRetriesOnTheNextFrame) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  ControllerConfig config = test_config();
  config.plan_max_iterations = 1;  // the straight motion to the local goal is blocked; one iteration cannot solve
  Controller c(f.robot, {}, config);
  Decision d = step_at(c, f.path, 0.3, &set);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kNoLocalPath);
  EXPECT_TRUE(d.replan_attempted);
  // The same frame again: not retried (the budget would be spent for the same answer), still a stop.
  Step again(f.path, 0.3, &set);
  again.input.new_frame = false;
  d = c.step(again.input);
  EXPECT_EQ(d.reason, Reason::kNoLocalPath);
  EXPECT_FALSE(d.replan_attempted);
  // A new frame: retried.
  d = step_at(c, f.path, 0.3, &set);
  EXPECT_TRUE(d.replan_attempted);
}

TEST(Controller, DeadlineOverrunStops) {
  Fixture f;
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  double now = 0.0;
  ControllerConfig config = test_config();
  config.deadline_s = 0.05;
  Controller c(f.robot, {}, config, [&now] { return now += 0.1; });  // every clock reading 0.1 s later
  const Decision d = step_at(c, f.path, 0.0, &empty);
  EXPECT_EQ(d.action, Action::kStop);
  EXPECT_EQ(d.reason, Reason::kDeadlineOverrun);
  EXPECT_GT(d.times.total_s, config.deadline_s);
}

// Out of real time the clock only measures: a clock that says every step took 10 s and a re-plan budget of a
// nanosecond change nothing; the work budget alone ends the re-plan. In real time the same settings stop the arm.
TEST(Controller, OutOfRealTimeTheClockOnlyMeasures) {
  Fixture f;
  const test::VoxelBox cube = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&cube, 1), kResolution);
  ControllerConfig config = test_config();
  config.deadline_s = 0.05;
  config.plan_budget_s = 1e-9;
  config.real_time = false;
  double now = 0.0;
  Controller slow(f.robot, {}, config, [&now] { return now += 10.0; });
  Controller steady(f.robot, {}, config);
  const Decision d = step_at(slow, f.path, 0.3, &set);
  const Decision reference = step_at(steady, f.path, 0.3, &set);
  ASSERT_EQ(d.action, Action::kNewPath) << to_string(d.reason);
  EXPECT_EQ(d.reason, Reason::kReplanned);
  EXPECT_GT(d.times.total_s, config.deadline_s) << "the step was timed, and late";
  ASSERT_TRUE(reference.path.has_value());
  EXPECT_EQ(d.path->waypoints(), reference.path->waypoints());

  config.real_time = true;
  Controller hurried(f.robot, {}, config);
  EXPECT_EQ(step_at(hurried, f.path, 0.3, &set).reason, Reason::kNoLocalPath) << "a nanosecond finds no path";
  config.plan_budget_s = test_config().plan_budget_s;
  Controller late(f.robot, {}, config, [&now] { return now += 10.0; });
  EXPECT_EQ(step_at(late, f.path, 0.3, &set).reason, Reason::kDeadlineOverrun);
}

TEST(Controller, InvalidRobotStateStops) {
  Fixture f;
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  Controller c(f.robot, {}, test_config());
  Step nan(f.path, 0.0, &empty);
  nan.q[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.step(nan.input).reason, Reason::kInvalidState);
  Step short_q(f.path, 0.0, &empty);
  short_q.input.q = short_q.input.q.subspan(0, 6);
  EXPECT_EQ(c.step(short_q.input).reason, Reason::kInvalidState);
  Step no_path(f.path, 0.0, &empty);
  no_path.input.path = nullptr;
  EXPECT_EQ(c.step(no_path.input).reason, Reason::kInvalidState);
}

TEST(Controller, HealthyStepsReportThatTheLastResortCatchNeverFired) {
  Fixture f;
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  Controller c(f.robot, {}, test_config());
  for (double s : {0.0, 0.3, 0.6}) EXPECT_EQ(step_at(c, f.path, s, &empty).faults_caught, 0u);
}

TEST(Controller, AThrowingCalleeStopsTheArmAndIsCountedInEveryLaterDecision) {
  Fixture f;
  perception::ObstacleSet empty;
  empty.status = perception::FrameStatus::kOk;
  // The clock is the one callee a test can make throw: once, at the first call of the second step.
  bool fail_next = false;
  const StepClock clock = [&fail_next]() -> double {
    if (fail_next) {
      fail_next = false;
      throw std::runtime_error("clock failure");
    }
    return 0.0;
  };
  Controller c(f.robot, {}, test_config(), clock);
  const Decision first = step_at(c, f.path, 0.0, &empty);
  EXPECT_EQ(first.faults_caught, 0u);
  EXPECT_EQ(first.action, Action::kFollow);
  fail_next = true;
  const Decision failed = step_at(c, f.path, 0.0, &empty);
  EXPECT_FALSE(fail_next);
  EXPECT_EQ(failed.action, Action::kStop);
  EXPECT_EQ(failed.reason, Reason::kInvalidState);
  EXPECT_EQ(failed.faults_caught, 1u);
  const Decision after = step_at(c, f.path, 0.0, &empty);
  EXPECT_EQ(after.action, Action::kFollow);
  EXPECT_EQ(after.faults_caught, 1u);
}

TEST(Controller, RefusesInvalidSettings) {
  Fixture f;
  ControllerConfig config;
  config.stop_distance_m = 0.2;  // above the safe distance
  EXPECT_THROW(Controller(f.robot, {}, config), veer::InputError);
  // Out of real time nothing but the iteration cap would end a re-plan.
  ControllerConfig uncapped;
  uncapped.real_time = false;
  uncapped.plan_max_iterations = 0;
  EXPECT_THROW(Controller(f.robot, {}, uncapped), veer::InputError);
}

// A still obstacle ahead of the hand, seen in two frames (so that its speed is measured: 0), at a clearance of
// `gap` metres from the arm's padded shapes.
struct StillObstacleAhead {
  StillObstacleAhead(const Fixture& f, double s_obstacle) : box(f.cube_at(s_obstacle, 0.06)) {
    first = test::make_obstacles(std::span(&box, 1), kResolution);
    second = test::make_obstacles(std::span(&box, 1), kResolution);
    first.timestamp_s = 0.0;
    second.timestamp_s = 1.0 / 30.0;
  }
  test::VoxelBox box;
  perception::ObstacleSet first, second;
};

// The arm moving along the path at speed `sdot` (rad/s) at arc length s, time t.
Decision moving_step(Controller& c, const planning::JointPath& path, double s, double sdot,
                     const perception::ObstacleSet* set, double t) {
  Step st(path, s, set, t);
  const std::optional<planning::PathPosition> here = path.find_position_at(s);
  const VectorXd u = (path.waypoint(here->segment + 1) - path.waypoint(here->segment)).normalized();
  st.qdot = u * sdot;
  st.input.nominal_path_speed = sdot;
  return c.step(st.input);
}

TEST(SeparationMonitoring, KeepsTheProtectiveSeparationOnTopOfTheSafeDistanceWhenClosingIn) {
  Fixture f;
  const double s = 0.3;
  double previous_factor = 1.0;
  int limited = 0;
  // The same still obstacle ever closer ahead: the allowed speed falls, and where it binds the protective
  // separation at that speed uses up exactly the clearance beyond the safe distance.
  for (double ahead : {1.2, 1.0, 0.85, 0.7, 0.6}) {
    const StillObstacleAhead o(f, s + ahead);
    Controller c(f.robot, {}, ssm_config());
    (void)moving_step(c, f.path, s, 1.5, &o.first, 0.02);
    const Decision d = moving_step(c, f.path, s, 1.5, &o.second, 0.02 + 1.0 / 30.0);
    ASSERT_TRUE(d.closest.has_value()) << "ahead " << ahead;
    const double factor = d.action == Action::kStop ? 0.0 : d.speed_factor;
    EXPECT_LE(factor, previous_factor + 1e-12) << "ahead " << ahead;
    previous_factor = factor;
    const ControllerConfig& cfg = c.config();
    // Every term as the formula has it: the obstacle is still, the arm closes in.
    EXPECT_EQ(d.separation.obstacle_travel_m, 0.0) << "ahead " << ahead;
    EXPECT_EQ(d.separation.intrusion_m, cfg.intrusion_distance_m);
    EXPECT_NEAR(d.separation.reaction_time_s, 0.02 + cfg.command_latency_s + cfg.control_period_s, 1e-9);
    EXPECT_NEAR(d.separation.total_m,
                d.separation.obstacle_travel_m + d.separation.reaction_travel_m + d.separation.stopping_m +
                    d.separation.intrusion_m,
                1e-12);
    if (d.reason == Reason::kSeparation && d.action == Action::kScaleSpeed) {
      ++limited;
      EXPECT_GT(factor, 0.0);
      EXPECT_LT(factor, 1.0);
      EXPECT_NEAR(d.closest->distance - d.separation.total_m, cfg.safe_distance_m, 1e-6) << "ahead " << ahead;
    } else if (d.reason != Reason::kSeparation) {
      EXPECT_GE(d.closest->distance - d.separation.total_m, cfg.safe_distance_m - 1e-9) << "ahead " << ahead;
    }
  }
  EXPECT_GE(limited, 1);
  EXPECT_LT(previous_factor, 1.0);
}

// A person holding still closer to the path ahead than the separation an approach needs: the arm, at rest, may not
// move on along its path; after escalation.after it escalates to another way instead of waiting for good.
TEST(SeparationMonitoring, AStillObstacleThatHoldsTheArmInASeparationStopIsEscalatedPast) {
  Fixture f;
  const double s = 0.3;
  ControllerConfig config = ssm_config();
  config.real_time = false;
  // The obstacle ahead, placed where the arm at rest gets a separation stop.
  std::optional<StillObstacleAhead> o;
  for (double ahead = 0.6; ahead > 0.1 && !o; ahead -= 0.01) {
    StillObstacleAhead candidate(f, s + ahead);
    Controller probe(f.robot, {}, config);
    (void)step_at(probe, f.path, s, &candidate.first, 0.0);
    const Decision d = step_at(probe, f.path, s, &candidate.second, candidate.second.timestamp_s);  // tracked still
    if (d.reason == Reason::kSeparation && d.action == Action::kStop) o.emplace(f, s + ahead);
  }
  ASSERT_TRUE(o.has_value()) << "no placement gives a separation stop";
  Controller c(f.robot, {}, config);
  double escalated_at = -1.0;
  std::optional<planning::JointPath> issued;
  double t = 0.0;
  for (; t < config.escalation.after_s + 3.0 && !issued; t += config.control_period_s) {
    o->first.timestamp_s = t;
    const Decision d = step_at(c, f.path, s, &o->first, t);
    if (d.escalated && escalated_at < 0.0) escalated_at = t;
    if (escalated_at < 0.0) {
      EXPECT_EQ(d.reason, Reason::kSeparation) << "t " << t;
      EXPECT_EQ(d.action, Action::kStop) << "t " << t;
    }
    if (d.action == Action::kNewPath) issued = *d.path;
  }
  ASSERT_GE(escalated_at, 0.0) << "never escalated";
  EXPECT_GE(escalated_at, config.escalation.after_s) << "not before escalation.after";
  // What escalation issues inside the separation monitoring needs is a path monitoring lets the arm start on: it
  // does not close in on the obstacle (else the next step stops the arm again, for good).
  ASSERT_TRUE(issued.has_value()) << "escalation issued no path";
  o->first.timestamp_s = t;
  const Decision next = step_at(c, *issued, 0.0, &o->first, t);
  EXPECT_FALSE(next.action == Action::kStop && next.reason == Reason::kSeparation);
}

TEST(SeparationMonitoring, AnObstacleOfUnknownSpeedCountsAsAPersonWalking) {
  Fixture f;
  const double s = 0.3;
  const StillObstacleAhead o(f, s + 0.7);
  Controller first_look(f.robot, {}, ssm_config());
  const Decision unknown = moving_step(first_look, f.path, s, 0.6, &o.first, 0.02);  // one frame: speed unknown
  Controller second_look(f.robot, {}, ssm_config());
  (void)moving_step(second_look, f.path, s, 0.6, &o.first, 0.02);
  const Decision tracked = moving_step(second_look, f.path, s, 0.6, &o.second, 0.02 + 1.0 / 30.0);
  const Separation& u = unknown.separation;
  EXPECT_NEAR(u.obstacle_travel_m, 1.6 * (u.reaction_time_s + u.stopping_time_s), 1e-9);
  EXPECT_EQ(tracked.separation.obstacle_travel_m, 0.0);
  EXPECT_GT(u.total_m, tracked.separation.total_m);
  const double f_unknown = unknown.action == Action::kStop ? 0.0 : unknown.speed_factor;
  const double f_tracked = tracked.action == Action::kStop ? 0.0 : tracked.speed_factor;
  EXPECT_LT(f_unknown, f_tracked);
}

TEST(SeparationMonitoring, AnArmMovingAwayIsNotHeldBack) {
  Fixture f;
  // The obstacle behind the hand: the arm's motion opens the clearance, whatever the separation says.
  const double s = 0.5;
  const StillObstacleAhead o(f, s - 0.25);
  Controller c(f.robot, {}, ssm_config());
  (void)moving_step(c, f.path, s, 0.6, &o.first, 0.02);
  const Decision d = moving_step(c, f.path, s, 0.6, &o.second, 0.02 + 1.0 / 30.0);
  EXPECT_NE(d.reason, Reason::kSeparation);
  EXPECT_NE(d.action, Action::kStop);
}

TEST(SeparationMonitoring, DecidesForTheArmWhereItWillBeWhenTheCommandActs) {
  Fixture f;
  const test::VoxelBox block = f.cube_at(0.6, 0.08);
  const auto set = test::make_obstacles(std::span(&block, 1), kResolution);
  ControllerConfig config = test_config();
  config.command_latency_s = 0.05;
  Controller c(f.robot, {}, config);
  Step st(f.path, 0.3, &set);
  const std::optional<planning::PathPosition> here = f.path.find_position_at(0.3);
  const VectorXd u = (f.path.waypoint(here->segment + 1) - f.path.waypoint(here->segment)).normalized();
  st.qdot = u * 0.4;
  const Decision d = c.step(st.input);
  ASSERT_EQ(d.action, Action::kNewPath) << avoidance::to_string(d.reason);
  // The new path starts where the arm will be when it takes the path: 0.05 s on at its velocity.
  EXPECT_LT((d.path->front() - (st.q + 0.05 * st.qdot)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace veer::avoidance
