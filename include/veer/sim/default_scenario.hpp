#pragma once

#include <string_view>

namespace veer::sim {

/// The built-in default demo: the text of data/scenarios/crossing.yaml (a human forearm crossing the path of
/// Baxter's left arm over a table), compiled into the library so that `veer simulate` runs it from any build or
/// install. Parse it with io::parse_scenario().
[[nodiscard]] std::string_view default_scenario_yaml();

/// The name the default scenario's text is reported under: "crossing.yaml (built in)".
[[nodiscard]] std::string_view default_scenario_source();

}  // namespace veer::sim
