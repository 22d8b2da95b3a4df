#pragma once

#include <string>

#include "veer/avoidance/controller_config.hpp"

namespace veer::io {

/// Reads a controller block (YAML text; empty text = all defaults; format in docs/avoidance.md) over
/// `defaults` (fields not given keep their value). Unknown fields, wrong types and out-of-range values throw
/// veer::InputError naming `where` and the field, e.g. "crossing.yaml: controller: stop_distance: must be >= 0".
[[nodiscard]] avoidance::ControllerConfig parse_controller_config(const std::string& yaml_text,
                                                                  const std::string& where,
                                                                  const avoidance::ControllerConfig& defaults = {});

}  // namespace veer::io
