#pragma once
// The re-plan the way MoveIt does it, as the baseline of the re-plan benchmark: OMPL's SimpleSetup with
// RRT-Connect, a state validity checker that asks FCL for each padded link cylinder's distance to the obstacle
// hull, OMPL's discrete motion validator at its default resolution (1 % of the space's extent), then as many
// random shortcut attempts as veer's controller makes (shortcutPath). The FCL geometry is built once per scene,
// outside the timed call.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/local_planner.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::bench {

struct FclOmplResult {
  std::optional<std::vector<Eigen::VectorXd>> path;  ///< start .. goal when solved within the budget
  double seconds{0.0};                               ///< wall clock of the whole call
  double first_solution_s{0.0};                      ///< of which OMPL's solve() up to its first solution
  double post_processing_s{0.0};                     ///< of which shortcutting that solution
};

/// FCL's shapes of one scene: each padded link cylinder and each obstacle hull (fcl::Convex).
struct FclScene {
  FclScene(const robot::RobotModel& robot, const perception::ObstacleSet& obstacles);
  ~FclScene();
  FclScene(FclScene&&) noexcept;
  struct Shapes;
  std::unique_ptr<Shapes> shapes;
};

/// Plans from `start` to `goal` within `bounds`, every state at least `clearance_m` (FCL distance of the padded
/// cylinders) from every hull of `scene` grown by `margin_m`, within `budget_s` of wall clock for the first
/// solution, then `shortcut_attempts` shortcut attempts.
[[nodiscard]] FclOmplResult fcl_ompl_replan(const robot::RobotModel& robot, const FclScene& scene,
                                            const planning::JointBounds& bounds, const Eigen::VectorXd& start,
                                            const Eigen::VectorXd& goal, double clearance_m, double margin_m,
                                            double budget_s, int shortcut_attempts);

}  // namespace veer::bench
