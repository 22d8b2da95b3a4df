// The avoidance controller on Baxter's left arm: local goal + re-plan + splice on a suite of blocking obstacles,
// and whole controller steps without and with perception. See bench/avoidance/README.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "fcl_ompl_replan.hpp"
#include "support/dense_truth.hpp"
#include "veer/avoidance/controller.hpp"
#include "veer/collision/distance_monitor.hpp"
#include "veer/io/scenario_file.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/perception/voxel_key.hpp"
#include "veer/perception/voxel_obstacles.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/robot/motion_bound.hpp"
#include "veer/sim/default_scenario.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/empty_cell.hpp"

namespace {

using Eigen::Vector3d;
using Eigen::VectorXd;
using veer::avoidance::Action;
using veer::avoidance::Controller;
using veer::avoidance::ControllerConfig;
using veer::avoidance::ControllerInput;
using veer::avoidance::Decision;
using veer::perception::ObstacleSet;
using veer::planning::JointPath;

constexpr double kResolution = 0.01;

// An obstacle set of one cube of whole voxels centred near c_W, as the pipeline would give it.
ObstacleSet cube_set(const Vector3d& c_W, double size) {
  ObstacleSet set;
  set.status = veer::perception::FrameStatus::kOk;
  set.resolution_m = kResolution;
  const int n = static_cast<int>(std::round(size / kResolution));
  std::vector<veer::perception::VoxelKey> keys;
  const Vector3d lo = c_W - Vector3d::Constant(size / 2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vector3d p = lo + kResolution * Vector3d(i + 0.5, j + 0.5, k + 0.5);
        veer::perception::VoxelKey key;
        if (veer::perception::voxel_key(p.cast<float>(), 1.0 / kResolution, key)) keys.push_back(key);
      }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  veer::perception::add_voxel_obstacle(keys, set);
  return set;
}

// One case of the re-plan suite: a global path of the arm, where the arm is on it, and a cube on the path ahead.
struct BlockedCase {
  JointPath path;
  double s_arm{0.0};
  ObstacleSet obstacles;
  veer::geometry::PlacedShape truth;  // the cube itself, for the dense ground truth
};

// Random straight global paths (1.4-2.2 rad) through the arm's workspace, each blocked by an 8 cm cube at a random
// link (forearm to hand) 0.3-0.6 rad ahead of the arm, the arm at least 12 cm from it. Fixed seed.
std::vector<BlockedCase> blocked_suite(const veer::robot::RobotModel& robot, int count) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto& chain = robot.chain;
  const auto random_q = [&] {
    VectorXd q(7);
    for (int j = 0; j < 7; ++j) {
      const double lo = chain.lower_limits()[j];
      const double hi = chain.upper_limits()[j];
      q[j] = lo + (0.15 + 0.7 * unit(rng)) * (hi - lo);  // away from the limits
    }
    return q;
  };
  veer::robot::LinkPoses poses(chain);
  veer::collision::DistanceMonitor monitor(chain, robot.collision);
  std::vector<BlockedCase> suite;
  while (static_cast<int>(suite.size()) < count) {
    const VectorXd a = random_q();
    VectorXd b = random_q();
    const double length = 1.4 + 0.8 * unit(rng);
    b = a + length * (b - a).normalized();
    if (!chain.within_limits(std::span<const double>(b.data(), 7))) continue;
    JointPath path({a, b});
    const double s_arm = 0.1 * length;
    const double s_cube = s_arm + 0.3 + 0.3 * unit(rng);
    const VectorXd q = path.at(s_cube);
    veer::robot::forward_kinematics(chain, std::span<const double>(q.data(), 7), poses);
    const int shape = static_cast<int>(robot.collision.shapes.size()) - 1 -
                      static_cast<int>(unit(rng) * 4.0);  // one of the last four shapes (forearm to hand)
    const auto& s = robot.collision.shapes[static_cast<std::size_t>(shape)];
    const Vector3d c = (poses.X_WL[s.link] * s.X_LS).translation();
    if (c.z() < -0.2) continue;  // below the table a workcell would have
    ObstacleSet cube = cube_set(c, 0.08);
    // The arm starts clear of the safe distance (otherwise it is a protective stop, not a re-plan).
    monitor.set_obstacles(cube);
    const VectorXd q_arm = path.at(s_arm);
    if (monitor.measure(std::span<const double>(q_arm.data(), 7)).distance < 0.12) continue;
    veer::geometry::PlacedShape box{veer::geometry::Box::from_size(cube.obstacles[0].aabb_W.sizes())};
    box.X_WS.translation() = cube.obstacles[0].aabb_W.center();
    suite.push_back({std::move(path), s_arm, std::move(cube), box});
  }
  return suite;
}

// One step with the arm at rest at arc length s; t_s is the robot state's time (a frame stamped later would stop).
Decision step(Controller& c, const JointPath& path, double s, const ObstacleSet& set, bool new_frame,
              double t_s = 0.0) {
  const VectorXd q = path.at(s);
  const VectorXd qdot = VectorXd::Zero(7);
  ControllerInput in;
  in.t_s = t_s;
  in.q = std::span<const double>(q.data(), 7);
  in.qdot = std::span<const double>(qdot.data(), 7);
  in.path = &path;
  in.path_s = s;
  in.obstacles = &set;
  in.new_frame = new_frame;
  return c.step(in);
}

const veer::robot::RobotModel& baxter() {
  static const veer::robot::RobotModel robot = veer::robot::baxter_arm(veer::robot::BaxterArm::kLeft);
  return robot;
}

ControllerConfig replan_config() {
  ControllerConfig config;
  config.deadline_s = 0.0;
  config.check_distance_m = 2.0;  // always check the path ahead: this measures the re-plan, not the trigger
  // Nor speed and separation monitoring: the suite's cubes are within its protective distance of an arm that
  // cannot stop at once, so it would stop or slow the arm before the path is checked.
  config.ssm = false;
  return config;
}

const std::vector<BlockedCase>& suite() {
  static const std::vector<BlockedCase> cases = blocked_suite(baxter(), 60);
  return cases;
}

// Dense ground truth of a joint path against the cube (no link point moves more than 1 mm between samples):
// its smallest clearance, m.
double true_clearance(const std::vector<VectorXd>& waypoints, const veer::geometry::PlacedShape& cube) {
  static const veer::robot::MotionBound bound(baxter().chain, baxter().collision);
  return veer::test::dense_truth(baxter().chain, baxter().collision, bound, waypoints, std::span(&cube, 1), 0.0, 1e-3,
                                 false)
      .min_clearance;
}

// Counters shared by both sides: how many re-plans succeeded, within the budget, and how many of the paths
// they produced come closer to the cube than required (dense ground truth) or touch it.
struct ReplanTally {
  std::vector<double> ms;
  std::vector<double> local_goal_ms;       // veer's side: finding the local goal, which fcl_ompl is given
  std::vector<double> first_solution_ms;   // where a side reports it: up to its planner's first solution
  std::vector<double> post_processing_ms;  // and shortcutting that solution
  long attempts{0};
  long solved{0};
  long within_budget{0};
  long too_close{0};
  long touching{0};
  void report(benchmark::State& state) {
    std::sort(ms.begin(), ms.end());
    const auto n = static_cast<double>(attempts);
    state.counters["replans"] = n;
    state.counters["success_pct"] = n > 0 ? 100.0 * static_cast<double>(solved) / n : 0.0;
    state.counters["within_budget_pct"] = n > 0 ? 100.0 * static_cast<double>(within_budget) / n : 0.0;
    state.counters["replan_median_ms"] = ms.empty() ? 0.0 : ms[ms.size() / 2];
    state.counters["replan_p95_ms"] = ms.empty() ? 0.0 : ms[static_cast<std::size_t>(0.95 * (ms.size() - 1))];
    for (auto* part : {&local_goal_ms, &first_solution_ms, &post_processing_ms}) std::sort(part->begin(), part->end());
    if (!local_goal_ms.empty()) {
      state.counters["local_goal_median_ms"] = local_goal_ms[local_goal_ms.size() / 2];
      state.counters["local_goal_p95_ms"] = local_goal_ms[static_cast<std::size_t>(0.95 * (local_goal_ms.size() - 1))];
    }
    if (!first_solution_ms.empty()) {
      state.counters["first_solution_median_ms"] = first_solution_ms[first_solution_ms.size() / 2];
      state.counters["first_solution_p95_ms"] =
          first_solution_ms[static_cast<std::size_t>(0.95 * (first_solution_ms.size() - 1))];
    }
    if (!post_processing_ms.empty()) {
      state.counters["post_processing_median_ms"] = post_processing_ms[post_processing_ms.size() / 2];
      state.counters["post_processing_p95_ms"] =
          post_processing_ms[static_cast<std::size_t>(0.95 * (post_processing_ms.size() - 1))];
    }
    state.counters["paths_too_close"] = static_cast<double>(too_close);
    state.counters["paths_touching"] = static_cast<double>(touching);
  }
};

// veer's problem for each case (nullopt where it predicts no collision or finds no clear local goal), and its
// local path's dense-ground-truth clearance; computed once.
struct VeerOutcome {
  std::optional<veer::avoidance::ReplanProblem> problem;
  double local_path_clearance{0.0};
};
const std::vector<VeerOutcome>& veer_outcomes() {
  static const std::vector<VeerOutcome> outcomes = [] {
    std::vector<VeerOutcome> out;
    for (const BlockedCase& c : suite()) {
      Controller controller(baxter(), {}, replan_config());
      const Decision d = step(controller, c.path, c.s_arm, c.obstacles, true);
      VeerOutcome o;
      if (d.action == Action::kNewPath && d.replan) {
        const auto& w = d.path->waypoints();
        o.problem = *d.replan;
        // The local path: up to the local goal, where the rest of the global path is spliced on.
        const auto goal = std::find(w.begin(), w.end(), o.problem->local_goal);
        o.local_path_clearance = true_clearance(std::vector<VectorXd>(w.begin(), goal + (goal != w.end())), c.truth);
      }
      out.push_back(std::move(o));
    }
    return out;
  }();
  return outcomes;
}

// Local goal + re-plan + splice, case after case of the suite (the default budget).
void BM_Replan(benchmark::State& state) {
  const ControllerConfig config = replan_config();
  const auto& outcomes = veer_outcomes();
  ReplanTally tally;
  long predicted = 0;
  long blocked_goal = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    // A fresh controller per case: no warm caches or obstacle tracks from the previous case.
    state.PauseTiming();
    const std::size_t k = i++ % suite().size();
    const BlockedCase& c = suite()[k];
    Controller controller(baxter(), {}, config);
    state.ResumeTiming();
    const Decision d = step(controller, c.path, c.s_arm, c.obstacles, true);
    if (!d.predicted) continue;
    ++predicted;
    if (d.reason == veer::avoidance::Reason::kLocalGoalBlocked) ++blocked_goal;
    if (!d.replan_attempted) continue;
    ++tally.attempts;
    const double seconds = d.times.local_goal_s + d.times.replan_s;
    tally.ms.push_back(1e3 * d.times.replan_s);  // the re-plan proper, what fcl_ompl's call does
    tally.local_goal_ms.push_back(1e3 * d.times.local_goal_s);
    if (d.action != Action::kNewPath) continue;
    ++tally.solved;
    if (seconds <= config.plan_budget_s) ++tally.within_budget;
    const auto& o = outcomes[k];
    if (o.problem && o.local_path_clearance < o.problem->clearance_m + o.problem->obstacle_margin_m - 1e-3) {
      ++tally.too_close;
    }
    if (o.problem && o.local_path_clearance < 0.0) ++tally.touching;
  }
  tally.report(state);
  state.counters["cases"] = static_cast<double>(suite().size());
  state.counters["goal_blocked"] = static_cast<double>(blocked_goal);
  state.counters["no_collision_predicted"] = static_cast<double>(state.iterations() - predicted);
}

// The same re-plans (start, local goal, region, clearance as veer posed them) the way MoveIt does them:
// OMPL SimpleSetup + RRT-Connect, FCL distances for validity, OMPL's discrete motion validator.
void BM_ReplanFclOmpl(benchmark::State& state) {
  const ControllerConfig config = replan_config();
  const auto& outcomes = veer_outcomes();
  static std::vector<std::optional<double>> clearance(suite().size());  // dense truth of each solved path, once
  // FCL's shapes of each case, built once outside the timed loop.
  std::vector<veer::bench::FclScene> scenes;
  for (const BlockedCase& c : suite()) scenes.emplace_back(baxter(), c.obstacles);
  ReplanTally tally;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % suite().size();
    const auto& problem = outcomes[k].problem;
    if (!problem) continue;
    const veer::bench::FclOmplResult r = veer::bench::fcl_ompl_replan(
        baxter(), scenes[k], problem->region, problem->start, problem->local_goal, problem->clearance_m,
        problem->obstacle_margin_m, config.plan_budget_s, config.shortcut_attempts);
    ++tally.attempts;
    tally.ms.push_back(1e3 * r.seconds);
    tally.first_solution_ms.push_back(1e3 * r.first_solution_s);
    if (!r.path) continue;
    tally.post_processing_ms.push_back(1e3 * r.post_processing_s);
    ++tally.solved;
    if (r.seconds <= config.plan_budget_s) ++tally.within_budget;
    state.PauseTiming();
    if (!clearance[k]) clearance[k] = true_clearance(*r.path, suite()[k].truth);
    state.ResumeTiming();
    if (*clearance[k] < problem->clearance_m + problem->obstacle_margin_m - 1e-3) ++tally.too_close;
    if (*clearance[k] < 0.0) ++tally.touching;
  }
  tally.report(state);
}

// Steps without perception on a given obstacle set: clear (far obstacle), near with a free path ahead (the path
// check runs), and near in a loop of new frames (warm caches, as at camera rate).
void BM_StepClear(benchmark::State& state) {
  const veer::robot::RobotModel robot = veer::robot::baxter_arm(veer::robot::BaxterArm::kLeft);
  const JointPath path({VectorXd::Zero(7), (VectorXd(7) << 0.8, -0.3, 0.0, 0.9, 0.0, 0.9, 0.0).finished()});
  const ObstacleSet set = cube_set(Vector3d(1.5, 1.2, 0.9), 0.2);
  ControllerConfig config;
  Controller c(robot, {}, config);
  double s = 0.0;
  Decision d;
  for (auto _ : state) {
    d = step(c, path, s, set, false);
    s = std::fmod(s + 1e-3, path.length());
    benchmark::DoNotOptimize(d.action);
  }
  state.counters["distance_m"] = d.closest ? d.closest->distance : -1.0;
  state.counters["path_checked"] = d.path_checked ? 1.0 : 0.0;
}

void BM_StepNearPathFree(benchmark::State& state) {
  const veer::robot::RobotModel robot = veer::robot::baxter_arm(veer::robot::BaxterArm::kLeft);
  const JointPath path({(VectorXd(7) << -0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0).finished(),
                        (VectorXd(7) << 0.6, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0).finished()});
  // A cube 20 cm below the hand's sweep: within the check distance, clear of the path.
  veer::robot::LinkPoses poses(robot.chain);
  const VectorXd q = path.at(0.6);
  veer::robot::forward_kinematics(robot.chain, std::span<const double>(q.data(), 7), poses);
  const auto& hand = robot.collision.shapes.back();
  const Vector3d c = (poses.X_WL[hand.link] * hand.X_LS).translation() - Vector3d(0.0, 0.0, 0.25);
  const ObstacleSet set = cube_set(c, 0.08);
  Controller controller(robot, {}, ControllerConfig{});
  double s = 0.4;
  Decision d;
  for (auto _ : state) {
    d = step(controller, path, s, set, false);
    s = 0.4 + std::fmod(s - 0.4 + 1e-3, 0.4);
    benchmark::DoNotOptimize(d.action);
  }
  state.counters["distance_m"] = d.closest ? d.closest->distance : -1.0;
  state.counters["path_checked"] = d.path_checked ? 1.0 : 0.0;
  state.counters["free"] = d.predicted ? 0.0 : 1.0;
}

// Depth image to decision on the default demo's workcell at time t with the arm at a fraction of its path:
// the pipeline (Kinect V2 frame, 2 cm voxels as in the demo, the empty cell learned as in the simulator) then the
// controller step.
void BM_StepWithPerception(benchmark::State& state, double t, double path_fraction) {
  const veer::sim::Scenario sc = veer::io::parse_scenario(veer::sim::default_scenario_yaml(),
                                                          std::string(veer::sim::default_scenario_source()), ".");
  const JointPath path(sc.waypoints);
  const double s = path_fraction * path.length();
  const VectorXd q = path.at(s);
  veer::robot::LinkPoses poses(sc.robot.chain);
  veer::robot::forward_kinematics(sc.robot.chain, std::span<const double>(q.data(), 7), poses);
  const std::vector<veer::geometry::PlacedShape> arm = veer::robot::placed_shapes(sc.robot.collision, poses);
  std::vector<veer::geometry::PlacedShape> world;
  sc.scene.shapes_at(t, world);
  std::vector<veer::geometry::PlacedShape> statics;
  sc.scene.static_shapes(statics);
  world.insert(world.end(), arm.begin(), arm.end());
  const auto camera = sc.camera.model();
  veer::sim::DepthCameraSim sim(camera, sc.camera.noise);
  veer::perception::DepthImage image;
  (void)sim.render(world, sc.camera.pose(), 1, image);
  veer::perception::ObstaclePipeline pipeline(sc.perception);
  pipeline.add_static_shapes(statics);
  veer::sim::learn_empty_cell(pipeline, statics, camera, sc.camera.pose());
  ObstacleSet set;
  ControllerConfig config;
  config.safe_distance_m = sc.safe_distance;
  Controller controller(sc.robot, statics, config);
  Decision d;
  double perception_ms = 0.0;
  for (auto _ : state) {
    pipeline.process(image, camera, sc.camera.pose(), arm, t, set);
    perception_ms = 1e3 * set.timings.total_s;
    d = step(controller, path, s, set, true, t);
    benchmark::DoNotOptimize(d.action);
  }
  state.counters["obstacles"] = static_cast<double>(set.obstacles.size());
  state.counters["perception_ms"] = perception_ms;
  state.counters["distance_m"] = d.closest ? d.closest->distance : -1.0;
  state.counters["path_checked"] = d.path_checked ? 1.0 : 0.0;
  state.counters["replanned"] = d.replan_attempted ? 1.0 : 0.0;
  state.counters["new_path"] = d.action == veer::avoidance::Action::kNewPath ? 1.0 : 0.0;
  state.counters["replan_ms"] = 1e3 * d.times.replan_s;
  state.SetLabel(veer::avoidance::to_string(d.reason));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("replan/baxter_blocked_suite/veer", BM_Replan)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(60);
  benchmark::RegisterBenchmark("replan/baxter_blocked_suite/fcl_ompl", BM_ReplanFclOmpl)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(60);
  benchmark::RegisterBenchmark("controller_step/clear/veer", BM_StepClear)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("controller_step/near_path_free/veer", BM_StepNearPathFree)
      ->Unit(benchmark::kMicrosecond);
  // The forearm still outside the workspace (t = 0.2 s), and reaching in ahead of the arm (t = 1.5 s: a re-plan).
  benchmark::RegisterBenchmark("controller_step/with_perception_clear/veer", BM_StepWithPerception, 0.2, 0.0)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("controller_step/with_perception_replan/veer", BM_StepWithPerception, 1.5, 0.2)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
