// veer's GJK/EPA against FCL 0.7's fcl::distance (both GJK solvers) on the forearm scene of
// tests/support/forearm_scene.hpp: same shapes, same poses, one query per benchmark iteration.
#include <benchmark/benchmark.h>

#include <fcl/fcl.h>
#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "support/fcl_convex.hpp"
#include "support/forearm_scene.hpp"

namespace veer::bench {
namespace {

using geometry::ConvexPolytope;
using geometry::DistanceCache;
using geometry::DistanceOptions;
using geometry::DistanceResult;
using test::Case;
using test::Certificate;
using test::certify;
using test::forearm_hull;
using test::kArm;
using test::poses;
using test::warm_sequence;

constexpr int kPoseCount = 512;
constexpr std::array<int, 4> kHullSizes = {32, 128, 512, 2048};

struct Scene {
  ConvexPolytope hull;
  std::shared_ptr<fcl::Convexd> fcl_hull;
  std::map<Case, std::vector<Eigen::Isometry3d>> poses;
  std::vector<Eigen::Isometry3d> sequence;
};

const Scene& scene(int n) {
  static std::map<int, Scene> scenes;
  auto it = scenes.find(n);
  if (it != scenes.end()) return it->second;
  Scene s{forearm_hull(n, 1000 + n), nullptr, {}, {}};
  s.fcl_hull = test::to_fcl_convex(s.hull);
  s.poses[Case::kSeparated] = poses(s.hull, Case::kSeparated, kPoseCount, 1);
  s.poses[Case::kNearTouching] = poses(s.hull, Case::kNearTouching, kPoseCount, 2);
  s.poses[Case::kPenetrating] = poses(s.hull, Case::kPenetrating, kPoseCount, 3);
  s.sequence = warm_sequence(s.hull, 500, 4);
  return scenes.emplace(n, std::move(s)).first->second;
}

const fcl::Cylinderd& fcl_arm() {
  static const fcl::Cylinderd arm(kArm.radius, kArm.length);
  return arm;
}

// FCL's settings: its defaults (distance_tolerance 1e-6, nearest points on). For penetrating poses
// fcl::distance with enable_signed_distance runs fcl::collide with one contact and negates its
// depth; its GST_INDEP path asserts on some of these poses (distance-inl.h:177, no contact found),
// so the benchmark calls fcl::collide (contact on, one contact) directly, which is the same work.
double fcl_distance(const Scene& s, const Eigen::Isometry3d& X_WC, fcl::GJKSolverType solver, bool penetrating) {
  if (penetrating) {
    fcl::CollisionRequestd request(1, true);
    request.gjk_solver_type = solver;
    fcl::CollisionResultd result;
    fcl::collide(&fcl_arm(), X_WC, s.fcl_hull.get(), Eigen::Isometry3d::Identity(), request, result);
    return result.numContacts() > 0 ? -result.getContact(0).penetration_depth : 0.0;
  }
  fcl::DistanceRequestd request(true, false);
  request.gjk_solver_type = solver;
  fcl::DistanceResultd result;
  fcl::distance(&fcl_arm(), X_WC, s.fcl_hull.get(), Eigen::Isometry3d::Identity(), request, result);
  return result.min_distance;
}

DistanceResult veer_distance(const Scene& s, const Eigen::Isometry3d& X_WC, DistanceCache& cache) {
  return geometry::distance(geometry::support_map(kArm), X_WC, geometry::support_map(s.hull),
                            Eigen::Isometry3d::Identity(), DistanceOptions{}, cache);
}

// Accuracy of each implementation on a pose set (computed once, outside the timed loop).
struct Accuracy {
  double gap = 0.0;         // widest certified interval of veer's answers (m)
  double iterations = 0.0;  // mean GJK (+ EPA) iterations of veer
  double diff_ccd = 0.0;    // largest |veer - fcl libccd| (m)
  double diff_indep = 0.0;  // largest |veer - fcl indep| (m)
  double err_ccd = 0.0;     // largest distance of fcl libccd's answer outside veer's certified interval (m)
  double err_indep = 0.0;
};

Accuracy accuracy(const Scene& s, Case c) {
  Accuracy a;
  const auto& set = s.poses.at(c);
  for (const auto& X : set) {
    DistanceCache cache;
    const DistanceResult r = veer_distance(s, X, cache);
    a.iterations += r.iterations + r.penetration_iterations;
    const bool pen = c == Case::kPenetrating;
    const double ccd = fcl_distance(s, X, fcl::GST_LIBCCD, pen);
    const double indep = fcl_distance(s, X, fcl::GST_INDEP, pen);
    a.diff_ccd = std::max(a.diff_ccd, std::abs(r.distance - ccd));
    a.diff_indep = std::max(a.diff_indep, std::abs(r.distance - indep));
    if (pen) {
      a.gap = std::max(a.gap, r.upper_bound - r.lower_bound);  // EPA's proven depth bracket
      continue;
    }
    const Certificate cert = certify(s.hull, X, r);
    a.gap = std::max(a.gap, cert.upper - cert.lower);
    auto outside = [&cert](double d) { return std::max({0.0, cert.lower - d, d - cert.upper}); };
    a.err_ccd = std::max(a.err_ccd, outside(ccd));
    a.err_indep = std::max(a.err_indep, outside(indep));
  }
  a.iterations /= static_cast<double>(set.size());
  return a;
}

void set_counters(benchmark::State& state, const Accuracy& a, Case c) {
  state.counters["iterations"] = a.iterations;
  state.counters[c == Case::kPenetrating ? "depth_bracket_m" : "certified_gap_m"] = a.gap;
  state.counters["libccd_diff_m"] = a.diff_ccd;
  state.counters["indep_diff_m"] = a.diff_indep;
  if (c != Case::kPenetrating) {
    state.counters["libccd_outside_m"] = a.err_ccd;
    state.counters["indep_outside_m"] = a.err_indep;
  }
}

void bm_veer(benchmark::State& state, int n, Case c) {
  const Scene& s = scene(n);
  const auto& set = s.poses.at(c);
  set_counters(state, accuracy(s, c), c);
  std::size_t k = 0;
  for (auto _ : state) {
    DistanceCache cache;  // cold: every query starts from nothing
    benchmark::DoNotOptimize(veer_distance(s, set[k], cache));
    k = (k + 1) % set.size();
  }
}

void bm_fcl(benchmark::State& state, int n, Case c, fcl::GJKSolverType solver) {
  const Scene& s = scene(n);
  const auto& set = s.poses.at(c);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fcl_distance(s, set[k], solver, c == Case::kPenetrating));
    k = (k + 1) % set.size();
  }
}

void bm_veer_warm(benchmark::State& state, int n) {
  const Scene& s = scene(n);
  double iterations = 0.0;
  double max_diff = 0.0;
  {
    DistanceCache warm;
    for (const auto& X : s.sequence) {
      DistanceCache cold;
      const DistanceResult r = veer_distance(s, X, warm);
      iterations += r.iterations;
      max_diff = std::max(max_diff, std::abs(r.distance - veer_distance(s, X, cold).distance));
    }
  }
  state.counters["iterations"] = iterations / static_cast<double>(s.sequence.size());
  state.counters["warm_cold_diff_m"] = max_diff;
  DistanceCache cache;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(veer_distance(s, s.sequence[k], cache));
    k = (k + 1) % s.sequence.size();
  }
}

void bm_fcl_sequence(benchmark::State& state, int n, fcl::GJKSolverType solver) {
  const Scene& s = scene(n);
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fcl_distance(s, s.sequence[k], solver, false));
    k = (k + 1) % s.sequence.size();
  }
}

void register_all() {
  const std::array<std::pair<Case, const char*>, 3> cases = {{{Case::kSeparated, "gjk_separated"},
                                                              {Case::kNearTouching, "gjk_near_touching"},
                                                              {Case::kPenetrating, "gjk_penetrating"}}};
  for (const auto& [c, table] : cases) {
    for (int n : kHullSizes) {
      const std::string row = std::string(table) + "/n=" + std::to_string(n) + "/";
      benchmark::RegisterBenchmark((row + "veer").c_str(), bm_veer, n, c);
      benchmark::RegisterBenchmark((row + "fcl_libccd").c_str(), bm_fcl, n, c, fcl::GST_LIBCCD);
      benchmark::RegisterBenchmark((row + "fcl_indep").c_str(), bm_fcl, n, c, fcl::GST_INDEP);
    }
  }
  for (int n : kHullSizes) {
    const std::string row = "gjk_warm_sequence/n=" + std::to_string(n) + "/";
    benchmark::RegisterBenchmark((row + "veer").c_str(), bm_veer_warm, n);
    benchmark::RegisterBenchmark((row + "fcl_libccd").c_str(), bm_fcl_sequence, n, fcl::GST_LIBCCD);
    benchmark::RegisterBenchmark((row + "fcl_indep").c_str(), bm_fcl_sequence, n, fcl::GST_INDEP);
  }
}

}  // namespace
}  // namespace veer::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  veer::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
