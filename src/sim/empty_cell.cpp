#include "veer/sim/empty_cell.hpp"

#include "veer/perception/depth_image.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/sim/depth_camera_sim.hpp"

namespace veer::sim {

void learn_empty_cell(perception::ObstaclePipeline& pipeline, std::span<const geometry::PlacedShape> statics_W,
                      const perception::CameraModel& camera, const Eigen::Isometry3d& X_WC) {
  if (statics_W.empty()) return;
  DepthCameraSim exact(camera, DepthNoise::none());
  perception::DepthImage empty;
  exact.render(statics_W, X_WC, 0, empty);
  pipeline.learn_static(empty, camera, X_WC);
}

}  // namespace veer::sim
