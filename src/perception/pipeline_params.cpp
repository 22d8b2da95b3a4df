#include "veer/perception/pipeline_params.hpp"

#include <cmath>
#include <string>

#include "veer/error.hpp"
#include "veer/perception/voxel_key.hpp"

namespace veer::perception {

void PipelineParams::validate() const {
  auto fail = [](const std::string& what) { throw InputError("perception parameters: " + what); };
  if (!(std::isfinite(resolution_m) && resolution_m > 0.0)) fail("resolution_m must be positive and finite");
  if (!crop_W.min().allFinite() || !crop_W.max().allFinite() || crop_W.isEmpty()) {
    fail("crop_W must be a finite, non-empty box (min <= max)");
  }
  const double reach = 0.99 * kVoxelKeyOffset * resolution_m;
  if (crop_W.min().minCoeff() <= -reach || crop_W.max().maxCoeff() >= reach) {
    fail("crop_W exceeds the octree's range of +-" + std::to_string(reach) + " m at this resolution");
  }
  if (min_cluster_voxels < 1) fail("min_cluster_voxels must be at least 1");
  if (!(self_padding_m >= 0.0 && std::isfinite(self_padding_m))) fail("self_padding_m must be >= 0");
  if (!(static_padding_m >= 0.0 && std::isfinite(static_padding_m))) fail("static_padding_m must be >= 0");
  if (static_dilation_voxels < 0 || static_dilation_voxels > 8) fail("static_dilation_voxels must be in 0..8");
  if (!(max_blind_fraction >= 0.0 && max_blind_fraction <= 1.0)) fail("max_blind_fraction must lie in [0, 1]");
  if (!(max_hull_gap_m > 0.0)) fail("max_hull_gap_m must be positive (infinity: never split)");
  if (max_hull_parts < 1) fail("max_hull_parts must be at least 1");
  if (min_hull_part_voxels < 1) fail("min_hull_part_voxels must be at least 1");
  if (!(cloud_min_range_m >= 0.0) || !(cloud_max_range_m > cloud_min_range_m)) {
    fail("cloud range must satisfy 0 <= cloud_min_range_m < cloud_max_range_m");
  }
}

}  // namespace veer::perception
