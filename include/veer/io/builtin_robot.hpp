#pragma once

#include <optional>
#include <string>

#include "veer/robot/baxter.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::io {

/// The built-in robot called `name` in files and on the command line ("baxter_left", "baxter_right"), with
/// `collision` and `padding` (m, >= 0) on every shape; nothing for an unknown name.
[[nodiscard]] std::optional<robot::RobotModel> builtin_robot(
    const std::string& name, robot::BaxterCollision collision = robot::BaxterCollision::kDetailed,
    double padding = 0.0);

/// The names builtin_robot() knows, for messages: "baxter_left, baxter_right".
[[nodiscard]] std::string builtin_robot_names();

}  // namespace veer::io
