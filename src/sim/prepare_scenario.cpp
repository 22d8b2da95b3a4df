#include "veer/sim/prepare_scenario.hpp"

#include <sstream>
#include <vector>

#include "veer/avoidance/global_path.hpp"
#include "veer/error.hpp"

namespace veer::sim {

Scenario prepare_scenario(Scenario s) {
  if (!s.plan) return s;
  const GlobalPlanRequest request = *s.plan;
  const std::string where = s.source + ": plan";
  std::vector<geometry::PlacedShape> statics;
  s.scene.static_shapes(statics);
  planning::PlanResult r;
  try {
    r = avoidance::plan_global_path(s.robot, statics, s.waypoints.front(), s.waypoints.back(), request.clearance_m,
                                    request.options, request.seed);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  if (r.status != planning::PlanStatus::kSolved || !r.path) {
    std::ostringstream budget;
    budget << request.options.time_budget_s;
    throw InputError(where + ": no global path from start to goal clear of the static shapes: " +
                     planning::to_string(r.status) + " within " + budget.str() + " s");
  }
  s.waypoints = r.path->waypoints();
  s.plan.reset();
  return s;
}

}  // namespace veer::sim
