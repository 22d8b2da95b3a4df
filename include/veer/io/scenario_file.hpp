#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "veer/sim/scenario.hpp"

namespace veer::io {

/// Reads a scenario file (YAML; format in data/scenarios/README.md). Relative URDF paths are resolved against
/// the file's directory. Throws veer::InputError with a one-line message naming the file and the field: unreadable
/// file, YAML syntax error (with line and column), unknown fields, missing required fields, wrong types, joint
/// vectors of the wrong length or outside the joint limits, non-finite or out-of-range numbers, invalid shapes,
/// motions or camera poses.
[[nodiscard]] sim::Scenario read_scenario_file(const std::filesystem::path& path);

/// As read_scenario_file, from YAML text; `where` names the source in messages (e.g. the file name) and
/// `base_dir` is where relative URDF paths start.
[[nodiscard]] sim::Scenario parse_scenario(std::string_view yaml, const std::string& where,
                                           const std::filesystem::path& base_dir);

}  // namespace veer::io
