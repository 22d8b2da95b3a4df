#include "veer/sim/scenario.hpp"

#include <numbers>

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

}  // namespace veer::sim
