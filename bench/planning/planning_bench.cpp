// Planning layer benchmarks: time parameterisation of a 7-DOF path, and local goal + re-plan +
// splice on a fixed suite of blocked 7-D paths (joint-space boxes, closed-form checkers from
// tests/planning/test_spaces.hpp) against plain OMPL SimpleSetup (RRTConnect + its simplifier).
#include <benchmark/benchmark.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "test_spaces.hpp"
#include "veer/planning/joint_path.hpp"
#include "veer/planning/local_goal.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/planning/time_parameterization.hpp"

namespace {

using namespace veer::planning;
using Clock = std::chrono::steady_clock;
constexpr unsigned kSeed = 2024;
constexpr int kJoints = 7;
constexpr double kBudget = 0.020;

JointMotionLimits baxter_like_limits() {
  // Baxter's arm: 2.0 rad/s shoulder/elbow, 4.0 rad/s wrist (URDF velocity limits).
  JointMotionLimits l;
  l.max_velocity = (Eigen::VectorXd(kJoints) << 2.0, 2.0, 2.0, 2.0, 4.0, 4.0, 4.0).finished();
  l.max_acceleration = Eigen::VectorXd::Constant(kJoints, 4.0);
  return l;
}

JointPath random_path(std::mt19937& rng, int waypoints) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<Eigen::VectorXd> w;
  for (int i = 0; i < waypoints; ++i) {
    Eigen::VectorXd q(kJoints);
    for (int j = 0; j < kJoints; ++j) q(j) = u(rng);
    w.push_back(q);
  }
  return JointPath(w);
}

void BM_TimeParameterize(benchmark::State& state, int waypoints) {
  std::mt19937 rng(kSeed);
  const JointPath path = random_path(rng, waypoints);
  const JointMotionLimits limits = baxter_like_limits();
  for (auto _ : state) {
    TimeParameterization tp(path, limits);
    benchmark::DoNotOptimize(tp.duration());
  }
  state.counters["waypoints"] = waypoints;
}

void BM_StateAt(benchmark::State& state, int waypoints) {
  std::mt19937 rng(kSeed);
  const TimeParameterization tp(random_path(rng, waypoints), baxter_like_limits());
  double t = 0.0;
  const double dt = tp.duration() / 1000.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tp.path_state_at(t));
    t = t + dt > tp.duration() ? 0.0 : t + dt;
  }
}

void BM_Retime(benchmark::State& state, int waypoints) {
  std::mt19937 rng(kSeed);
  const TimeParameterization tp(random_path(rng, waypoints), baxter_like_limits());
  const double t = 0.3 * tp.duration();
  for (auto _ : state) benchmark::DoNotOptimize(tp.retimed(t, 0.5).duration());
}

// One blocked local re-plan problem: straight global path a -> b through boxes in joint space.
struct Case {
  test::BoxWorld world;
  JointPath global;
};

const JointBounds& bounds() {
  static const JointBounds b = test::uniform_bounds(kJoints, 2.5);
  return b;
}

// Local goal beyond the first collision on the global path (found by a scan, standing in for
// the path checker), measured from the path's start.
LocalGoal local_goal(const Case& c) {
  double s_hit = 0.0;
  while (c.world.is_valid(c.global.at(s_hit))) s_hit += 0.01;
  LocalGoalOptions o;
  o.safe_distance_m = 0.05;
  o.margin_m = 0.05;
  o.resolution = 0.01;
  const auto clearance = [&](const Eigen::VectorXd& q) { return c.world.clearance(q); };
  // Box clearance is 1-Lipschitz in joint space: a step of the deficit cannot reach the target.
  const auto step = [](const Eigen::VectorXd&, double distance) { return distance; };
  return find_local_goal(c.global, c.global.position_at(s_hit), clearance, o, step);
}

// Boxes of half-width 0.3 .. 1.0 rad per joint (from a small block to a wall across most of a
// joint's range) placed on the straight path between two random configurations; a case is kept
// when both ends are clear, the straight motion is blocked, and it is feasible: an offline plan
// with a 2 s budget reaches the local goal.
std::vector<Case> make_suite(int boxes, int count) {
  std::mt19937 rng(kSeed + boxes);
  std::uniform_real_distribution<double> u(-1.8, 1.8);
  std::uniform_real_distribution<double> half(0.3, 1.0);
  std::uniform_real_distribution<double> along(0.35, 0.65);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::vector<Case> suite;
  while (static_cast<int>(suite.size()) < count) {
    Eigen::VectorXd a(kJoints), b(kJoints);
    for (int j = 0; j < kJoints; ++j) {
      a(j) = u(rng);
      b(j) = u(rng);
    }
    std::vector<test::Box> bx;
    for (int k = 0; k < boxes; ++k) {
      Eigen::VectorXd c = a + along(rng) * (b - a);
      Eigen::VectorXd h(kJoints);
      for (int j = 0; j < kJoints; ++j) {
        c(j) += jitter(rng);
        h(j) = half(rng);
      }
      bx.push_back({c - h, c + h});
    }
    test::BoxWorld world(bx, 0.02);
    if (!world.is_valid(a) || !world.is_valid(b) || world.is_motion_valid(a, b)) continue;
    if (world.clearance(a) < 0.2 || world.clearance(b) < 0.2) continue;
    Case c{world, JointPath({a, b})};
    const LocalGoal goal = local_goal(c);
    if (goal.status != LocalGoalStatus::kFound) continue;
    if (plan_global(bounds(), a, goal.q, world, world).status != PlanStatus::kSolved) continue;
    suite.push_back(std::move(c));
  }
  return suite;
}

// Checks made by one side, summed over its cases: the work the checkers did.
struct CheckCount {
  std::size_t states{0};
  std::size_t motions{0};
};

void report(benchmark::State& state, std::vector<double>& times, std::size_t solved, std::size_t in_budget,
            const CheckCount& checks) {
  std::sort(times.begin(), times.end());
  const auto n = static_cast<double>(times.size());
  state.counters["state_checks"] = n > 0 ? static_cast<double>(checks.states) / n : 0.0;
  state.counters["motion_checks"] = n > 0 ? static_cast<double>(checks.motions) / n : 0.0;
  state.counters["median_ms"] = times.empty() ? 0.0 : 1e3 * times[times.size() / 2];
  state.counters["p95_ms"] = times.empty() ? 0.0 : 1e3 * times[times.size() * 95 / 100];
  state.counters["worst_ms"] = times.empty() ? 0.0 : 1e3 * times.back();
  state.counters["solved"] = n > 0 ? static_cast<double>(solved) / n : 0.0;
  state.counters["in_20ms"] = n > 0 ? static_cast<double>(in_budget) / n : 0.0;
}

// veer's side; with `built_per_call` its LocalPlanner is built inside the timed region for every case, as the
// controller does (its region changes per re-plan), otherwise once for the suite.
void BM_ReplanVeer(benchmark::State& state, int boxes, bool built_per_call) {
  const std::vector<Case> suite = make_suite(boxes, 50);
  std::optional<LocalPlanner> kept;
  if (!built_per_call) kept.emplace(bounds());
  CheckCount checks;
  std::vector<double> times;
  std::size_t solved = 0, in_budget = 0, i = 0;
  for (auto _ : state) {
    const Case& c = suite[i % suite.size()];
    const auto t0 = Clock::now();
    std::optional<LocalPlanner> fresh;
    if (built_per_call) fresh.emplace(bounds());
    LocalPlanner& planner = built_per_call ? *fresh : *kept;
    const LocalGoal goal = local_goal(c);
    const PathPosition from{0, 0.0};
    const PlanResult r = planner.plan(c.global.front(), goal.q, c.world, c.world, static_cast<std::uint32_t>(i + 1));
    bool ok = r.status == PlanStatus::kSolved;
    if (ok) benchmark::DoNotOptimize(c.global.splice(from, goal.position, *r.path).length());
    checks.states += r.state_checks;
    checks.motions += r.motion_checks;
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    times.push_back(dt);
    solved += ok;
    in_budget += ok && dt <= kBudget;
    ++i;
  }
  report(state, times, solved, in_budget, checks);
}

// Plain OMPL as a user would write it: SimpleSetup, RRTConnect, OMPL's discrete motion validator
// at its default resolution, simplifySolution() in the same budget; same local goal.
void BM_ReplanOmplSimpleSetup(benchmark::State& state, int boxes) {
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::vector<Case> suite = make_suite(boxes, 50);
  CheckCount checks;
  std::vector<double> times;
  std::size_t solved = 0, in_budget = 0, i = 0;
  for (auto _ : state) {
    const Case& c = suite[i % suite.size()];
    const auto t0 = Clock::now();
    const LocalGoal goal = local_goal(c);
    auto space = std::make_shared<ob::RealVectorStateSpace>(kJoints);
    ob::RealVectorBounds rb(kJoints);
    rb.setLow(-2.5);
    rb.setHigh(2.5);
    space->setBounds(rb);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([&](const ob::State* s) {
      ++checks.states;
      return c.world.is_valid(
          Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, kJoints));
    });
    ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    ob::ScopedState<> start(space), target(space);
    for (int j = 0; j < kJoints; ++j) {
      start[j] = c.global.front()(j);
      target[j] = goal.q(j);
    }
    ss.setStartAndGoalStates(start, target);
    const ob::PlannerStatus st = ss.solve(kBudget);
    bool ok = st == ob::PlannerStatus::EXACT_SOLUTION;
    if (ok) {
      const double left = kBudget - std::chrono::duration<double>(Clock::now() - t0).count();
      if (left > 0) ss.simplifySolution(left);
      benchmark::DoNotOptimize(ss.getSolutionPath().length());
    }
    const auto& validator = *ss.getSpaceInformation()->getMotionValidator();
    checks.motions += validator.getValidMotionCount() + validator.getInvalidMotionCount();
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    times.push_back(dt);
    solved += ok;
    in_budget += ok && dt <= kBudget;
    ++i;
  }
  report(state, times, solved, in_budget, checks);
}

// OMPL doing the same work as veer's side: its SimpleSetup built once per case outside the timed region (as veer's
// planner is), the same exact motion check (the world's is_motion_valid), RRTConnect, then as many shortcut
// attempts as veer's planner makes (PlannerOptions::shortcut_attempts) instead of simplifying for the budget, and
// as many empty attempts (by default shortcutPath gives up after as many fruitless attempts as the path has states).
class ExactMotions final : public ompl::base::MotionValidator {
 public:
  ExactMotions(const ompl::base::SpaceInformationPtr& si, const test::BoxWorld& world)
      : ompl::base::MotionValidator(si), world_(world) {}
  bool checkMotion(const ompl::base::State* a, const ompl::base::State* b) const override {
    const bool ok = world_.is_motion_valid(values(a), values(b));
    if (ok)
      ++valid_;
    else
      ++invalid_;
    return ok;
  }
  bool checkMotion(const ompl::base::State* a, const ompl::base::State* b,
                   std::pair<ompl::base::State*, double>& last_valid) const override {
    last_valid.second = 0.0;  // no partial motions: RRTConnect does not use them
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
    return checkMotion(a, b);
  }

 private:
  static Eigen::Map<const Eigen::VectorXd> values(const ompl::base::State* s) {
    return {s->as<ompl::base::RealVectorStateSpace::StateType>()->values, kJoints};
  }
  const test::BoxWorld& world_;
};

void BM_ReplanOmplSameWork(benchmark::State& state, int boxes) {
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::vector<Case> suite = make_suite(boxes, 50);
  const unsigned shortcuts = static_cast<unsigned>(PlannerOptions{}.shortcut_attempts);
  CheckCount checks;
  std::vector<std::unique_ptr<og::SimpleSetup>> setups;
  for (const Case& c : suite) {
    auto space = std::make_shared<ob::RealVectorStateSpace>(kJoints);
    ob::RealVectorBounds rb(kJoints);
    rb.setLow(-2.5);
    rb.setHigh(2.5);
    space->setBounds(rb);
    auto ss = std::make_unique<og::SimpleSetup>(space);
    const test::BoxWorld* world = &c.world;
    ss->setStateValidityChecker([world, &checks](const ob::State* s) {
      ++checks.states;
      return world->is_valid(
          Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, kJoints));
    });
    ss->getSpaceInformation()->setMotionValidator(std::make_shared<ExactMotions>(ss->getSpaceInformation(), c.world));
    ss->setPlanner(std::make_shared<og::RRTConnect>(ss->getSpaceInformation()));
    ss->setup();
    setups.push_back(std::move(ss));
  }
  std::vector<double> times;
  std::size_t solved = 0, in_budget = 0, i = 0;
  for (auto _ : state) {
    const std::size_t k = i % suite.size();
    const Case& c = suite[k];
    og::SimpleSetup& ss = *setups[k];
    const auto t0 = Clock::now();
    const LocalGoal goal = local_goal(c);
    ss.clear();
    ob::ScopedState<> start(ss.getStateSpace()), target(ss.getStateSpace());
    for (int j = 0; j < kJoints; ++j) {
      start[j] = c.global.front()(j);
      target[j] = goal.q(j);
    }
    ss.setStartAndGoalStates(start, target);
    const auto& validator = *ss.getSpaceInformation()->getMotionValidator();
    const unsigned motions_before = validator.getValidMotionCount() + validator.getInvalidMotionCount();
    const ob::PlannerStatus st = ss.solve(kBudget);
    const bool ok = st == ob::PlannerStatus::EXACT_SOLUTION;
    if (ok) {
      og::PathGeometric& path = ss.getSolutionPath();
      ss.getPathSimplifier()->shortcutPath(path, shortcuts, shortcuts);
      benchmark::DoNotOptimize(path.length());
    }
    checks.motions += validator.getValidMotionCount() + validator.getInvalidMotionCount() - motions_before;
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    times.push_back(dt);
    solved += ok;
    in_budget += ok && dt <= kBudget;
    ++i;
  }
  report(state, times, solved, in_budget, checks);
}

}  // namespace

int main(int argc, char** argv) {
  // Registered by hand so that names follow "<table>/<case>/<impl>" without argument suffixes.
  benchmark::RegisterBenchmark("time_parameterization/waypoints=8/veer", BM_TimeParameterize, 8);
  benchmark::RegisterBenchmark("time_parameterization/waypoints=32/veer", BM_TimeParameterize, 32);
  benchmark::RegisterBenchmark("trajectory_state_at/waypoints=32/veer", BM_StateAt, 32);
  benchmark::RegisterBenchmark("trajectory_retime/waypoints=8/veer", BM_Retime, 8);
  for (const int boxes : {1, 3, 8}) {
    const std::string table = "local_replan/boxes7d=" + std::to_string(boxes);
    benchmark::RegisterBenchmark((table + "/veer").c_str(), BM_ReplanVeer, boxes, false)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((table + "/veer_built_per_call").c_str(), BM_ReplanVeer, boxes, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((table + "/ompl_same_work").c_str(), BM_ReplanOmplSameWork, boxes)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((table + "/ompl_simple_setup").c_str(), BM_ReplanOmplSimpleSetup, boxes)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
