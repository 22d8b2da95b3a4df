#pragma once

#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// A scenario ready to run: when it asks for a planned global path (Scenario::plan), the path from its start to
/// its goal is planned against its static shapes (avoidance::plan_global_path with the request's planner, budget,
/// clearance and seed) and replaces the straight line, and the request is cleared; otherwise it is returned as it
/// is. Reading a file never plans; this step does, once, before the runs. Throws veer::InputError naming the
/// scenario's source and `plan` when the request is unusable or no path is found.
[[nodiscard]] Scenario prepare_scenario(Scenario scenario);

}  // namespace veer::sim
