// LocalPlanner on closed-form test spaces: every returned path is checked densely against the
// test's own validity function (not the motion checker the planner used), ends exactly at start
// and goal, and repeats bit for bit for a seed.
#include "veer/planning/local_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_spaces.hpp"
#include "veer/error.hpp"

namespace veer::planning {
namespace {

using test::BoxWorld;
using test::densely_valid;
using test::PlanarArm;
using test::uniform_bounds;

Eigen::VectorXd axis(int n, int j, double value) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  q(j) = value;
  return q;
}

BoxWorld wall2d() { return BoxWorld({{Eigen::Vector2d(-0.3, -0.6), Eigen::Vector2d(0.3, 0.6)}}, 0.05); }

BoxWorld block7d() { return BoxWorld({{Eigen::VectorXd::Constant(7, -0.4), Eigen::VectorXd::Constant(7, 0.4)}}, 0.02); }

// A hollow cube 0.5 <= |q|_inf <= 0.6 around the origin: the origin is valid but unreachable.
BoxWorld shell7d() {
  std::vector<test::Box> boxes;
  for (int j = 0; j < 7; ++j) {
    for (const double side : {-1.0, 1.0}) {
      test::Box b{Eigen::VectorXd::Constant(7, -0.6), Eigen::VectorXd::Constant(7, 0.6)};
      b.lower(j) = side > 0 ? 0.5 : -0.6;
      b.upper(j) = side > 0 ? 0.6 : -0.5;
      boxes.push_back(b);
    }
  }
  return BoxWorld(boxes, 0.0);
}

PlanarArm arm() { return PlanarArm({0.5, 0.4, 0.3}, {{Eigen::Vector2d(0.0, 0.9), 0.15}}, 0.02); }

void expect_solution(const PlanResult& r, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                     const StateChecker& truth, double step, const std::string& what) {
  ASSERT_EQ(r.status, PlanStatus::kSolved) << what << ": " << to_string(r.status);
  ASSERT_TRUE(r.path.has_value()) << what;
  EXPECT_EQ(r.path->front(), start) << what;
  EXPECT_EQ(r.path->back(), goal) << what;
  EXPECT_TRUE(densely_valid(*r.path, truth, step)) << what;
  EXPECT_GT(r.total_time_s, 0.0) << what;
}

TEST(LocalPlanner, RejectsUnknownPlannerAndBadBounds) {
  PlannerOptions o;
  o.planner = "NoSuchPlanner";
  EXPECT_THROW(LocalPlanner(uniform_bounds(2, 1.0), o), InputError);
  EXPECT_THROW(LocalPlanner(JointBounds{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}), InputError);
  EXPECT_THROW(LocalPlanner(JointBounds{Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)}), InputError);
  EXPECT_THROW(LocalPlanner(JointBounds{}), InputError);
  PlannerOptions b;
  b.time_budget_s = 0.0;
  EXPECT_THROW(LocalPlanner(uniform_bounds(2, 1.0), b), InputError);
}

TEST(LocalPlanner, FreeStraightMotionIsReturnedDirectly) {
  const BoxWorld world({}, 0.0);
  LocalPlanner planner(uniform_bounds(3, 2.0));
  const Eigen::VectorXd a = Eigen::Vector3d(-1, 0.5, 0), b = Eigen::Vector3d(1, -0.5, 0.3);
  const PlanResult r = planner.plan(a, b, world, world);
  expect_solution(r, a, b, world, 1e-3, "free");
  EXPECT_TRUE(r.direct);
  EXPECT_EQ(r.path->waypoint_count(), 2);
}

TEST(LocalPlanner, EveryNamedPlannerGoesAroundAWall) {
  const BoxWorld world = wall2d();
  const Eigen::VectorXd a = Eigen::Vector2d(-1, 0), b = Eigen::Vector2d(1, 0);
  ASSERT_FALSE(world.is_motion_valid(a, b));
  for (const std::string& name : available_planners()) {
    PlannerOptions o;
    o.planner = name;
    // Budgets here are generous so that a loaded machine never decides an outcome; RRTstar uses
    // its whole budget, so an iteration cap ends it.
    o.time_budget_s = 30.0;
    if (name == "RRTstar") o.max_iterations = 3000;
    LocalPlanner planner(uniform_bounds(2, 2.0), o);
    const PlanResult r = planner.plan(a, b, world, world, 3);
    expect_solution(r, a, b, world, 1e-3, name);
    EXPECT_FALSE(r.direct) << name;
    EXPECT_GT(r.motion_checks, 0u) << name;
  }
}

TEST(LocalPlanner, PlanarArmAvoidsCircleUnderDenseCheck) {
  const PlanarArm world = arm();
  const Eigen::VectorXd a = Eigen::Vector3d(0.2, 0.3, 0.2), b = Eigen::Vector3d(2.6, -0.3, -0.2);
  ASSERT_TRUE(world.is_valid(a) && world.is_valid(b));
  ASSERT_FALSE(world.is_motion_valid(a, b));  // the straight joint motion sweeps through the circle
  PlannerOptions o;
  o.time_budget_s = 30.0;
  LocalPlanner planner(uniform_bounds(3, M_PI), o);
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    const PlanResult r = planner.plan(a, b, world, world, seed);
    expect_solution(r, a, b, world, 1e-3, "seed " + std::to_string(seed));
  }
}

TEST(LocalPlanner, SameSeedSamePathRegardlessOfEarlierCalls) {
  const BoxWorld world = block7d();
  const Eigen::VectorXd a = axis(7, 0, -1.0), b = axis(7, 0, 1.0);
  for (const std::string name :
       {"RRTConnect", "RRT", "LazyRRT", "EST", "BiEST", "SBL", "BiTRRT", "LazyPRM", "RRTstar"}) {
    PlannerOptions o;
    o.planner = name;
    o.time_budget_s = 30.0;
    if (name == "RRTstar") o.max_iterations = 300;  // anytime: repeatable only under an iteration cap
    LocalPlanner planner(uniform_bounds(7, 2.0), o);
    const PlanResult first = planner.plan(a, b, world, world, 42);
    const PlanResult other = planner.plan(a, b, world, world, 43);
    const PlanResult again = planner.plan(a, b, world, world, 42);
    LocalPlanner fresh(uniform_bounds(7, 2.0), o);
    const PlanResult third = fresh.plan(a, b, world, world, 42);
    ASSERT_EQ(first.status, PlanStatus::kSolved) << name;
    ASSERT_EQ(again.status, PlanStatus::kSolved) << name;
    ASSERT_EQ(third.status, PlanStatus::kSolved) << name;
    ASSERT_EQ(other.status, PlanStatus::kSolved) << name;
    EXPECT_EQ(first.path->waypoints(), again.path->waypoints()) << name << " seed 42";
    EXPECT_EQ(first.path->waypoints(), third.path->waypoints()) << name << " seed 42";
    EXPECT_EQ(first.samples, again.samples) << name;
    EXPECT_NE(first.path->waypoints(), other.path->waypoints()) << name << " seeds 42 and 43";
    expect_solution(first, a, b, world, 1e-3, name);
  }
}

TEST(LocalPlanner, UnreachableGoalTimesOut) {
  const BoxWorld world = shell7d();
  const Eigen::VectorXd a = axis(7, 0, 1.5), b = Eigen::VectorXd::Zero(7);
  ASSERT_TRUE(world.is_valid(b));
  PlannerOptions o;
  o.time_budget_s = 0.005;
  LocalPlanner planner(uniform_bounds(7, 2.0), o);
  const PlanResult r = planner.plan(a, b, world, world);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_FALSE(r.path.has_value());
  EXPECT_GT(r.iterations, 0u);
  EXPECT_GE(r.total_time_s, o.time_budget_s);
  // The iteration cap ends the search too, long before a generous budget.
  PlannerOptions capped;
  capped.time_budget_s = 60.0;
  capped.max_iterations = 200;
  LocalPlanner limited(uniform_bounds(7, 2.0), capped);
  const PlanResult c = limited.plan(a, b, world, world);
  EXPECT_EQ(c.status, PlanStatus::kTimeout);
  EXPECT_LE(c.iterations, 201u);
}

// Without the wall-clock budget only work ends a call: a budget of a microsecond, which would end it at once, is
// ignored; the iteration cap ends the search and the work done is the same on every call.
TEST(LocalPlanner, WithoutAWallClockBudgetTheIterationCapAloneEndsTheCall) {
  const BoxWorld world = shell7d();
  const Eigen::VectorXd a = axis(7, 0, 1.5), b = Eigen::VectorXd::Zero(7);
  PlannerOptions o;
  o.wall_clock_budget = false;
  o.time_budget_s = 1e-6;
  o.max_iterations = 200;
  LocalPlanner planner(uniform_bounds(7, 2.0), o);
  const PlanResult r = planner.plan(a, b, world, world, 7);
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.iterations, 201u) << "200 polls go on, the 201st ends the search";
  const PlanResult again = planner.plan(a, b, world, world, 7);
  EXPECT_EQ(again.iterations, r.iterations);
  EXPECT_EQ(again.samples, r.samples);
  EXPECT_EQ(again.state_checks, r.state_checks);
  EXPECT_EQ(again.motion_checks, r.motion_checks);
  // Nothing else would end it.
  PlannerOptions unbounded = o;
  unbounded.max_iterations = 0;
  EXPECT_THROW(LocalPlanner(uniform_bounds(7, 2.0), unbounded), InputError);
}

// A solved call shortcuts with all its attempts, not with what a budget left: the same path as under a generous
// wall-clock budget.
TEST(LocalPlanner, WithoutAWallClockBudgetShortcuttingUsesAllItsAttempts) {
  const BoxWorld world = wall2d();
  const Eigen::VectorXd a = Eigen::Vector2d(-0.8, 0.0), b = Eigen::Vector2d(0.8, 0.0);
  PlannerOptions work;
  work.wall_clock_budget = false;
  work.time_budget_s = 1e-9;
  work.max_iterations = 100000;
  PlannerOptions generous = work;
  generous.wall_clock_budget = true;
  generous.time_budget_s = 30.0;
  const PlanResult w = LocalPlanner(uniform_bounds(2, 1.0), work).plan(a, b, world, world, 3);
  const PlanResult g = LocalPlanner(uniform_bounds(2, 1.0), generous).plan(a, b, world, world, 3);
  expect_solution(w, a, b, world, 1e-3, "work budget");
  ASSERT_EQ(g.status, PlanStatus::kSolved);
  EXPECT_FALSE(w.direct);
  EXPECT_EQ(w.path->waypoints(), g.path->waypoints());
  EXPECT_EQ(w.motion_checks, g.motion_checks);
}

TEST(LocalPlanner, InvalidStartAndGoalAreReportedNotThrown) {
  const BoxWorld world = block7d();
  LocalPlanner planner(uniform_bounds(7, 2.0));
  const Eigen::VectorXd ok = axis(7, 0, -1.0);
  const Eigen::VectorXd inside = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd outside_bounds = axis(7, 3, 2.5);
  Eigen::VectorXd nan = ok;
  nan(2) = std::numeric_limits<double>::quiet_NaN();
  const Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(6);
  for (const Eigen::VectorXd& bad : {inside, outside_bounds, nan, wrong_size}) {
    EXPECT_EQ(planner.plan(ok, bad, world, world).status, PlanStatus::kInvalidGoal);
    EXPECT_EQ(planner.plan(bad, ok, world, world).status, PlanStatus::kInvalidStart);
  }
}

TEST(LocalPlanner, GlobalPlanAroundTheStaticScene) {
  const PlanarArm world = arm();
  const Eigen::VectorXd a = Eigen::Vector3d(0.2, 0.3, 0.2), b = Eigen::Vector3d(2.6, -0.3, -0.2);
  PlannerOptions o = global_planner_options();
  o.time_budget_s = 30.0;
  const PlanResult r = plan_global(uniform_bounds(3, M_PI), a, b, world, world, o);
  expect_solution(r, a, b, world, 1e-3, "global");
}

}  // namespace
}  // namespace veer::planning
