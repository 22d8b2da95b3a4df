#pragma once
// The re-plan the way MoveIt does it, as the baseline of the re-plan benchmark: OMPL's SimpleSetup with
// RRT-Connect, a state validity checker that asks FCL for each padded link cylinder's distance to the obstacle
// hull, OMPL's discrete motion validator at its default resolution (1 % of the space's extent), and
// simplifySolution() in what is left of the budget.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::bench {

struct FclOmplResult {
  std::optional<std::vector<Eigen::VectorXd>> path;  ///< start .. goal when solved within the budget
  double seconds{0.0};                               ///< wall clock of the whole call
};

/// Plans from `start` to `goal` within `bounds`, every state at least `clearance_m` (FCL distance of the padded
/// cylinders) from every hull of `obstacles` grown by `margin_m`, within `budget_s` of wall clock.
[[nodiscard]] FclOmplResult fcl_ompl_replan(const robot::RobotModel& robot, const perception::ObstacleSet& obstacles,
                                            const planning::JointBounds& bounds, const Eigen::VectorXd& start,
                                            const Eigen::VectorXd& goal, double clearance_m, double margin_m,
                                            double budget_s);

}  // namespace veer::bench
