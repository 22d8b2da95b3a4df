// veer check-path SCENE.yaml: predicts the first collision along a joint path (adaptive DCD).
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"
#include "shape_obstacles.hpp"
#include "veer/collision/path_checker.hpp"
#include "veer/error.hpp"
#include "veer/io/path_check_file.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/robot/forward_kinematics.hpp"

namespace veer::cli {
namespace {

// The scene's obstacle set: its cloud through the perception pipeline (the robot at the path's start removed),
// then each shape voxelised as perception would see it.
perception::ObstacleSet obstacles_of(const io::PathCheckScene& scene) {
  perception::ObstacleSet set;
  set.status = perception::FrameStatus::kOk;
  if (scene.cloud) {
    perception::ObstaclePipeline pipeline(scene.perception);
    robot::LinkPoses poses(scene.robot.chain);
    const Eigen::VectorXd& q0 = scene.path[scene.start.segment];
    (void)robot::forward_kinematics(scene.robot.chain, std::span<const double>(q0.data(), q0.size()), poses);
    const auto robot_W = robot::placed_shapes(scene.robot.collision, poses);
    const auto status = pipeline.process(scene.cloud->points, scene.cloud->X_WS, robot_W, 0.0, set);
    if (status != perception::FrameStatus::kOk && status != perception::FrameStatus::kHullFallback) {
      throw InputError(scene.source + ": obstacles.cloud: the perception pipeline could not use the cloud (" +
                       perception::frame_status_name(status) + ")");
    }
  }
  set.resolution_m = scene.perception.resolution_m;
  for (const auto& s : scene.shapes) add_shape_obstacle(s.shape, scene.source + ": " + s.field, set);
  set.invalidate_octree();
  return set;
}

}  // namespace

void register_check_path(CLI::App& app, Context& context) {
  auto* cmd = app.add_subcommand("check-path", "Predict the first collision along a joint path (adaptive DCD)");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("scene", *file, "Scene YAML: robot, path, obstacles (shapes or a cloud), check options")->required();
  cmd->add_flag("--json", *json, "Print one JSON object");
  cmd->callback([file, json, &context] {
    const io::PathCheckScene scene = io::read_path_check_file(*file);
    perception::ObstacleSet obstacles = obstacles_of(scene);
    // Build the octree before the check so that the check's time is the check's alone.
    const auto built = std::chrono::steady_clock::now();
    if (scene.options.use_octree && !obstacles.voxels.empty()) (void)obstacles.octree();
    const double octree_build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - built).count();
    collision::PathChecker checker(scene.robot.chain, scene.robot.collision);
    const collision::PathCheckResult& r = checker.check(scene.path, scene.start, obstacles, scene.options);
    const bool free = r.status == collision::PathStatus::kFree;
    context.exit_code = free ? kOk : kFailure;
    const std::string link = r.link >= 0 ? scene.robot.chain.link_names()[r.link] : std::string();
    if (*json) {
      nlohmann::json out;
      out["status"] = collision::to_string(r.status);
      out["method"] = scene.options.method == collision::StepMethod::kAdaptive ? "adaptive" : "fixed";
      if (!free) {
        out["collision"] = {{"waypoint", r.collision.segment},
                            {"segment", r.collision.segment},
                            {"t", r.collision.t},
                            {"s", r.collision_s},
                            {"link", link},
                            {"source", collision::to_string(r.source)}};
      }
      out["checks"] = r.checks;
      out["octree_checks"] = r.octree_checks;
      out["checked_s"] = r.checked_s;
      out["min_clearance_m"] = std::isfinite(r.min_clearance_m) ? nlohmann::json(r.min_clearance_m) : nlohmann::json();
      out["obstacles"] = obstacles.obstacles.size();
      out["voxels"] = obstacles.voxels.size();
      out["time_s"] = r.time_s;
      out["octree_build_s"] = octree_build_s;
      std::cout << out.dump() << '\n';
      return;
    }
    std::cout << "path: " << scene.path.size() << " waypoints, " << obstacles.obstacles.size() << " obstacles ("
              << obstacles.voxels.size() << " voxels)\n";
    if (free) {
      std::cout << "free: no collision on the remaining path\n";
    } else if (r.status == collision::PathStatus::kCollision) {
      std::cout << "collision: between waypoint " << r.collision.segment << " and " << r.collision.segment + 1
                << " at t = " << r.collision.t << " (" << r.collision_s << " rad along the path), link " << link << " ("
                << collision::to_string(r.source) << ")\n";
    } else {
      std::cout << collision::to_string(r.status) << ": treated as a collision at waypoint " << r.collision.segment
                << ", t = " << r.collision.t << '\n';
    }
    std::cout << "checks: " << r.checks << " (" << r.octree_checks << " with the octree), time " << r.time_s * 1e3
              << " ms\n";
  });
}

}  // namespace veer::cli
