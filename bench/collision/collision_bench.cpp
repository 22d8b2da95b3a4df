// Benchmarks of the collision layer: the distance monitor per frame (veer against FCL), the octree
// queries (why the path checker uses FCL collide rather than distance), and adaptive against
// fixed-step path checking on a suite of random paths and obstacles with dense ground truth.
#include <benchmark/benchmark.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "support/dense_truth.hpp"
#include "support/fcl_convex.hpp"
#include "support/voxel_boxes.hpp"
#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/octree_checker.hpp"
#include "veer/collision/path_checker.hpp"
#include "veer/perception/concave_split.hpp"
#include "veer/perception/convex_hull.hpp"
#include "veer/perception/pipeline_params.hpp"
#include "veer/perception/voxel_hull.hpp"
#include "veer/perception/voxel_obstacles.hpp"
#include "veer/robot/baxter.hpp"

namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;
using namespace veer;

// ---------------------------------------------------------------------------------------------
// The distance monitor: Baxter's left arm (10 cylinders, 2 cm padding) against 3 hulls of about
// 200 vertices, 10 to 30 cm from the arm, while the arm moves by small steps (warm frames).

struct MonitorScene {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft, robot::BaxterCollision::kDetailed, 0.02);
  perception::ObstacleSet set;
  std::vector<std::vector<double>> frames;  // joint configurations, one per frame

  MonitorScene() {
    set.status = perception::FrameStatus::kOk;
    set.resolution_m = 0.02;
    std::mt19937 rng(42);
    std::normal_distribution<double> g(0.0, 1.0);
    const std::vector<double> q0 = {0.2, -0.3, 0.0, 0.8, 0.0, 0.6, 0.0};
    robot::LinkPoses poses(robot.chain);
    robot::forward_kinematics(robot.chain, q0, poses);
    const int at_shapes[3] = {2, 5, 9};  // upper arm, forearm, hand
    const double gaps[3] = {0.1, 0.2, 0.3};
    for (int k = 0; k < 3; ++k) {
      const auto& s = robot.collision.shapes[at_shapes[k]];
      const Vector3d p = (poses.X_WL[s.link] * s.X_LS).translation();
      const Vector3d centre = p + Vector3d(0.0, 0.0, 0.06 + 0.02 + gaps[k] + 0.15);
      std::vector<Vector3d> points;
      for (int i = 0; i < 200; ++i) points.push_back(centre + 0.15 * Vector3d(g(rng), g(rng), g(rng)).normalized());
      auto hull = perception::convex_hull(points);
      Eigen::AlignedBox3d box;
      for (const auto& v : hull.vertices()) box.extend(v);
      set.obstacles.push_back({std::move(hull), centre, box, 0, 0, 0});
    }
    // A slow joint-space motion: 2 mrad per frame and joint, back and forth.
    for (int f = 0; f < 256; ++f) {
      std::vector<double> q = q0;
      for (int j = 0; j < 7; ++j) q[j] += 0.1 * std::sin(0.05 * f + j);
      frames.push_back(q);
    }
  }
};

const MonitorScene& monitor_scene() {
  static const MonitorScene scene;
  return scene;
}

void BM_MonitorVeer(benchmark::State& state, bool warm) {
  const MonitorScene& scene = monitor_scene();
  collision::DistanceMonitor monitor(scene.robot.chain, scene.robot.collision);
  monitor.set_obstacles(scene.set);
  std::size_t f = 0;
  double narrow = 0.0, iterations = 0.0, frames = 0.0;
  for (auto _ : state) {
    if (!warm) monitor.reset_caches();
    const collision::MonitorResult& r = monitor.measure(scene.frames[f]);
    benchmark::DoNotOptimize(r.distance);
    narrow += r.narrow_phase;
    iterations += r.gjk_iterations;
    frames += 1.0;
    f = (f + 1) % scene.frames.size();
  }
  state.counters["pairs"] = 30;
  state.counters["gjk_pairs"] = narrow / frames;
  state.counters["gjk_iterations"] = iterations / frames;
  state.counters["hull_vertices"] = static_cast<double>(scene.set.obstacles[0].hull_W.vertex_count());
}

// FCL: forward kinematics as above, then fcl::distance of every (cylinder, hull) pair (libccd GJK),
// keeping the minimum: what a monitor without its own broad phase and warm start would do.
void BM_MonitorFcl(benchmark::State& state) {
  const MonitorScene& scene = monitor_scene();
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> links;
  for (const auto& s : scene.robot.collision.shapes) {
    const auto& c = std::get<geometry::Cylinder>(s.shape);
    links.push_back(std::make_shared<fcl::Cylinderd>(c.radius + s.padding, c.length + 2.0 * s.padding));
  }
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> hulls;
  for (const auto& o : scene.set.obstacles) hulls.push_back(test::to_fcl_convex(o.hull_W));
  robot::LinkPoses poses(scene.robot.chain);
  std::vector<Eigen::Isometry3d> X_WS(links.size());
  std::size_t f = 0;
  for (auto _ : state) {
    robot::forward_kinematics(scene.robot.chain, scene.frames[f], poses);
    robot::shape_poses(scene.robot.collision, poses, X_WS);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < links.size(); ++s) {
      for (const auto& h : hulls) {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        best = std::min(
            best, fcl::distance(links[s].get(), X_WS[s], h.get(), Eigen::Isometry3d::Identity(), request, result));
      }
    }
    benchmark::DoNotOptimize(best);
    f = (f + 1) % scene.frames.size();
  }
}

BENCHMARK_CAPTURE(BM_MonitorVeer, warm, true)->Name("monitor/baxter_vs_3_hulls_200/veer");
BENCHMARK_CAPTURE(BM_MonitorVeer, cold, false)->Name("monitor/baxter_vs_3_hulls_200_cold/veer");
BENCHMARK(BM_MonitorFcl)->Name("monitor/baxter_vs_3_hulls_200/fcl_libccd");

// ---------------------------------------------------------------------------------------------
// A suite of random paths and obstacles: Baxter's left arm, 2 or 3 waypoints (segments up to 0.6
// rad), 1 or 2 thin grid-aligned plates, rods or small blocks (1 cm voxels) across the swept region
// (placed where a link passes, offset by up to 12 cm), fixed seeds; the arm starts clear.
// Ground truth by dense sampling (no link point moves more than 0.5 mm between samples).

struct Case {
  std::vector<VectorXd> path;
  perception::ObstacleSet set;
  bool collides{false};
};

struct Suite {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  std::vector<Case> cases;
  double safe_step{0.0};        // largest fixed step (of a ladder) that misses no collision of the suite
  double guaranteed_step{0.0};  // fixed step whose worst link displacement is 1 cm on every segment
  int colliding{0};
};

constexpr double kVoxel = 0.01;

// The obstacle set of the voxel boxes and, into `shapes`, the boxes as shapes (for the ground truth).
perception::ObstacleSet box_set(const std::vector<test::VoxelBox>& boxes, std::vector<geometry::PlacedShape>& shapes) {
  for (const auto& b : boxes) shapes.push_back(b.shape(kVoxel));
  return test::make_obstacles(boxes, kVoxel);
}

// Dense ground truth: whether the arm touches one of `shapes` on `path` (no link point moves more than
// 0.5 mm between samples).
template <class AnySuite>
bool dense_collides(const AnySuite& suite, const robot::MotionBound& bound, const std::vector<VectorXd>& path,
                    const std::vector<geometry::PlacedShape>& shapes) {
  return test::dense_truth(suite.robot.chain, suite.robot.collision, bound, path, shapes, 0.0, 5e-4).collides;
}

collision::PathCheckOptions fixed(double step) {
  collision::PathCheckOptions o;
  o.method = collision::StepMethod::kFixedStep;
  o.fixed_step = step;
  o.record_profile = false;
  return o;
}

// A random configuration within the middle 60 % of each joint's range (7 draws of `unit`).
VectorXd random_configuration(const robot::KinematicChain& chain, std::uniform_real_distribution<double>& unit,
                              std::mt19937& rng) {
  VectorXd q(7);
  for (int j = 0; j < 7; ++j) {
    q[j] = chain.lower_limits()[j] + (0.2 + 0.6 * unit(rng)) * (chain.upper_limits()[j] - chain.lower_limits()[j]);
  }
  return q;
}

const Suite& suite() {
  static const Suite s = [] {
    Suite suite;
    const auto& chain = suite.robot.chain;
    const robot::MotionBound bound(chain, suite.robot.collision);
    for (unsigned seed = 1; seed <= 100; ++seed) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      auto random_q = [&] { return random_configuration(chain, unit, rng); };
      Case c;
      c.path = {random_q()};
      const int waypoints = 2 + static_cast<int>(unit(rng) * 2);
      for (int w = 1; w < waypoints; ++w) {
        VectorXd step = random_q() - c.path.back();
        step *= 0.6 / std::max(0.6, step.norm());
        c.path.push_back(c.path.back() + step);
      }
      std::vector<test::VoxelBox> boxes;
      const int count = 1 + static_cast<int>(unit(rng) * 2);
      robot::LinkPoses poses(chain);
      while (static_cast<int>(boxes.size()) < count) {
        // Across the path: near where a link shape passes at a random point, thin across the
        // direction that point moves in, offset by up to 12 cm so that some paths just miss.
        const int seg = static_cast<int>(unit(rng) * (c.path.size() - 1));
        const double f = 0.1 + 0.8 * unit(rng);
        const int shape_index = static_cast<int>(unit(rng) * 9.99);
        const auto& shape = suite.robot.collision.shapes[shape_index];
        auto centre_at = [&](double g) {
          const VectorXd q = c.path[seg] + g * (c.path[seg + 1] - c.path[seg]);
          robot::forward_kinematics(chain, std::span<const double>(q.data(), 7), poses);
          return Vector3d((poses.X_WL[shape.link] * shape.X_LS).translation());
        };
        const Vector3d p = centre_at(f) + Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5) * 0.24;
        int across = 0;
        (centre_at(f + 1e-3) - centre_at(f)).cwiseAbs().maxCoeff(&across);
        // A third each: 1 cm plates of 4 to 16 cm, 2 cm rods of 6 to 24 cm, blocks of 2 to 6 cm.
        const double kind = unit(rng);
        const int long_axis = (across + 1 + static_cast<int>(unit(rng) * 1.99)) % 3;
        Vector3d half;
        for (int k = 0; k < 3; ++k) {
          if (kind < 1.0 / 3.0) {
            half[k] = k == across ? 0.005 : 0.02 + 0.06 * unit(rng);
          } else if (kind < 2.0 / 3.0) {
            half[k] = k == long_axis ? 0.03 + 0.09 * unit(rng) : 0.01;
          } else {
            half[k] = 0.01 + 0.02 * unit(rng);
          }
        }
        const test::VoxelBox box = test::voxel_box(p - half, p + half, kVoxel);
        // The arm must start clear of every obstacle (it is where the arm is now).
        const std::vector<geometry::PlacedShape> one = {box.shape(kVoxel)};
        if (dense_collides(suite, bound, {c.path[0], c.path[0]}, one)) continue;
        boxes.push_back(box);
      }
      std::vector<geometry::PlacedShape> shapes;
      c.set = box_set(boxes, shapes);
      c.collides = dense_collides(suite, bound, c.path, shapes);
      suite.colliding += c.collides;
      suite.cases.push_back(std::move(c));
    }
    // The fixed step that is as safe as the adaptive checker on this suite: the largest of a
    // ladder that finds every collision.
    collision::PathChecker checker(chain, suite.robot.collision);
    // The fixed step that cannot jump over a 1 cm obstacle on any segment of the suite: no link point
    // moves more than 1 cm between samples (the uniform motion bound per radian of path).
    double per_rad = 0.0;
    for (const auto& c : suite.cases) {
      for (std::size_t k = 0; k + 1 < c.path.size(); ++k) {
        per_rad = std::max(per_rad, bound.bound(std::span<const double>(c.path[k].data(), 7),
                                                std::span<const double>(c.path[k + 1].data(), 7)) /
                                        (c.path[k + 1] - c.path[k]).norm());
      }
    }
    suite.guaranteed_step = 0.01 / per_rad;
    for (double step : {0.3, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.02, 0.01, 0.005, 0.002, 0.001}) {
      int missed = 0;
      for (const auto& c : suite.cases) {
        if (c.collides && checker.check(c.path, {}, c.set, fixed(step)).status != collision::PathStatus::kCollision) {
          ++missed;
        }
      }
      suite.safe_step = step;
      if (missed == 0) break;
    }
    return suite;
  }();
  return s;
}

enum class Step { kGiven, kSafeOnSuite, kGuaranteed };

// One path of a suite, as check_suite_paths() checks it.
struct SuitePath {
  const std::vector<VectorXd>& path;
  const perception::ObstacleSet& set;
  bool collides;  // dense ground truth
};

// The loop of every path-suite benchmark: each iteration checks the next of the suite's `paths` paths (`path_at(i)`
// gives path i; `colliding` of them collide), so the time is per path; sets the counters the suites share.
template <class PathAt>
void check_suite_paths(benchmark::State& state, const robot::RobotModel& robot,
                       const collision::PathCheckOptions& options, std::size_t paths, int colliding, PathAt path_at) {
  collision::PathChecker checker(robot.chain, robot.collision);
  double checks = 0.0, octree_checks = 0.0, checked = 0.0;
  int missed = 0, false_alarms = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    const SuitePath p = path_at(i);
    const collision::PathCheckResult& r = checker.check(p.path, {}, p.set, options);
    const bool hit = r.status == collision::PathStatus::kCollision;
    checks += r.checks;
    octree_checks += r.octree_checks;
    checked += 1.0;
    // Verdicts are counted over the first pass through the suite only.
    if (checked <= static_cast<double>(paths)) {
      missed += p.collides && !hit;
      false_alarms += !p.collides && hit;
    }
    i = (i + 1) % paths;
  }
  state.counters["checks_per_path"] = checks / checked;
  state.counters["octree_checks_per_path"] = octree_checks / checked;
  state.counters["missed"] = missed;
  state.counters["false_alarms"] = false_alarms;
  state.counters["colliding_paths"] = colliding;
  state.counters["paths"] = static_cast<double>(paths);
}

void BM_PathSuite(benchmark::State& state, collision::PathCheckOptions options, Step step) {
  const Suite& s = suite();
  if (step == Step::kSafeOnSuite) options.fixed_step = s.safe_step;
  if (step == Step::kGuaranteed) options.fixed_step = s.guaranteed_step;
  check_suite_paths(state, s.robot, options, s.cases.size(), s.colliding, [&](std::size_t i) {
    const Case& c = s.cases[i];
    return SuitePath{c.path, c.set, c.collides};
  });
  state.counters["step_rad"] = options.method == collision::StepMethod::kFixedStep ? options.fixed_step : 0.0;
}

collision::PathCheckOptions adaptive(bool octree) {
  collision::PathCheckOptions o;
  o.use_octree = octree;
  o.record_profile = false;
  return o;
}

// Each iteration checks the next path of the suite: the time is per path.
BENCHMARK_CAPTURE(BM_PathSuite, adaptive, adaptive(false), Step::kGiven)->Name("path_check/adaptive/veer");
BENCHMARK_CAPTURE(BM_PathSuite, adaptive_octree, adaptive(true), Step::kGiven)->Name("path_check/adaptive+octree/veer");
BENCHMARK_CAPTURE(BM_PathSuite, fixed_guaranteed, fixed(1.0), Step::kGuaranteed)
    ->Name("path_check/fixed_1cm_motion/veer");
BENCHMARK_CAPTURE(BM_PathSuite, fixed_safe, fixed(1.0), Step::kSafeOnSuite)
    ->Name("path_check/fixed_no_miss_on_suite/veer");
BENCHMARK_CAPTURE(BM_PathSuite, fixed_coarse, fixed(0.4), Step::kGiven)->Name("path_check/fixed_0.4rad/veer");

// The concave suite: the same arm and random paths, each passing through the corner of an L of two 2 cm rods
// (30 to 45 cm long, one cluster), 8 to 16 cm from both rods at the point where a link shape passes: the L's
// convex hull covers that point, the rods may or may not be touched (dense ground truth decides). `whole` is
// the L as one obstacle (its hull, as the pipeline gave it before), `parts` the same voxels split into convex
// parts by perception::ConcaveSplit at the pipeline's default gap.
struct ConcaveCase {
  std::vector<VectorXd> path;
  perception::ObstacleSet whole;
  perception::ObstacleSet parts;       // split at the pipeline's default gap
  perception::ObstacleSet fine_parts;  // split at a 4 cm gap
  bool collides{false};
};

struct ConcaveSuite {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  std::vector<ConcaveCase> cases;
  int colliding{0};
  double parts_per_case{0.0};
  double fine_parts_per_case{0.0};
};

// `keys` (one cluster) as obstacles of `out`: split into convex parts at `gap_m` when concave, whole otherwise.
void add_split(std::vector<perception::VoxelKey>& keys, double gap_m, perception::ObstacleSet& out) {
  perception::ConcaveSplit split(perception::InnerDeletion::kFast, perception::HullMethod::kExact);
  perception::SplitOptions options;
  options.max_gap_m = gap_m;
  std::vector<perception::ClusterPart> parts;
  out.resolution_m = kVoxel;
  out.status = perception::FrameStatus::kOk;
  if (!split.concave(perception::voxel_hull(keys, kVoxel), keys, keys, kVoxel, options)) {
    perception::add_voxel_obstacle(keys, out);
    return;
  }
  split.run(keys, kVoxel, options, parts);
  for (const auto& part : parts) {
    perception::add_voxel_obstacle(
        std::span<const perception::VoxelKey>(keys.data() + part.first_voxel, part.voxel_count), out);
  }
}

void add_box_keys(const test::VoxelBox& b, std::vector<perception::VoxelKey>& keys) {
  for (int x = b.lo.x(); x <= b.hi.x(); ++x)
    for (int y = b.lo.y(); y <= b.hi.y(); ++y)
      for (int z = b.lo.z(); z <= b.hi.z(); ++z)
        keys.push_back({static_cast<std::uint16_t>(x), static_cast<std::uint16_t>(y), static_cast<std::uint16_t>(z)});
}

const ConcaveSuite& concave_suite() {
  static const ConcaveSuite s = [] {
    ConcaveSuite suite;
    const auto& chain = suite.robot.chain;
    const robot::MotionBound bound(chain, suite.robot.collision);
    robot::LinkPoses poses(chain);
    for (unsigned seed = 1; suite.cases.size() < 60 && seed < 1000; ++seed) {
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      auto random_q = [&] { return random_configuration(chain, unit, rng); };
      ConcaveCase c;
      c.path = {random_q()};
      VectorXd step = random_q() - c.path.back();
      step *= 0.6 / std::max(0.6, step.norm());
      c.path.push_back(c.path.back() + step);
      const auto& shape = suite.robot.collision.shapes[static_cast<int>(unit(rng) * 9.99)];
      auto centre_at = [&](double g) {
        const VectorXd q = c.path[0] + g * (c.path[1] - c.path[0]);
        robot::forward_kinematics(chain, std::span<const double>(q.data(), 7), poses);
        return Vector3d((poses.X_WL[shape.link] * shape.X_LS).translation());
      };
      const double f = 0.3 + 0.4 * unit(rng);
      const Vector3d p = centre_at(f);
      int across = 0;
      (centre_at(f + 1e-3) - p).cwiseAbs().maxCoeff(&across);
      // The L lies across the motion: its legs along the other two axes, its corner beyond p on both.
      const int a = (across + 1) % 3, b = (across + 2) % 3;
      const double gap_a = 0.08 + 0.08 * unit(rng), gap_b = 0.08 + 0.08 * unit(rng);
      const double length = 0.30 + 0.15 * unit(rng);
      const double sa = unit(rng) < 0.5 ? 1.0 : -1.0, sb = unit(rng) < 0.5 ? 1.0 : -1.0;
      Vector3d corner = p;
      corner[a] += sa * gap_a;
      corner[b] += sb * gap_b;
      auto rod = [&](int along, double sign) {
        Vector3d end = corner;
        end[along] -= sign * length;
        return test::voxel_box(corner.cwiseMin(end) - Vector3d::Constant(0.01),
                               corner.cwiseMax(end) + Vector3d::Constant(0.01), kVoxel);
      };
      const std::vector<test::VoxelBox> rods = {rod(a, sa), rod(b, sb)};
      std::vector<geometry::PlacedShape> shapes;
      for (const auto& r : rods) shapes.push_back(r.shape(kVoxel));
      if (dense_collides(suite, bound, {c.path[0], c.path[0]}, shapes)) continue;  // the arm starts clear
      std::vector<perception::VoxelKey> keys;
      for (const auto& r : rods) add_box_keys(r, keys);
      std::sort(keys.begin(), keys.end());
      keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
      c.whole.resolution_m = kVoxel;
      c.whole.status = perception::FrameStatus::kOk;
      perception::add_voxel_obstacle(keys, c.whole);
      add_split(keys, perception::PipelineParams{}.max_hull_gap_m, c.parts);
      add_split(keys, 0.04, c.fine_parts);
      suite.parts_per_case += static_cast<double>(c.parts.obstacles.size());
      suite.fine_parts_per_case += static_cast<double>(c.fine_parts.obstacles.size());
      c.collides = dense_collides(suite, bound, c.path, shapes);
      suite.colliding += c.collides;
      suite.cases.push_back(std::move(c));
    }
    suite.parts_per_case /= static_cast<double>(suite.cases.size());
    suite.fine_parts_per_case /= static_cast<double>(suite.cases.size());
    return suite;
  }();
  return s;
}

enum class Hulls { kWhole, kParts, kFineParts };

void BM_ConcaveSuite(benchmark::State& state, collision::PathCheckOptions options, Hulls hulls) {
  const ConcaveSuite& s = concave_suite();
  check_suite_paths(state, s.robot, options, s.cases.size(), s.colliding, [&](std::size_t i) {
    const ConcaveCase& c = s.cases[i];
    return SuitePath{c.path, hulls == Hulls::kWhole ? c.whole : (hulls == Hulls::kParts ? c.parts : c.fine_parts),
                     c.collides};
  });
  state.counters["hulls_per_path"] =
      hulls == Hulls::kWhole ? 1.0 : (hulls == Hulls::kParts ? s.parts_per_case : s.fine_parts_per_case);
}

// ---------------------------------------------------------------------------------------------
// One configuration of the arm against a voxel blob (2 cm voxels, about 800 voxels) 5 cm away: the
// hull clearance by GJK (what sets the steps), FCL collide against the octree (what confirms a
// contact), FCL distance against the octree (the alternative to collide).

struct OctreeScene {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft, robot::BaxterCollision::kDetailed, 0.02);
  perception::ObstacleSet set;
  std::vector<Eigen::Isometry3d> X_WS;
  robot::LinkPoses poses{robot.chain};

  OctreeScene() {
    const std::vector<double> q = {0.2, -0.3, 0.0, 0.8, 0.0, 0.6, 0.0};
    robot::forward_kinematics(robot.chain, q, poses);
    X_WS.resize(robot.collision.shapes.size());
    robot::shape_poses(robot.collision, poses, X_WS);
    const Vector3d p = X_WS[5].translation() + Vector3d(0.0, 0.0, 0.06 + 0.02 + 0.05 + 0.12);
    set.status = perception::FrameStatus::kOk;
    set.resolution_m = 0.02;
    std::vector<perception::VoxelKey> keys;
    const int r = 6;
    for (int x = -r; x <= r; ++x)
      for (int y = -r; y <= r; ++y)
        for (int z = -r; z <= r; ++z) {
          if (x * x + y * y + z * z > r * r) continue;
          perception::VoxelKey k;
          if (!perception::voxel_key(Eigen::Vector3f(p.cast<float>() + 0.02f * Eigen::Vector3f(x, y, z)), 50.0, k)) {
            continue;
          }
          keys.push_back(k);
        }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    perception::add_voxel_obstacle(keys, set);
  }
};

const OctreeScene& octree_scene() {
  static const OctreeScene scene;
  return scene;
}

void BM_OctreeHullGjk(benchmark::State& state) {
  const OctreeScene& s = octree_scene();
  collision::DistanceMonitor monitor(s.robot.chain, s.robot.collision);
  monitor.set_obstacles(s.set);
  collision::MeasureRequest request;
  request.per_link = true;
  for (auto _ : state) benchmark::DoNotOptimize(monitor.measure(s.poses, request).distance);
  state.counters["voxels"] = static_cast<double>(s.set.voxels.size());
}

void BM_OctreeCollide(benchmark::State& state, double inflation) {
  const OctreeScene& s = octree_scene();
  collision::OctreeChecker checker(s.robot.collision);
  checker.set_octree(s.set.octree());
  double calls = 0.0, n = 0.0;
  for (auto _ : state) {
    const collision::OctreeHit hit = checker.collide(s.X_WS, inflation);
    benchmark::DoNotOptimize(hit.hit);
    calls += hit.fcl_calls;
    n += 1.0;
  }
  state.counters["fcl_calls"] = calls / n;
}

void BM_OctreeDistance(benchmark::State& state) {
  const OctreeScene& s = octree_scene();
  collision::OctreeChecker checker(s.robot.collision);
  checker.set_octree(s.set.octree());
  for (auto _ : state) {
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(s.X_WS.size()); ++k) best = std::min(best, checker.distance(k, s.X_WS[k]));
    benchmark::DoNotOptimize(best);
  }
}

BENCHMARK(BM_OctreeHullGjk)->Name("octree_query/arm_vs_blob_5cm/veer");
BENCHMARK_CAPTURE(BM_OctreeCollide, free, 0.0)->Name("octree_query/arm_vs_blob_5cm/fcl_collide");
BENCHMARK_CAPTURE(BM_OctreeCollide, grown, 0.06)->Name("octree_query/arm_vs_blob_5cm/fcl_collide_grown_6cm");
BENCHMARK(BM_OctreeDistance)->Name("octree_query/arm_vs_blob_5cm/fcl_distance");

}  // namespace

BENCHMARK_CAPTURE(BM_ConcaveSuite, whole, adaptive(false), Hulls::kWhole)->Name("path_check_concave/whole_hull/veer");
BENCHMARK_CAPTURE(BM_ConcaveSuite, whole_octree, adaptive(true), Hulls::kWhole)
    ->Name("path_check_concave/whole_hull+octree/veer");
BENCHMARK_CAPTURE(BM_ConcaveSuite, parts, adaptive(false), Hulls::kParts)
    ->Name("path_check_concave/convex_parts_default_gap/veer");
BENCHMARK_CAPTURE(BM_ConcaveSuite, fine_parts, adaptive(false), Hulls::kFineParts)
    ->Name("path_check_concave/convex_parts_4cm_gap/veer");
BENCHMARK_CAPTURE(BM_ConcaveSuite, fine_parts_octree, adaptive(true), Hulls::kFineParts)
    ->Name("path_check_concave/convex_parts_4cm_gap+octree/veer");

BENCHMARK_MAIN();
