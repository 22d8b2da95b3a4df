#include "veer/io/point_cloud_file.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "veer/error.hpp"

namespace veer::io {

perception::PointCloud read_point_cloud(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pcd") return read_pcd(path);
  if (ext == ".ply") return read_ply(path);
  throw InputError(path.string() + ": unknown point cloud format '" + ext + "' (expected .pcd or .ply)");
}

}  // namespace veer::io
