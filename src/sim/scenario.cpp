#include "veer/sim/scenario.hpp"

#include <numbers>
#include <span>

namespace veer::sim {

std::string RobotSource::describe() const {
  if (!builtin.empty()) return builtin;
  return "urdf " + urdf.string() + " " + base + "->" + tip;
}

perception::CameraModel ScenarioCamera::model() const {
  const perception::CameraModel kinect = perception::CameraModel::kinect_v2();
  const double deg = std::numbers::pi / 180.0;
  return perception::CameraModel::from_field_of_view(width, height, 70.6 * deg, 60.0 * deg, kinect.min_depth,
                                                     kinect.max_depth);
}

Eigen::Isometry3d ScenarioCamera::pose() const { return perception::look_at(position, look_at); }

PlantLimits plant_limits(const Scenario& s) {
  const int dof = s.robot.chain.dof();
  PlantLimits limits;
  const std::span<const double> v = s.robot.chain.velocity_limits();
  limits.max_velocity = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  limits.max_acceleration =
      s.max_acceleration.size() == dof ? s.max_acceleration : Eigen::VectorXd::Constant(dof, kDefaultMaxAcceleration);
  limits.max_jerk = s.max_jerk.size() == dof ? s.max_jerk : Eigen::VectorXd::Constant(dof, kDefaultMaxJerk);
  limits.tracking_time_constant_s = s.tracking_time_constant_s;
  const std::span<const double> lower = s.robot.chain.lower_limits();
  const std::span<const double> upper = s.robot.chain.upper_limits();
  limits.lower_position = Eigen::Map<const Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  limits.upper_position = Eigen::Map<const Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
  return limits;
}

}  // namespace veer::sim
