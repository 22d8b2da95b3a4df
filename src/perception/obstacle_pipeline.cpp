#include "veer/perception/obstacle_pipeline.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace veer::perception {
namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Seconds since `mark`, which moves on to now.
double lap(double& mark) {
  const double now = now_s();
  const double elapsed = now - mark;
  mark = now;
  return elapsed;
}

const PipelineParams& validated(const PipelineParams& params) {
  params.validate();
  return params;
}

}  // namespace

ObstaclePipeline::ObstaclePipeline(const PipelineParams& params)
    : params_(validated(params)),
      inverse_resolution_(1.0 / params_.resolution_m),
      background_(params_.crop_W, params_.resolution_m, params_.static_dilation_voxels, params_.static_padding_m),
      workspace_(params_.crop_W),
      voxeliser_(params_.crop_W, params_.resolution_m),
      deletion_(params_.inner_deletion),
      split_(params_.inner_deletion, params_.hull_method) {}

ObstaclePipeline::~ObstaclePipeline() = default;
ObstaclePipeline::ObstaclePipeline(ObstaclePipeline&&) noexcept = default;
ObstaclePipeline& ObstaclePipeline::operator=(ObstaclePipeline&&) noexcept = default;

// Static scene (set-up code).

void ObstaclePipeline::add_static_shapes(std::span<const geometry::PlacedShape> shapes_W) {
  background_.add_shapes(shapes_W);
}

void ObstaclePipeline::learn_static(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC) {
  require_projectable(image, camera, "learn_static");
  FrameCounts counts;
  projection_.for_each_point(image, camera, X_WC, nullptr, counts,
                             [&](const Eigen::Vector3f& p_W) { background_.learn(p_W); });
  background_.finish_learning();
  known_pixels_.build(image, camera, X_WC, params_.crop_W, inverse_resolution_, background_);
  workspace_.build(image, camera, X_WC);
  workspace_.learn_empty(image);
}

void ObstaclePipeline::learn_static(const PointCloud& cloud, const Eigen::Isometry3d& X_WS) {
  FrameCounts counts;
  for_each_cloud_point(cloud, X_WS, params_.cloud_min_range_m, params_.cloud_max_range_m, counts,
                       [&](const Eigen::Vector3f& p_W) { background_.learn(p_W); });
  background_.finish_learning();
}

long ObstaclePipeline::static_voxel_count() const { return background_.voxel_count(); }

// Per frame.

inline ObstaclePipeline::PointFate ObstaclePipeline::classify(const Eigen::Vector3f& p_W, VoxelKey& key) const {
  const Eigen::Vector3d p = p_W.cast<double>();
  if (!params_.crop_W.contains(p) || !voxel_key(p_W, inverse_resolution_, key)) return PointFate::kCropped;
  if (background_.contains(key, p)) return PointFate::kStatic;
  if (self_.contains(p)) return PointFate::kSelf;
  return PointFate::kObstacle;
}

inline void ObstaclePipeline::filter(const Eigen::Vector3f& p_W, FrameCounts& counts) {
  VoxelKey key;
  switch (classify(p_W, key)) {
    case PointFate::kCropped:
      ++counts.cropped;
      break;
    case PointFate::kStatic:
      ++counts.static_removed;
      break;
    case PointFate::kSelf:
      ++counts.self_removed;
      break;
    case PointFate::kObstacle:
      points_W_.push_back(p_W);
      point_keys_.push_back(key);
      break;
    case PointFate::kInvalid:
    case PointFate::kOutOfRange:
      break;  // settled by the projection, never by classify()
  }
}

void ObstaclePipeline::begin_frame(double timestamp_s, ObstacleSet& out) {
  frame_start_s_ = now_s();
  out.invalidate_octree();
  out.timestamp_s = timestamp_s;
  out.blind_fraction = std::numeric_limits<double>::quiet_NaN();
  out.resolution_m = params_.resolution_m;
  out.hull_margin_m = 0.0;
  out.timings = {};
  out.counts = {};
  out.obstacles.clear();
  out.voxels.clear();
  points_W_.clear();
  point_keys_.clear();
  clusters_.clear();
  deletion_.clear();
}

bool ObstaclePipeline::accept_timestamp(double timestamp_s) {
  if (!std::isfinite(timestamp_s) || timestamp_s < last_timestamp_s_) return false;
  last_timestamp_s_ = timestamp_s;
  return true;
}

FrameStatus ObstaclePipeline::prepare(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s,
                                      ObstacleSet& out) {
  begin_frame(timestamp_s, out);
  viewpoint_W_ = X_WC.translation();
  if (!projectable(image, camera, X_WC)) return out.status = FrameStatus::kBadInput;
  if (!accept_timestamp(timestamp_s)) return out.status = FrameStatus::kRejectedTimestamp;
  if (!workspace_.matches(image, camera, X_WC)) workspace_.build(image, camera, X_WC);  // a new pose or camera
  self_.assign(robot_W, params_.self_padding_m);
  const auto keep = [&](const Eigen::Vector3f& p_W) { filter(p_W, out.counts); };
  Blindness blindness;
  if (image.is_metres()) {
    // A float pixel is rounded once, in the projection's loop, which also counts the unseen pixels.
    blindness.workspace_pixels = workspace_.monitored();
    projection_.for_each_point(image, camera, X_WC, &known_pixels_, out.counts, keep,
                               [&](std::size_t i, int d) { blindness.unseen_pixels += workspace_.unseen(i, d); });
  } else {
    blindness = workspace_.measure(image);  // vectorised over the 16-bit values
    projection_.for_each_point(image, camera, X_WC, &known_pixels_, out.counts, keep);
  }
  out.counts.workspace_pixels = blindness.workspace_pixels;
  out.counts.unseen_pixels = blindness.unseen_pixels;
  out.blind_fraction = blindness.fraction();
  return finish_prepare(out);
}

FrameStatus ObstaclePipeline::prepare(const PointCloud& cloud, const Eigen::Isometry3d& X_WS,
                                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s,
                                      ObstacleSet& out) {
  begin_frame(timestamp_s, out);
  viewpoint_W_ = X_WS.translation();
  if (cloud.points.empty() || !X_WS.matrix().allFinite()) return out.status = FrameStatus::kBadInput;
  if (!accept_timestamp(timestamp_s)) return out.status = FrameStatus::kRejectedTimestamp;
  self_.assign(robot_W, params_.self_padding_m);
  for_each_cloud_point(cloud, X_WS, params_.cloud_min_range_m, params_.cloud_max_range_m, out.counts,
                       [&](const Eigen::Vector3f& p_W) { filter(p_W, out.counts); });
  return finish_prepare(out);
}

FrameStatus ObstaclePipeline::finish_prepare(ObstacleSet& out) {
  FrameCounts& c = out.counts;
  StageTimings& t = out.timings;
  double mark = frame_start_s_;
  t.filter_s = lap(mark);
  c.obstacle_points = static_cast<long>(points_W_.size());
  if (c.valid == 0) return out.status = FrameStatus::kNoValidPoints;
  // NaN (clouds) is never above the threshold.
  if (out.blind_fraction > params_.max_blind_fraction) return out.status = FrameStatus::kBlind;

  voxeliser_.run(point_keys_, voxels_);
  c.voxels = static_cast<long>(voxels_.size());
  t.voxelize_s = lap(mark);

  clusters_.run(voxels_, params_.min_cluster_voxels, params_.resolution_m, out.voxels);
  c.clusters = static_cast<long>(clusters_.clusters().size());
  c.noise_clusters = clusters_.noise_clusters();
  c.noise_voxels = clusters_.noise_voxels();
  t.cluster_s = lap(mark);

  deletion_.run(out.voxels, clusters_.clusters());
  c.voxels_after_deletion = deletion_.survivor_count();
  t.inner_deletion_s = lap(mark);
  t.total_s = mark - frame_start_s_;
  return out.status = FrameStatus::kOk;
}

std::span<VoxelKey> ObstaclePipeline::cluster_voxels(const ClusterSummary& cluster, ObstacleSet& out) {
  return std::span<VoxelKey>(out.voxels)
      .subspan(static_cast<std::size_t>(cluster.first_voxel), static_cast<std::size_t>(cluster.voxel_count));
}

SplitOptions ObstaclePipeline::split_options() const {
  SplitOptions options;
  options.max_gap_m = params_.max_hull_gap_m;
  options.max_parts = params_.max_hull_parts;
  options.min_part_voxels = params_.min_hull_part_voxels;
  options.viewpoint_W = viewpoint_W_;
  options.hiding = &self_;  // the robot's links hide what lies behind them
  return options;
}

bool ObstaclePipeline::splittable(const ClusterSummary& cluster) const {
  return params_.max_hull_parts >= 2 && cluster.voxel_count >= 2 * params_.min_hull_part_voxels;
}

void ObstaclePipeline::add_parts(const ClusterSummary& cluster, ObstacleSet& out) {
  split_.run(cluster_voxels(cluster, out), params_.resolution_m, split_options(), parts_);
  ++out.counts.split_clusters;
  for (ClusterPart& part : parts_) {
    if (part.hull_fallback) out.status = FrameStatus::kHullFallback;
    out.obstacles.push_back({std::move(part.hull_W), part.centroid_W, part.aabb_W, part.voxel_count, part.survivors,
                             cluster.first_voxel + part.first_voxel});
    out.counts.hull_vertices += out.obstacles.back().hull_W.vertex_count();
  }
}

FrameStatus ObstaclePipeline::build_hulls(ObstacleSet& out) {
  if (out.status != FrameStatus::kOk) return out.status;
  const double start = now_s();
  out.obstacles.clear();
  out.counts.hull_vertices = 0;
  out.counts.split_clusters = 0;
  const std::span<const ClusterSummary> clusters = clusters_.clusters();
  for (std::size_t k = 0; k < clusters.size(); ++k) {
    const ClusterSummary& cluster = clusters[k];
    const std::span<const VoxelKey> survivors = deletion_.survivors(static_cast<int>(k));
    std::optional<geometry::ConvexPolytope> hull = try_voxel_hull(survivors, params_.resolution_m, params_.hull_method);
    if (!hull) {
      // Still conservative: the box contains every voxel cube of the cluster.
      out.status = FrameStatus::kHullFallback;
      hull = box_hull(cluster.aabb_W);
    }
    if (splittable(cluster) && split_.concave(*hull, cluster_voxels(cluster, out), cluster_voxels(cluster, out),
                                              params_.resolution_m, split_options())) {
      add_parts(cluster, out);
      continue;
    }
    out.obstacles.push_back({std::move(*hull), cluster.centroid_W, cluster.aabb_W, cluster.voxel_count,
                             static_cast<int>(survivors.size()), cluster.first_voxel});
    out.counts.hull_vertices += out.obstacles.back().hull_W.vertex_count();
  }
  const double end = now_s();
  out.timings.hull_s = end - start;
  out.timings.total_s = end - frame_start_s_;
  return out.status;
}

FrameStatus ObstaclePipeline::process(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s,
                                      ObstacleSet& out) {
  if (prepare(image, camera, X_WC, robot_W, timestamp_s, out) != FrameStatus::kOk) return out.status;
  return build_hulls(out);
}

FrameStatus ObstaclePipeline::process(const PointCloud& cloud, const Eigen::Isometry3d& X_WS,
                                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s,
                                      ObstacleSet& out) {
  if (prepare(cloud, X_WS, robot_W, timestamp_s, out) != FrameStatus::kOk) return out.status;
  return build_hulls(out);
}

}  // namespace veer::perception
