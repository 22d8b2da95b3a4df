#include "veer/robot/robot_description.hpp"

#include <utility>

namespace veer::robot {
namespace {

// The model, after checking that its shapes fit its chain (so that the error names the caller, not the bound).
const RobotModel& validated(const RobotModel& model, const std::string& where) {
  model.collision.validate(model.chain, where);
  return model;
}

}  // namespace

RobotDescription::RobotDescription(RobotModel model, const std::string& where)
    : model_(std::move(model)), bound_(validated(model_, where).chain, model_.collision) {}

std::shared_ptr<const RobotDescription> RobotDescription::make(KinematicChain chain, CollisionModel collision,
                                                               const std::string& where) {
  return make(RobotModel{std::move(chain), std::move(collision)}, where);
}

std::shared_ptr<const RobotDescription> RobotDescription::make(RobotModel robot, const std::string& where) {
  // The constructor is private, so make_shared cannot reach it.
  return std::shared_ptr<const RobotDescription>(new RobotDescription(std::move(robot), where));
}

}  // namespace veer::robot
