#pragma once

#include <Eigen/Geometry>
#include <span>

#include "veer/geometry/shape.hpp"
#include "veer/perception/camera_model.hpp"

namespace veer::perception {
class ObstaclePipeline;
}

namespace veer::sim {

/// Teaches `pipeline` the background of a simulated workcell, as an installation does before the robot
/// moves: one exact (noise-free) frame of the static shapes alone, seen by `camera` at pose X_WC, goes to
/// ObstaclePipeline::learn_static. Later frames from the same camera and pose then settle most pixels by
/// a per-pixel look-up; the known shapes (add_static_shapes) stay the padded filter for noisy returns.
/// No static shapes: nothing is learned. Set-up code (about 0.3 s at 512 x 424).
void learn_empty_cell(perception::ObstaclePipeline& pipeline, std::span<const geometry::PlacedShape> statics_W,
                      const perception::CameraModel& camera, const Eigen::Isometry3d& X_WC);

}  // namespace veer::sim
