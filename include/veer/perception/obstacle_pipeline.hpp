#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "veer/geometry/shape.hpp"
#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_image.hpp"
#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/perception/point_cloud.hpp"
#include "veer/perception/voxel_clustering.hpp"
#include "veer/perception/voxel_hull.hpp"

namespace veer::perception {

namespace detail {
class VoxelHashSet;
}

/// Settings of the obstacle pipeline (the description; fixed after construction).
struct PipelineParams {
  double resolution_m{0.02};  ///< voxel edge, metres (OctoMap resolution)
  /// Workspace crop box, world frame, metres: points outside are dropped before anything else.
  Eigen::AlignedBox3d crop_W{Eigen::Vector3d(-2.0, -2.0, -0.5), Eigen::Vector3d(2.0, 2.0, 2.5)};
  int min_cluster_voxels{5};                           ///< clusters with fewer voxels are dropped as noise
  InnerDeletion inner_deletion{InnerDeletion::kFast};  ///< method run before QuickHull
  HullMethod hull_method{HullMethod::kExact};          ///< how each cluster's hull is computed
  double self_padding_m{0.03};    ///< robot link shapes are inflated by this before removing points
  double static_padding_m{0.02};  ///< known static shapes are inflated by this
  int static_dilation_voxels{1};  ///< learned static voxels are grown by this many voxels (depth noise)
  double cloud_min_range_m{0.0};  ///< point clouds: returns nearer than this (sensor frame) are out of range
  double cloud_max_range_m{std::numeric_limits<double>::infinity()};  ///< ... and farther than this

  /// Throws veer::InputError naming the field when a setting is unusable (non-positive resolution,
  /// empty or non-finite crop box, crop box beyond the octree's key range, negative padding, ...).
  void validate() const;
};

/// Depth frames to obstacles: crop -> static and self removal -> voxels (OctoMap keys) ->
/// 26-connected clusters -> inner-voxel deletion -> conservative Qhull hull per cluster.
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
  void learn_static(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC);
  /// As above for a point cloud in sensor frame S at pose X_WS.
  void learn_static(const PointCloud& cloud, const Eigen::Isometry3d& X_WS);
  /// Number of learned background voxels (after dilation).
  [[nodiscard]] long static_voxel_count() const;

  /// Processes a depth frame seen by `camera` at pose X_WC, with the robot's link shapes (world
  /// frame, current joint state) whose points are removed. Never throws; reports a status.
  FrameStatus process(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s, ObstacleSet& out);
  /// Processes a point cloud in sensor frame S at pose X_WS, as above.
  FrameStatus process(const PointCloud& cloud, const Eigen::Isometry3d& X_WS,
                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s, ObstacleSet& out);

  /// The stages of process() before the hulls (filter, voxels, clusters, inner-voxel deletion):
  /// fills `out` except the obstacles' hulls. Allocation-free after warm-up; build_hulls() finishes.
  FrameStatus prepare(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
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
  struct PreparedShape {
    const geometry::Shape* shape;
    Eigen::Isometry3d X_SW;
    Eigen::Vector3d centre_W;
    double reject_radius_sq;
    double padding;
  };
  struct ClusterInfo {
    int first_voxel;
    int voxel_count;
    int first_reduced;
    int reduced_count;
    Eigen::Vector3d centroid_W;
    Eigen::AlignedBox3d aabb_W;
  };

  void prepare_robot(std::span<const geometry::PlacedShape> robot_W);
  PointFate classify(const Eigen::Vector3f& p_W);
  void begin_frame(double timestamp_s, ObstacleSet& out);
  FrameStatus finish_prepare(ObstacleSet& out);
  // Unique keys of point_keys_ into voxels_, in order of first hit, on the crop box's bitmap;
  // false (voxels_ empty) when there is none or a key lies outside it.
  bool voxelize_dense();
  void rebuild_static_map();
  // What is known of the pixels of a camera at one pose, depth value by depth value (see
  // build_known_pixels): per pixel, the depths inside the crop box and a run of depths known to be
  // static background.
  struct KnownPixel {
    std::uint16_t inside_first;   // depths [inside_first, inside_last] are inside the crop box
    std::uint16_t inside_last;    //   (and in range; others in range are cropped)
    std::uint16_t static_first;   // depths [static_first, static_first + static_length] are
    std::uint16_t static_length;  //   static ({0, 0}: none, depth 0 is invalid)
  };
  struct KnownPixels {
    CameraModel camera;
    Eigen::Matrix4d X_WC{Eigen::Matrix4d::Zero()};
    double metres_per_unit{0.0};
    int min_depth_units{1};  // depths in range are [min_depth_units, max_depth_units]
    int max_depth_units{0};
    std::vector<KnownPixel> pixels;
    [[nodiscard]] bool matches(const DepthImage& image, const CameraModel& c, const Eigen::Isometry3d& X_WC) const;
  };

  // World point of depth z (m) on the pixel ray row + col0 a_u (see for_each_depth_point): one
  // function, so that frames and the static pixel runs use bit-identical arithmetic.
  static Eigen::Vector3f depth_point(const Eigen::Vector3d& row, const Eigen::Vector3d& col0, const Eigen::Vector3d& t,
                                     double a_u, double z) {
    return (z * (row + col0 * a_u) + t).cast<float>();
  }
  [[nodiscard]] bool static_bit(const VoxelKey& key) const;
  void build_known_pixels(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC);
  template <typename Visit>
  void for_each_depth_point(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                            bool use_known_pixels, FrameCounts& counts, Visit&& visit);
  template <typename Visit>
  void for_each_cloud_point(const PointCloud& cloud, const Eigen::Isometry3d& X_WS, FrameCounts& counts,
                            Visit&& visit) const;

  PipelineParams params_;
  double inverse_resolution_{0.0};
  // Static scene.
  std::vector<geometry::PlacedShape> static_shapes_;
  std::vector<PreparedShape> static_prepared_;
  std::vector<std::uint64_t> learned_static_;  // packed keys, unique, before dilation
  VoxelKey static_min_{};
  int static_dims_[3]{0, 0, 0};
  std::vector<std::uint64_t> static_bits_;  // dense bitmap over [static_min_, + static_dims_)
  long static_voxels_{0};
  KnownPixels known_;
  // Per-frame workspace.
  std::vector<PreparedShape> robot_prepared_;
  std::vector<double> column_rays_;
  std::vector<Eigen::Vector3f> points_W_;
  std::vector<VoxelKey> point_keys_;
  std::unique_ptr<detail::VoxelHashSet> voxel_index_;
  // Keys of the crop box's voxels start at crop_key_min_ and span crop_key_dims_; when that box is
  // small enough, voxel_seen_ is a bitmap over it (all clear between frames) used instead of the
  // hash set.
  int crop_key_min_[3]{0, 0, 0};
  std::size_t crop_key_dims_[3]{0, 0, 0};
  std::vector<std::uint64_t> voxel_seen_;
  std::vector<VoxelKey> voxels_;
  VoxelClustering clustering_;
  InnerVoxelDeletion deletion_;
  std::vector<VoxelKey> reduced_;
  std::vector<VoxelKey> cluster_reduced_;
  std::vector<ClusterInfo> clusters_;
  double frame_start_s_{0.0};
};

}  // namespace veer::perception
