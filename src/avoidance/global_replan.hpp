// The global re-plan of an escalation (stage 2): OMPL from the arm's configuration to the goal against a copy of
// what was perceived, in a worker thread, so that the controller's steps never wait for it (docs/avoidance.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>

#include "veer/avoidance/obstacle_checker.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/robot_description.hpp"

namespace veer::avoidance::detail {

/// What one global re-plan solves: every state keeps `clearance_m` from the perceived obstacles (each grown by
/// `obstacle_margin_m`) and `static_clearance_m` from the static scene, every edge proven by the DCD.
struct GlobalReplanRequest {
  Eigen::VectorXd start;  ///< rad
  Eigen::VectorXd goal;   ///< rad, the global goal
  double clearance_m{0.0};
  double obstacle_margin_m{0.0};
  double static_clearance_m{0.0};
  bool use_octree{true};
  int max_checks{20000};
  std::uint32_t seed{1};
};

/// One global re-plan running in its own thread on its own copies (obstacles, static scene, checker, planner): the
/// controller's workspaces are never touched. The planner is made here, on the caller's thread (OMPL's log level is
/// process-wide). Destroying an unfinished re-plan waits for it (its iteration budget bounds the wait).
class GlobalReplan {
 public:
  GlobalReplan(const robot::RobotDescriptionPtr& robot, const perception::ObstacleSet& static_scene,
               const perception::ObstacleSet& obstacles, const planning::JointBounds& bounds,
               const planning::PlannerOptions& options, GlobalReplanRequest request);
  ~GlobalReplan();
  GlobalReplan(const GlobalReplan&) = delete;
  GlobalReplan& operator=(const GlobalReplan&) = delete;

  /// The worker has finished (never blocks).
  [[nodiscard]] bool ready() const;
  /// The result, waiting for the worker if it has not finished. Once.
  [[nodiscard]] planning::PlanResult take();
  [[nodiscard]] const GlobalReplanRequest& request() const { return request_; }

 private:
  struct Work;
  GlobalReplanRequest request_;
  std::unique_ptr<Work> work_;
  std::future<planning::PlanResult> result_;
};

/// A copy of a frame's obstacles (hulls and voxels; the octree is built again on demand).
[[nodiscard]] perception::ObstacleSet copy_obstacles(const perception::ObstacleSet& set);

}  // namespace veer::avoidance::detail
