// veer hull: runs the obstacle pipeline on one point cloud (PCD, PLY) or depth image (16-bit PNG)
// and prints, per obstacle cluster, its voxels, the voxels left by inner-voxel deletion and its hull.
#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "veer/error.hpp"
#include "veer/io/depth_png.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/io/quaternion.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace veer::cli {
namespace {

struct HullOptions {
  std::string input;
  double resolution{0.02};
  std::string crop;
  std::string camera_pose;
  std::string intrinsics;
  std::string inner{"fast"};
  std::string hull{"exact"};
  int min_cluster{5};
  double max_hull_gap{perception::PipelineParams{}.max_hull_gap_m};
  bool json{false};
};

std::vector<double> parse_list(const std::string& text, std::size_t count, const std::string& option) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    double v = 0.0;
    const char* first = text.data() + start;
    const char* last = text.data() + end;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
      throw UsageError(option + ": '" + std::string(first, last) + "' is not a finite number");
    }
    values.push_back(v);
    start = end + 1;
  }
  if (values.size() != count) {
    throw UsageError(option + ": " + std::to_string(values.size()) + " values, need " + std::to_string(count));
  }
  return values;
}

Eigen::Isometry3d parse_pose(const std::string& text) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (text.empty()) return X;
  const auto v = parse_list(text, 7, "--camera-pose");
  const auto q = io::unit_quaternion_xyzw(Eigen::Vector4d(v[3], v[4], v[5], v[6]));
  if (!q) throw UsageError("--camera-pose: quaternion is not unit length");
  X.linear() = q->toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

perception::InnerDeletion parse_inner(const std::string& name) {
  if (name == "paper") return perception::InnerDeletion::kPaper;
  if (name == "fast") return perception::InnerDeletion::kFast;
  if (name == "none") return perception::InnerDeletion::kNone;
  throw UsageError("--inner: '" + name + "' is not paper, fast or none");
}

perception::HullMethod parse_hull(const std::string& name) {
  if (name == "exact") return perception::HullMethod::kExact;
  if (name == "qhull") return perception::HullMethod::kQhull;
  throw UsageError("--hull: '" + name + "' is not exact or qhull");
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void run_hull(const HullOptions& o) {
  perception::PipelineParams params;
  params.resolution_m = o.resolution;
  params.inner_deletion = parse_inner(o.inner);
  params.hull_method = parse_hull(o.hull);
  params.min_cluster_voxels = o.min_cluster;
  params.max_hull_gap_m = o.max_hull_gap;
  if (o.crop.empty()) {
    // No crop asked for: a box as large as the octree's key range allows at this resolution.
    const double reach = std::min(100.0, 0.9 * perception::kVoxelKeyOffset * o.resolution);
    params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-reach), Eigen::Vector3d::Constant(reach));
  } else {
    const auto c = parse_list(o.crop, 6, "--crop");
    params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(c[0], c[1], c[2]), Eigen::Vector3d(c[3], c[4], c[5]));
    if (params.crop_W.isEmpty()) throw UsageError("--crop: min must not exceed max");
  }
  if (!(std::isfinite(o.resolution) && o.resolution > 0.0)) throw UsageError("--resolution must be positive");
  const Eigen::Isometry3d X_WS = parse_pose(o.camera_pose);
  perception::ObstaclePipeline pipeline(params);
  perception::ObstacleSet out;
  const std::string ext = lower_extension(o.input);
  if (ext == ".png") {
    const perception::DepthImage image = io::read_depth_png(o.input);
    perception::CameraModel camera = perception::CameraModel::kinect_v2();
    if (!o.intrinsics.empty()) {
      const auto k = parse_list(o.intrinsics, 4, "--intrinsics");
      camera.width = image.width;
      camera.height = image.height;
      camera.fx = k[0];
      camera.fy = k[1];
      camera.cx = k[2];
      camera.cy = k[3];
      camera.validate("--intrinsics");
    } else if (image.width != camera.width || image.height != camera.height) {
      throw InputError(o.input + ": depth image is " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + ", the Kinect V2 preset is 512x424 (give --intrinsics)");
    }
    pipeline.process(image, camera, X_WS, {}, 0.0, out);
  } else {
    const perception::PointCloud cloud = io::read_point_cloud(o.input);
    pipeline.process(cloud, X_WS, {}, 0.0, out);
  }
  if (out.status == perception::FrameStatus::kNoValidPoints) throw InputError(o.input + ": no valid points");
  if (out.status == perception::FrameStatus::kBadInput) throw InputError(o.input + ": unusable frame");
  (void)out.octree();  // built on demand; timed here so that the report shows its cost

  const auto& c = out.counts;
  const auto& t = out.timings;
  if (o.json) {
    nlohmann::json j;
    j["input"] = o.input;
    j["status"] = perception::frame_status_name(out.status);
    j["resolution_m"] = out.resolution_m;
    j["inner_deletion"] = o.inner;
    j["hull_method"] = o.hull;
    j["points_in"] = c.points_in;
    j["valid_points"] = c.valid;
    j["invalid_points"] = c.invalid;
    j["out_of_range"] = c.out_of_range;
    j["cropped"] = c.cropped;
    j["obstacle_points"] = c.obstacle_points;
    j["voxels"] = c.voxels;
    j["noise_clusters"] = c.noise_clusters;
    j["noise_voxels"] = c.noise_voxels;
    j["split_clusters"] = c.split_clusters;
    j["times_ms"] = {{"filter", 1e3 * t.filter_s},
                     {"voxelize", 1e3 * t.voxelize_s},
                     {"cluster", 1e3 * t.cluster_s},
                     {"inner_deletion", 1e3 * t.inner_deletion_s},
                     {"hull", 1e3 * t.hull_s},
                     {"total", 1e3 * t.total_s},
                     {"octree", 1e3 * out.octree_build_s()}};
    j["clusters"] = nlohmann::json::array();
    for (const auto& ob : out.obstacles) {
      j["clusters"].push_back({{"voxels", ob.voxel_count},
                               {"voxels_after_deletion", ob.voxels_after_deletion},
                               {"hull_vertices", ob.hull_W.vertex_count()},
                               {"hull_faces", ob.hull_W.triangles().size()},
                               {"volume_m3", ob.hull_W.volume()},
                               {"centroid_m", {ob.centroid_W.x(), ob.centroid_W.y(), ob.centroid_W.z()}}});
    }
    std::cout << j.dump() << '\n';
    return;
  }
  std::printf("%s: %ld points in, %ld valid (%ld invalid, %ld out of range), %ld cropped, %ld obstacle points\n",
              o.input.c_str(), c.points_in, c.valid, c.invalid, c.out_of_range, c.cropped, c.obstacle_points);
  std::printf(
      "%ld voxels at %.3f m, %zu clusters (%ld noise clusters, %ld voxels, dropped; %ld concave ones split into "
      "convex parts), inner deletion: %s, hull: %s\n",
      c.voxels, out.resolution_m, out.obstacles.size(), c.noise_clusters, c.noise_voxels, c.split_clusters,
      o.inner.c_str(), o.hull.c_str());
  std::printf("%-8s %8s %14s %9s %7s %12s\n", "cluster", "voxels", "after_deletion", "vertices", "faces", "volume_m3");
  for (std::size_t i = 0; i < out.obstacles.size(); ++i) {
    const auto& ob = out.obstacles[i];
    std::printf("%-8zu %8d %14d %9d %7zu %12.6f\n", i, ob.voxel_count, ob.voxels_after_deletion,
                ob.hull_W.vertex_count(), ob.hull_W.triangles().size(), ob.hull_W.volume());
  }
  std::printf(
      "times (ms): filter %.3f, voxelize %.3f, cluster %.3f, inner deletion %.3f, hull %.3f, total %.3f; "
      "octree on demand %.3f\n",
      1e3 * t.filter_s, 1e3 * t.voxelize_s, 1e3 * t.cluster_s, 1e3 * t.inner_deletion_s, 1e3 * t.hull_s,
      1e3 * t.total_s, 1e3 * out.octree_build_s());
}

}  // namespace

void register_hull(CLI::App& app, Context& /*context*/) {
  auto* cmd = app.add_subcommand("hull", "Obstacle clusters and their convex hulls from a point cloud or depth image");
  auto o = std::make_shared<HullOptions>();
  cmd->add_option("INPUT", o->input, "Point cloud (.pcd, .ply) or 16-bit depth image in millimetres (.png)")
      ->required();
  cmd->add_option("--resolution", o->resolution, "Voxel edge, metres (default 0.02)");
  cmd->add_option("--crop", o->crop, "Workspace box xmin,ymin,zmin,xmax,ymax,zmax in the world frame, metres");
  cmd->add_option("--camera-pose", o->camera_pose, "Sensor pose in the world x,y,z,qx,qy,qz,qw (default identity)");
  cmd->add_option("--intrinsics", o->intrinsics, "Depth images: fx,fy,cx,cy in pixels (default Kinect V2)");
  cmd->add_option("--inner", o->inner, "Inner-voxel deletion: paper, fast or none (default fast)");
  cmd->add_option("--hull", o->hull, "Hull of each cluster: exact (integer QuickHull) or qhull (default exact)");
  cmd->add_option("--min-cluster", o->min_cluster, "Clusters with fewer voxels are noise (default 5)");
  cmd->add_option("--max-hull-gap", o->max_hull_gap,
                  "Split a cluster into convex parts when a point of its hull is farther than this from all its "
                  "voxels, metres (default 0.12; inf: never)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o] { run_hull(*o); });
}

}  // namespace veer::cli
