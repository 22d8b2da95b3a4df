#include "veer/avoidance/global_path.hpp"

#include <cmath>
#include <string>

#include "veer/avoidance/joint_bounds.hpp"
#include "veer/avoidance/obstacle_checker.hpp"
#include "veer/avoidance/static_obstacles.hpp"
#include "veer/error.hpp"

namespace veer::avoidance {

planning::PlanResult plan_global_path(const robot::RobotModel& robot,
                                      std::span<const geometry::PlacedShape> static_scene, const Eigen::VectorXd& start,
                                      const Eigen::VectorXd& goal, double clearance_m,
                                      const planning::PlannerOptions& options, std::uint32_t seed) {
  if (!(std::isfinite(clearance_m) && clearance_m >= 0.0)) {
    throw InputError("global path: clearance must be >= 0 m, got " + std::to_string(clearance_m));
  }
  const robot::KinematicChain& chain = robot.chain;
  const planning::JointBounds bounds = joint_bounds(chain, "global path");
  // Nothing is perceived yet: an empty, usable obstacle set, so that only the static scene constrains the path.
  perception::ObstacleSet nothing;
  nothing.status = perception::FrameStatus::kOk;
  ObstacleChecker checker(chain, robot.collision, static_obstacle_set(static_scene));
  CheckRequest request;
  request.obstacles = &nothing;
  request.static_clearance_m = clearance_m;
  const ObstacleQuery query = checker.query(request);
  return planning::plan_global(bounds, start, goal, query, query, options, seed);
}

}  // namespace veer::avoidance
