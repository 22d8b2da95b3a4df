#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "veer/geometry/shape.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::avoidance {

/// The global path from `start` to `goal` against the known static scene (tables, walls, fixtures; nothing
/// perceived): OMPL (`options.planner`, RRT-Connect by default) within the robot's joint limits, every state
/// keeping `clearance_m` (>= 0) from the static shapes (padded link shapes; curved shapes as their boxes, see
/// static_obstacle_set) and every edge proven by the adaptive DCD, then shortcut. Deterministic for a given seed
/// when the planner finishes within its budget. Throws veer::InputError when a static shape is invalid, a joint
/// has no finite limits or the options are invalid; a failure to plan is the result's status.
[[nodiscard]] planning::PlanResult plan_global_path(
    const robot::RobotModel& robot, std::span<const geometry::PlacedShape> static_scene, const Eigen::VectorXd& start,
    const Eigen::VectorXd& goal, double clearance_m,
    const planning::PlannerOptions& options = planning::global_planner_options(), std::uint32_t seed = 1);

}  // namespace veer::avoidance
