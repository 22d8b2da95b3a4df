#include "veer/io/builtin_robot.hpp"

namespace veer::io {

std::optional<robot::RobotModel> builtin_robot(const std::string& name, robot::BaxterCollision collision,
                                               double padding) {
  for (const robot::BaxterArm arm : {robot::BaxterArm::kLeft, robot::BaxterArm::kRight}) {
    if (name == robot::baxter_arm_name(arm)) return robot::baxter_arm(arm, collision, padding);
  }
  return std::nullopt;
}

std::string builtin_robot_names() {
  return std::string(robot::baxter_arm_name(robot::BaxterArm::kLeft)) + ", " +
         robot::baxter_arm_name(robot::BaxterArm::kRight);
}

}  // namespace veer::io
