#pragma once

// Readers of the parts that several of veer's file formats share: the robot, shapes, the controller block.
// Private to the io layer; every reader reports problems through Fields ("FILE: field.path: problem").

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "fields.hpp"
#include "veer/avoidance/controller_config.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::io::detail {

/// A robot named in a file: a built-in name (robot::BaxterCollision::kDetailed) or `{urdf, base, tip}` with the
/// URDF resolved against `base_dir`; `padding` (m) on every shape.
struct NamedRobot {
  sim::RobotSource source;
  robot::RobotModel model;
};
NamedRobot read_robot(const Fields& f, const YAML::Node& node, const std::string& field,
                      const std::filesystem::path& base_dir, double padding = 0.0);

/// A shape given by its type: `{type: sphere|capsule|cylinder|box|convex, radius, length, size: [x, y, z],
/// points: [[x, y, z], ...]}` (convex only when `allow_convex`). `strict`: a field that does not apply to the
/// type is an error (collision overrides); otherwise it is ignored (shape files, check-path scenes).
geometry::Shape typed_shape(const Fields& f, const YAML::Node& node, const std::string& field, bool allow_convex,
                            bool strict);

/// A shape file's or a check-path scene's shape: typed_shape with `pose: {position, rotation}` and `margin`,
/// validated.
geometry::PlacedShape placed_shape(const Fields& f, const YAML::Node& node, const std::string& field);

/// A scenario's world shape: exactly one of `sphere: {radius, center}`, `capsule: {radius, a, b}`,
/// `cylinder: {radius, a, b}`, `box: {size, position, rotation?}` in `entry`.
geometry::PlacedShape world_shape(const Fields& f, const YAML::Node& entry, const std::string& field);

/// A link shape of a collision override: typed_shape (strict, no convex) placed by `xyz`/`rpy` or, for
/// cylinders and capsules, `from`/`to` (end points in the link frame).
robot::LinkShape link_shape(const Fields& f, const YAML::Node& node, const std::string& field, int link,
                            double padding);

/// The frame whose z axis runs from `a` to `b`, centred between them (a != b).
Eigen::Isometry3d segment_frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// A controller block over `defaults`; see io::parse_controller_config.
avoidance::ControllerConfig read_controller_config(const Fields& f, const YAML::Node& root,
                                                   const avoidance::ControllerConfig& defaults);

}  // namespace veer::io::detail
