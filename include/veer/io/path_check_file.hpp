#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "veer/collision/path_checker.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::io {

/// A check-path scene as its file gives it (the commented examples in data/check_path/ are the format): the robot, the
/// joint path and where on it the check starts, the obstacles (shapes and/or a point cloud, at a voxel
/// resolution) and the check's settings. Building the obstacle set from it is the caller's.
struct PathCheckScene {
  /// An obstacle shape and the field that gave it (for messages about it: "FILE: obstacles.shapes[2]: ...").
  struct NamedShape {
    std::string field;
    geometry::PlacedShape shape;
  };
  /// `obstacles.cloud`: points in the sensor frame and the sensor's pose in the world.
  struct Cloud {
    perception::PointCloud points;
    Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  };

  PathCheckScene(std::string file, robot::RobotModel model) : source(std::move(file)), robot(std::move(model)) {}

  std::string source;                     ///< the file, for messages
  robot::RobotModel robot;                ///< built-in or URDF, with `padding` on every shape
  std::vector<Eigen::VectorXd> path;      ///< >= 1 waypoints of robot.chain.dof() values
  collision::PathPosition start;          ///< `start: {segment, t}`
  perception::PipelineParams perception;  ///< resolution and (for a cloud) min_cluster_voxels, validated
  std::vector<NamedShape> shapes;         ///< `obstacles.shapes`
  std::optional<Cloud> cloud;             ///< `obstacles.cloud`
  collision::PathCheckOptions options;    ///< `check` (record_profile off)
};

/// Reads a check-path scene file; relative file names in it (URDF, cloud) start at the file's directory. Throws
/// veer::InputError "FILE: field: problem" on any bad field, unknown field, syntax error or unreadable file.
[[nodiscard]] PathCheckScene read_path_check_file(const std::filesystem::path& path);

}  // namespace veer::io
