#include "fcl_ompl_replan.hpp"

#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <memory>
#include <variant>

#include "support/fcl_convex.hpp"
#include "veer/robot/forward_kinematics.hpp"

namespace veer::bench {

struct FclScene::Shapes {
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> links;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> hulls;
};

FclScene::FclScene(const robot::RobotModel& robot, const perception::ObstacleSet& obstacles)
    : shapes(std::make_unique<Shapes>()) {
  for (const auto& s : robot.collision.shapes) {
    const auto& c = std::get<geometry::Cylinder>(s.shape);
    shapes->links.push_back(std::make_shared<fcl::Cylinderd>(c.radius + s.padding, c.length + 2.0 * s.padding));
  }
  for (const auto& o : obstacles.obstacles) shapes->hulls.push_back(test::to_fcl_convex(o.hull_W));
}
FclScene::~FclScene() = default;
FclScene::FclScene(FclScene&&) noexcept = default;

FclOmplResult fcl_ompl_replan(const robot::RobotModel& robot, const FclScene& scene,
                              const planning::JointBounds& bounds, const Eigen::VectorXd& start,
                              const Eigen::VectorXd& goal, double clearance_m, double margin_m, double budget_s,
                              int shortcut_attempts) {
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  using Clock = std::chrono::steady_clock;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto t0 = Clock::now();
  const int n = static_cast<int>(start.size());
  const auto& links = scene.shapes->links;
  const auto& hulls = scene.shapes->hulls;
  robot::LinkPoses poses(robot.chain);
  std::vector<Eigen::Isometry3d> X_WS(links.size());
  const double required = clearance_m + margin_m;
  const auto valid = [&](const double* values) {
    robot::forward_kinematics(robot.chain, std::span<const double>(values, static_cast<std::size_t>(n)), poses);
    robot::shape_poses(robot.collision, poses, X_WS);
    for (std::size_t s = 0; s < links.size(); ++s) {
      for (const auto& h : hulls) {
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        if (fcl::distance(links[s].get(), X_WS[s], h.get(), Eigen::Isometry3d::Identity(), request, result) <
            required) {
          return false;
        }
      }
    }
    return true;
  };

  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds rb(n);
  for (int j = 0; j < n; ++j) {
    rb.setLow(j, bounds.lower[j]);
    rb.setHigh(j, bounds.upper[j]);
  }
  space->setBounds(rb);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker(
      [&](const ob::State* s) { return valid(s->as<ob::RealVectorStateSpace::StateType>()->values); });
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ob::ScopedState<> from(space), to(space);
  for (int j = 0; j < n; ++j) {
    from[j] = start[j];
    to[j] = goal[j];
  }
  ss.setStartAndGoalStates(from, to);
  FclOmplResult out;
  const auto t_solve = Clock::now();
  const bool solved = ss.solve(budget_s) == ob::PlannerStatus::EXACT_SOLUTION;
  const auto t_post = Clock::now();
  out.first_solution_s = std::chrono::duration<double>(t_post - t_solve).count();
  if (solved) {
    og::PathGeometric& p = ss.getSolutionPath();
    // As many attempts as veer's shortcutting makes, and as many empty ones (OMPL's default gives up sooner).
    const auto attempts = static_cast<unsigned>(shortcut_attempts);
    ss.getPathSimplifier()->shortcutPath(p, attempts, attempts);
    out.post_processing_s = std::chrono::duration<double>(Clock::now() - t_post).count();
    std::vector<Eigen::VectorXd> w;
    for (std::size_t i = 0; i < p.getStateCount(); ++i) {
      w.emplace_back(
          Eigen::Map<const Eigen::VectorXd>(p.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values, n));
    }
    out.path = std::move(w);
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace veer::bench
