#pragma once

#include <string>

#include "veer/planning/time_parameterization.hpp"
#include "veer/sim/policy.hpp"
#include "veer/sim/report.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// The report's name of a processing delay: "none", "measured" or "fixed <s> s".
[[nodiscard]] std::string delay_name(const ProcessingDelay& delay);

/// A run's report before its first step: what runs (the scenario's name, description, file, robot, seed,
/// duration, rates, delay, safe distance and expectations; the policy's name, summary and whether it avoids; the
/// camera as rendered) and the planned time to goal of the undisturbed motion `planned` (NaN when it does not
/// reach the goal). Every outcome field is at its initial value.
[[nodiscard]] Report report_header(const Scenario& scenario, const PolicyInfo& policy, const ScenarioCamera& camera,
                                   const planning::TimeParameterization& planned);

}  // namespace veer::sim
