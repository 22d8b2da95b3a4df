#pragma once
// The OMPL planners a LocalPlanner can run, by their OMPL names: each built for a space information and, where
// OMPL lets it, seeded by the call (so that the same seed gives the same plan).

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace veer::planning::detail {

using PlannerFactory =
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&, std::uint32_t seed)>;

/// Every planner by name ("RRTConnect", "PRM", ...).
[[nodiscard]] const std::map<std::string, PlannerFactory>& planner_factories();

}  // namespace veer::planning::detail
