#pragma once
// The OMPL planners a LocalPlanner can run, by their OMPL names: each built for a space information and, where
// OMPL lets it, seeded by the call (so that the same seed gives the same plan).

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>

namespace veer::planning::detail {

using PlannerFactory =
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&, std::uint32_t seed)>;

/// Every planner by name ("RRTConnect", "PRM", ...).
[[nodiscard]] const std::map<std::string, PlannerFactory>& planner_factories();

/// RRT-Connect kept across calls: building a planner (its generator, two nearest-neighbour trees,
/// its parameters) cost more than a whole local re-plan. restart() returns it to the state of a
/// fresh planner seeded with `seed` that draws from `sampler`, so a call repeats whatever ran before.
class ReusableRRTConnect final : public ompl::geometric::RRTConnect {
 public:
  explicit ReusableRRTConnect(const ompl::base::SpaceInformationPtr& si) : RRTConnect(si) {}
  void restart(std::uint32_t seed, ompl::base::StateSamplerPtr sampler) {
    clear();  // empty trees, no solution, the problem's start and goal read again
    distanceBetweenTrees_ = std::numeric_limits<double>::infinity();
    rng_.setLocalSeed(seed);
    sampler_ = std::move(sampler);
  }
};

}  // namespace veer::planning::detail
