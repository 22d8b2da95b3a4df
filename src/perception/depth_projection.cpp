#include "veer/perception/depth_projection.hpp"

#include <cmath>
#include <string>

#include "veer/error.hpp"

namespace veer::perception {

bool projectable(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC) {
  return image.width == camera.width && image.height == camera.height && image.width > 0 && image.height > 0 &&
         image.complete() && image.metres_per_unit > 0.0 && std::isfinite(image.metres_per_unit) &&
         X_WC.matrix().allFinite();
}

void require_projectable(DepthImageView image, const CameraModel& camera, const std::string& where) {
  camera.validate(where);
  if (image.width != camera.width || image.height != camera.height) {
    throw InputError(where + ": depth image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                     ", camera is " + std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  if (!image.complete()) {
    throw InputError(where + ": the depth image's pixels do not cover its " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + " pixels (or it holds both 16-bit and float pixels)");
  }
  if (!(image.metres_per_unit > 0.0) || !std::isfinite(image.metres_per_unit)) {
    throw InputError(where + ": depth scale must be positive and finite");
  }
}

}  // namespace veer::perception
