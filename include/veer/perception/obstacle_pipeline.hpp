#pragma once

#include <Eigen/Geometry>
#include <limits>
#include <span>
#include <vector>

#include "veer/geometry/shape.hpp"
#include "veer/perception/camera_model.hpp"
#include "veer/perception/cluster_deletion.hpp"
#include "veer/perception/concave_split.hpp"
#include "veer/perception/depth_image.hpp"
#include "veer/perception/depth_projection.hpp"
#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/known_pixel_table.hpp"
#include "veer/perception/obstacle_clusters.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/perception/pipeline_params.hpp"
#include "veer/perception/point_cloud.hpp"
#include "veer/perception/shape_filter.hpp"
#include "veer/perception/static_background.hpp"
#include "veer/perception/voxel_clustering.hpp"
#include "veer/perception/voxel_hull.hpp"
#include "veer/perception/voxeliser.hpp"
#include "veer/perception/workspace_view.hpp"

namespace veer::perception {

/// Depth frames to obstacles, one stage after another, each a type of its own: projection to world
/// points (DepthProjection with its KnownPixelTable, or for_each_cloud_point) -> crop, static
/// (StaticBackground) and self removal (ShapeFilter) -> voxels (Voxeliser, OctoMap keys) ->
/// 26-connected clusters (ObstacleClusters) -> inner-voxel deletion (ClusterDeletion) ->
/// conservative hull per cluster (try_voxel_hull).
/// Holds its workspace: after the first frames (warm-up) the stages up to the hull allocate
/// nothing; QuickHull (Qhull) and the output polytopes still allocate. The octree is built on demand
/// by ObstacleSet::octree(). Not thread-safe; use one pipeline per thread.
class ObstaclePipeline {
 public:
  /// Throws veer::InputError when `params` are invalid (see PipelineParams::validate).
  explicit ObstaclePipeline(const PipelineParams& params);
  ~ObstaclePipeline();
  ObstaclePipeline(ObstaclePipeline&&) noexcept;
  ObstaclePipeline& operator=(ObstaclePipeline&&) noexcept;

  [[nodiscard]] const PipelineParams& params() const { return params_; }

  /// Adds fixed static shapes (world frame, e.g. table and walls); their points are removed,
  /// with params().static_padding_m. Set-up code.
  void add_static_shapes(std::span<const geometry::PlacedShape> shapes_W);
  /// Learns the static scene from a frame of the empty cell: every voxel hit inside the crop box
  /// (grown by params().static_dilation_voxels) is background from now on. Also tabulates, per
  /// pixel of this camera at this pose, which depth values are inside the crop box and which run
  /// of them is background, so that later frames from the same camera and pose (bit-identical
  /// X_WC and depth scale) settle most pixels by a table look-up, with the same result as the full
  /// path (about 0.3 s at 512 x 424). Set-up code; throws veer::InputError when the image does not
  /// match the camera.
  void learn_static(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC);
  /// As above for a point cloud in sensor frame S at pose X_WS.
  void learn_static(const PointCloud& cloud, const Eigen::Isometry3d& X_WS);
  /// Number of learned background voxels (after dilation).
  [[nodiscard]] long static_voxel_count() const;

  /// Processes a depth frame seen by `camera` at pose X_WC, with the robot's link shapes (world
  /// frame, current joint state) whose points are removed. Never throws; reports a status:
  /// kRejectedTimestamp for a non-finite timestamp or one older than the last accepted frame's
  /// (a frame "from the future" needs the caller's clock: the controller compares it with its
  /// time), kBlind when more than params().max_blind_fraction of the workspace's pixels show
  /// nothing of it (out.blind_fraction; WorkspaceView, tabulated per camera, pose and image size,
  /// with the empty cell of learn_static() at its pose).
  FrameStatus process(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s, ObstacleSet& out);
  /// Processes a point cloud in sensor frame S at pose X_WS, as above. The blind fraction is not
  /// computed (a cloud carries no camera model, so an invalid point carries no ray): never kBlind.
  FrameStatus process(const PointCloud& cloud, const Eigen::Isometry3d& X_WS,
                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s, ObstacleSet& out);

  /// The stages of process() before the hulls (filter, voxels, clusters, inner-voxel deletion):
  /// fills `out` except the obstacles' hulls. Allocation-free after warm-up; build_hulls() finishes.
  FrameStatus prepare(DepthImageView image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s, ObstacleSet& out);
  /// As above for a point cloud.
  FrameStatus prepare(const PointCloud& cloud, const Eigen::Isometry3d& X_WS,
                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s, ObstacleSet& out);
  /// Builds the hull of every cluster found by the last prepare() into out.obstacles.
  FrameStatus build_hulls(ObstacleSet& out);

  /// The obstacle points (world frame) of the last frame: what is left after all filters, in
  /// input order. For baselines and tools.
  [[nodiscard]] std::span<const Eigen::Vector3f> obstacle_points() const { return points_W_; }

  /// A filtered point's fate, for tests and tools.
  enum class PointFate : std::uint8_t { kInvalid, kOutOfRange, kCropped, kStatic, kSelf, kObstacle };

 private:
  // The one rule for a world point the projection did not settle; obstacle points are kept with
  // their voxel keys.
  PointFate classify(const Eigen::Vector3f& p_W, VoxelKey& key) const;
  void filter(const Eigen::Vector3f& p_W, FrameCounts& counts);
  void begin_frame(double timestamp_s, ObstacleSet& out);
  // False for a non-finite timestamp or one older than the last accepted one; accepts it otherwise.
  bool accept_timestamp(double timestamp_s);
  FrameStatus finish_prepare(ObstacleSet& out);
  // The voxels of `cluster` in out.voxels.
  static std::span<VoxelKey> cluster_voxels(const ClusterSummary& cluster, ObstacleSet& out);
  // Whether `cluster` is large enough to be split into convex parts at all.
  [[nodiscard]] bool splittable(const ClusterSummary& cluster) const;
  // Splits the concave `cluster` and adds its parts to out.obstacles.
  void add_parts(const ClusterSummary& cluster, ObstacleSet& out);

  PipelineParams params_;
  double inverse_resolution_;
  StaticBackground background_;
  KnownPixelTable known_pixels_;
  WorkspaceView workspace_;
  DepthProjection projection_;
  ShapeFilter self_;  // the robot's links of the current frame
  Voxeliser voxeliser_;
  ObstacleClusters clusters_;
  ClusterDeletion deletion_;
  ConcaveSplit split_;
  std::vector<ClusterPart> parts_;
  // Per-frame workspace.
  std::vector<Eigen::Vector3f> points_W_;
  std::vector<VoxelKey> point_keys_;
  std::vector<VoxelKey> voxels_;
  double frame_start_s_{0.0};
  double last_timestamp_s_{-std::numeric_limits<double>::infinity()};
};

}  // namespace veer::perception
