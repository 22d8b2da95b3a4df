#include "veer/planning/local_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "planner_registry.hpp"
#include "veer/error.hpp"

namespace veer::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

// Seeds of one call's random streams: stream k of seed s. SplitMix64 (Steele et al., 2014)
// decorrelates neighbouring seeds and streams; OMPL wants a non-zero 32-bit seed.
std::uint32_t stream_seed(std::uint32_t seed, std::uint64_t stream) {
  std::uint64_t z = (static_cast<std::uint64_t>(seed) << 32 | stream) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  const auto out = static_cast<std::uint32_t>(z);
  return out == 0 ? 1u : out;
}

// What one plan() call lends to the OMPL callbacks.
struct CallContext {
  const StateChecker* states{nullptr};
  const MotionChecker* motions{nullptr};
  std::uint32_t seed{1};
  std::uint64_t next_stream{1};
  // Atomic because PRM checks for solutions in a second thread.
  std::atomic<std::size_t> state_checks{0};
  std::atomic<std::size_t> motion_checks{0};
  std::atomic<std::size_t> samples{0};
};

Eigen::Map<const Eigen::VectorXd> as_vector(const ob::State* state, int n) {
  return {state->as<ob::RealVectorStateSpace::StateType>()->values, n};
}

class ForwardingValidityChecker final : public ob::StateValidityChecker {
 public:
  ForwardingValidityChecker(ob::SpaceInformation* si, int n, CallContext* call)
      : ob::StateValidityChecker(si), n_(n), call_(call) {}
  bool isValid(const ob::State* state) const override {
    ++call_->state_checks;
    return call_->states->is_valid(as_vector(state, n_));
  }
  double clearance(const ob::State* state) const override { return call_->states->clearance(as_vector(state, n_)); }

 private:
  int n_;
  CallContext* call_;
};

// The planners' edge check: forwards to the caller's MotionChecker (the collision layer's
// tunnelling-free DCD), so every edge OMPL keeps is checked by it and nothing else.
class ForwardingMotionValidator final : public ob::MotionValidator {
 public:
  ForwardingMotionValidator(ob::SpaceInformation* si, int n, CallContext* call)
      : ob::MotionValidator(si), n_(n), call_(call) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    ++call_->motion_checks;
    const bool ok = call_->motions->is_motion_valid(as_vector(a, n_), as_vector(b, n_));
    ++(ok ? valid_ : invalid_);
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    ++call_->motion_checks;
    const double f = std::clamp(call_->motions->valid_fraction(as_vector(a, n_), as_vector(b, n_)), 0.0, 1.0);
    if (f >= 1.0) {
      ++valid_;
      return true;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(a, b, f, last_valid.first);
    last_valid.second = f;
    ++invalid_;
    return false;
  }

 private:
  int n_;
  CallContext* call_;
};

// Uniform sampling in the joint box from a generator seeded by the call, so that a call's
// samples do not depend on how many OMPL generators the process created before.
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, const JointBounds& bounds, std::uint32_t seed,
                std::atomic<std::size_t>* samples)
      : ob::StateSampler(space), bounds_(bounds), samples_(samples) {
    rng_.setLocalSeed(seed);
  }
  void reseed(std::uint32_t seed) { rng_.setLocalSeed(seed); }
  void sampleUniform(ob::State* state) override {
    ++*samples_;
    double* v = values(state);
    for (Eigen::Index j = 0; j < bounds_.lower.size(); ++j) v[j] = rng_.uniformReal(bounds_.lower(j), bounds_.upper(j));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    ++*samples_;
    double* v = values(state);
    const double* c = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (Eigen::Index j = 0; j < bounds_.lower.size(); ++j) {
      v[j] = rng_.uniformReal(std::max(bounds_.lower(j), c[j] - distance), std::min(bounds_.upper(j), c[j] + distance));
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    ++*samples_;
    double* v = values(state);
    const double* m = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (Eigen::Index j = 0; j < bounds_.lower.size(); ++j) {
      v[j] = std::clamp(rng_.gaussian(m[j], std_dev), bounds_.lower(j), bounds_.upper(j));
    }
  }

 private:
  static double* values(ob::State* state) { return state->as<ob::RealVectorStateSpace::StateType>()->values; }
  const JointBounds& bounds_;
  std::atomic<std::size_t>* samples_;
};

void check_bounds(const JointBounds& b) {
  if (b.lower.size() == 0) throw InputError("local planner: joint bounds are empty");
  if (b.lower.size() != b.upper.size()) {
    throw InputError("local planner: joint bounds: " + std::to_string(b.lower.size()) + " lower and " +
                     std::to_string(b.upper.size()) + " upper limits");
  }
  for (Eigen::Index j = 0; j < b.lower.size(); ++j) {
    if (!std::isfinite(b.lower(j)) || !std::isfinite(b.upper(j)) || !(b.lower(j) < b.upper(j))) {
      throw InputError("local planner: joint bounds of joint " + std::to_string(j) +
                       ": need finite lower < upper, got [" + std::to_string(b.lower(j)) + ", " +
                       std::to_string(b.upper(j)) + "]");
    }
  }
}

void check_options(const PlannerOptions& o) {
  if (!detail::planner_factories().contains(o.planner)) {
    std::string names;
    for (const auto& name : available_planners()) names += (names.empty() ? "" : ", ") + name;
    throw InputError("local planner: unknown planner '" + o.planner + "' (known: " + names + ")");
  }
  if (!std::isfinite(o.time_budget_s) || o.time_budget_s <= 0.0) {
    throw InputError("local planner: time_budget_s must be positive, got " + std::to_string(o.time_budget_s));
  }
  if (!std::isfinite(o.range) || o.range < 0.0) {
    throw InputError("local planner: range must be >= 0, got " + std::to_string(o.range));
  }
  if (!o.wall_clock_budget && o.max_iterations == 0) {
    throw InputError("local planner: max_iterations must be > 0 without a wall-clock budget (nothing else ends it)");
  }
  if (o.shortcut_attempts < 0) {
    throw InputError("local planner: shortcut_attempts must be >= 0, got " + std::to_string(o.shortcut_attempts));
  }
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Where arc length s falls on the path with cumulative lengths `cum`, as JointPath::position_at
// finds it: the segment whose end lies beyond s, or the end of the last segment of non-zero length.
PathPosition position_on(const std::vector<double>& cum, double s) {
  const int last = static_cast<int>(cum.size()) - 2;
  if (s >= cum.back()) {
    int k = last;
    while (k > 0 && cum[k + 1] - cum[k] == 0.0) --k;
    return cum.back() == 0.0 ? PathPosition{last, 1.0} : PathPosition{k, 1.0};
  }
  s = std::max(s, 0.0);
  const auto it = std::upper_bound(cum.begin() + 1, cum.end(), s);
  const int k = static_cast<int>(it - cum.begin()) - 1;
  return PathPosition{k, std::clamp((s - cum[k]) / (cum[k + 1] - cum[k]), 0.0, 1.0)};
}

// The configuration at `p` on waypoints `w`, as JointPath::at computes it, written into `q`.
void point_on(const std::vector<Eigen::VectorXd>& w, const PathPosition& p, Eigen::VectorXd& q) {
  if (p.t == 0.0) {
    q = w[p.segment];
  } else if (p.t == 1.0) {
    q = w[p.segment + 1];
  } else {
    q.noalias() = w[p.segment] + p.t * (w[p.segment + 1] - w[p.segment]);
  }
}

void cumulative_lengths(const std::vector<Eigen::VectorXd>& w, std::vector<double>& cum) {
  cum.resize(w.size());
  cum[0] = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) cum[i] = cum[i - 1] + (w[i] - w[i - 1]).norm();
}

// Random shortcutting (Geraerts and Overmars, "Creating high-quality paths for motion planning",
// IJRR 2007): first drop each interior waypoint whose neighbours see each other, then join two
// random points of the path by a straight motion wherever the motion checker accepts it. Every new
// edge is checked by the caller's motion checker, so the result is as safe as the planner's path;
// every accepted change shortens the path (triangle inequality). Ends keep their exact values.
// Bounded by the waypoints and `attempts`, and by `deadline` when there is one. The path's
// cumulative lengths are kept up to date in place rather than rebuilt per attempt.
void shortcut(std::vector<Eigen::VectorXd>& w, const MotionChecker& motions, CallContext& call, int attempts,
              std::optional<Clock::time_point> deadline) {
  const auto in_time = [&deadline] { return !deadline || Clock::now() < *deadline; };
  for (std::size_t i = 1; i + 1 < w.size() && in_time();) {
    ++call.motion_checks;
    if (motions.is_motion_valid(w[i - 1], w[i + 1])) {
      w.erase(w.begin() + static_cast<std::ptrdiff_t>(i));
    } else {
      ++i;
    }
  }
  std::mt19937_64 rng(stream_seed(call.seed, 0));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> cum;
  cumulative_lengths(w, cum);
  Eigen::VectorXd q_a(w.front().size());
  Eigen::VectorXd q_b(w.front().size());
  for (int k = 0; k < attempts && w.size() > 2 && in_time(); ++k) {
    double s_a = unit(rng) * cum.back();
    double s_b = unit(rng) * cum.back();
    if (s_a > s_b) std::swap(s_a, s_b);
    const PathPosition a = position_on(cum, s_a);
    const PathPosition b = position_on(cum, s_b);
    if (b.segment <= a.segment) continue;  // same segment: nothing to gain
    point_on(w, a, q_a);
    point_on(w, b, q_b);
    ++call.motion_checks;
    if (!motions.is_motion_valid(q_a, q_b)) continue;
    // Keep w[0 .. a.segment], then q_a (if inside a segment), q_b (likewise), w[b.segment + 1 ..].
    const auto first_kept_after = w.begin() + b.segment + 1;
    auto out = w.begin() + a.segment + 1;
    std::vector<Eigen::VectorXd> middle;
    if (a.t > 0.0) middle.push_back(q_a);
    if (b.t < 1.0) middle.push_back(q_b);
    out = w.erase(out, first_kept_after);
    w.insert(out, middle.begin(), middle.end());
    cumulative_lengths(w, cum);
  }
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInvalidStart:
      return "invalid start";
    case PlanStatus::kInvalidGoal:
      return "invalid goal";
  }
  return "unknown";
}

std::vector<std::string> available_planners() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : detail::planner_factories()) names.push_back(name);
  return names;
}

PlannerOptions global_planner_options() {
  PlannerOptions o;
  o.time_budget_s = 1.0;
  o.shortcut_attempts = 256;
  return o;
}

struct LocalPlanner::Impl {
  JointBounds bounds;
  PlannerOptions options;
  int n{0};
  CallContext call;
  std::shared_ptr<ob::RealVectorStateSpace> space;
  ob::SpaceInformationPtr si;
  // RRT-Connect (the default) is built once and restarted per call, with its sampler and problem;
  // the other planners are built per call (their clear() does not promise a fresh planner).
  std::shared_ptr<detail::ReusableRRTConnect> rrt_connect;
  std::shared_ptr<SeededSampler> rrt_connect_sampler;
  ob::ProblemDefinitionPtr rrt_connect_problem;

  Impl(JointBounds b, PlannerOptions o) : bounds(std::move(b)), options(std::move(o)) {
    check_bounds(bounds);
    check_options(options);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    n = static_cast<int>(bounds.lower.size());
    space = std::make_shared<ob::RealVectorStateSpace>(n);
    ob::RealVectorBounds rb(n);
    for (int j = 0; j < n; ++j) {
      rb.setLow(j, bounds.lower(j));
      rb.setHigh(j, bounds.upper(j));
    }
    space->setBounds(rb);
    space->setStateSamplerAllocator([this](const ob::StateSpace* s) -> ob::StateSamplerPtr {
      return std::make_shared<SeededSampler>(s, bounds, stream_seed(call.seed, call.next_stream++), &call.samples);
    });
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ForwardingValidityChecker>(si.get(), n, &call));
    si->setMotionValidator(std::make_shared<ForwardingMotionValidator>(si.get(), n, &call));
    si->setup();
    // KPIECE-type planners grid a projection. OMPL's default is a random linear map for more than
    // two joints (drawn from a generator we cannot seed) and, in 1.5.2, an identity map that trips
    // an Eigen assertion for two; project onto the first two joints instead. Registered after
    // setup(), which would replace it.
    std::vector<unsigned int> axes = n >= 2 ? std::vector<unsigned int>{0, 1} : std::vector<unsigned int>{0};
    auto projection = std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space, axes);
    space->registerDefaultProjection(projection);
    projection->setup();
    if (options.planner == "RRTConnect") {
      rrt_connect = std::make_shared<detail::ReusableRRTConnect>(si);
      if (options.range > 0.0) rrt_connect->setRange(options.range);
      rrt_connect_sampler = std::make_shared<SeededSampler>(space.get(), bounds, 1u, &call.samples);
      rrt_connect_problem = std::make_shared<ob::ProblemDefinition>(si);
      rrt_connect->setProblemDefinition(rrt_connect_problem);
      rrt_connect->setup();
    }
  }

  // The planner of one call from `start` to `goal`, its trees empty and its generators seeded by `seed`.
  ob::PlannerPtr planner_for(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, std::uint32_t seed,
                             ob::ProblemDefinitionPtr& pdef) {
    ob::ScopedState<ob::RealVectorStateSpace> s(space);
    ob::ScopedState<ob::RealVectorStateSpace> g(space);
    for (int j = 0; j < n; ++j) {
      s[j] = start(j);
      g[j] = goal(j);
    }
    if (rrt_connect) {
      pdef = rrt_connect_problem;
      pdef->setStartAndGoalStates(s, g);
      pdef->clearSolutionPaths();
      // Stream 1 is what the sampler allocator would hand a fresh planner's first sampler.
      rrt_connect_sampler->reseed(stream_seed(seed, call.next_stream++));
      rrt_connect->restart(stream_seed(seed, 1u << 20), rrt_connect_sampler);
      return rrt_connect;
    }
    ob::PlannerPtr planner = detail::planner_factories().at(options.planner)(si, stream_seed(seed, 1u << 20));
    if (options.range > 0.0 && planner->params().hasParam("range")) {
      planner->params().setParam("range", std::to_string(options.range));
    }
    pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    planner->setProblemDefinition(pdef);
    planner->setup();
    return planner;
  }

  [[nodiscard]] bool admissible(const Eigen::VectorXd& q) const {
    return q.size() == n && q.allFinite() && (q.array() >= bounds.lower.array()).all() &&
           (q.array() <= bounds.upper.array()).all();
  }

  PlanResult plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const StateChecker& states,
                  const MotionChecker& motions, std::uint32_t seed) {
    const Clock::time_point t_begin = Clock::now();
    // The clock only measures unless the wall-clock budget is on: then it also ends the call.
    std::optional<Clock::time_point> deadline;
    if (options.wall_clock_budget) {
      deadline =
          t_begin + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_budget_s));
    }
    call.states = &states;
    call.motions = &motions;
    call.seed = seed;
    call.next_stream = 1;
    call.state_checks = 0;
    call.motion_checks = 0;
    call.samples = 0;
    PlanResult result;
    const auto finish = [&](PlanStatus status) {
      result.status = status;
      result.state_checks = call.state_checks;
      result.motion_checks = call.motion_checks;
      result.samples = call.samples;
      result.total_time_s = seconds(Clock::now() - t_begin);
      return result;
    };

    const auto valid = [&](const Eigen::VectorXd& q) {
      if (!admissible(q)) return false;
      ++call.state_checks;
      return states.is_valid(q);
    };
    if (!valid(start)) return finish(PlanStatus::kInvalidStart);
    if (!valid(goal)) return finish(PlanStatus::kInvalidGoal);
    ++call.motion_checks;
    if (motions.is_motion_valid(start, goal)) {
      result.direct = true;
      result.waypoints_before_shortcut = 2;
      result.path.emplace(std::vector<Eigen::VectorXd>{start, goal});
      return finish(PlanStatus::kSolved);
    }

    // The call's planner: its trees start empty and its generators are seeded by this call.
    ob::ProblemDefinitionPtr pdef;
    ob::PlannerPtr planner = planner_for(start, goal, seed, pdef);
    // Free the planner's states on every exit: some OMPL 1.5 planners (LazyPRM) free them only in
    // clear(), not in their destructor.
    struct ClearOnExit {
      ob::Planner& planner;
      ~ClearOnExit() { planner.clear(); }
    } clear_on_exit{*planner};
    std::atomic<std::size_t> iterations{0};
    const std::size_t cap = options.max_iterations;
    // Stopping rule: the iteration cap or the wall-clock deadline (when there is one), whichever comes first.
    // Evaluated on the planner's thread at each poll (no timer thread), so the count is the planner's work.
    const ob::PlannerTerminationCondition ptc([&] {
      const std::size_t i = ++iterations;
      return (cap > 0 && i > cap) || (deadline && Clock::now() >= *deadline);
    });
    const Clock::time_point t_plan = Clock::now();
    const ob::PlannerStatus status = planner->solve(ptc);
    result.planning_time_s = seconds(Clock::now() - t_plan);
    result.iterations = iterations;
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
      return finish(PlanStatus::kTimeout);
    }

    const auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Eigen::VectorXd> w;
    w.reserve(solution.getStateCount() + 1);
    for (std::size_t i = 0; i < solution.getStateCount(); ++i) w.emplace_back(as_vector(solution.getState(i), n));
    // OMPL starts at a copy of the start and ends within the goal threshold (machine epsilon);
    // make the ends exact, re-checking the joining motion if a value had to change.
    w.front() = start;
    if (w.back() != goal) {
      ++call.motion_checks;
      if (!motions.is_motion_valid(w.back(), goal)) return finish(PlanStatus::kTimeout);
      w.push_back(goal);
    }
    result.waypoints_before_shortcut = static_cast<int>(w.size());
    const Clock::time_point t_short = Clock::now();
    shortcut(w, motions, call, options.shortcut_attempts, deadline);
    result.shortcut_time_s = seconds(Clock::now() - t_short);
    result.path.emplace(std::move(w));
    return finish(PlanStatus::kSolved);
  }
};

LocalPlanner::LocalPlanner(JointBounds bounds, PlannerOptions options)
    : impl_(std::make_unique<Impl>(std::move(bounds), std::move(options))) {}
LocalPlanner::~LocalPlanner() = default;
LocalPlanner::LocalPlanner(LocalPlanner&&) noexcept = default;
LocalPlanner& LocalPlanner::operator=(LocalPlanner&&) noexcept = default;

PlanResult LocalPlanner::plan(const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const StateChecker& states,
                              const MotionChecker& motions, std::uint32_t seed) {
  return impl_->plan(start, goal, states, motions, seed);
}

const JointBounds& LocalPlanner::bounds() const { return impl_->bounds; }
const PlannerOptions& LocalPlanner::options() const { return impl_->options; }

PlanResult plan_global(const JointBounds& bounds, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                       const StateChecker& states, const MotionChecker& motions, const PlannerOptions& options,
                       std::uint32_t seed) {
  LocalPlanner planner(bounds, options);
  return planner.plan(start, goal, states, motions, seed);
}

}  // namespace veer::planning
