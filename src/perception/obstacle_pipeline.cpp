#include "veer/perception/obstacle_pipeline.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <string>

#include "veer/error.hpp"
#include "veer/geometry/point_containment.hpp"
#include "veer/geometry/shape_bounds.hpp"
#include "veer/perception/voxel_hull.hpp"
#include "voxel_hash_set.hpp"

namespace veer::perception {
namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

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
  if (!(cloud_min_range_m >= 0.0) || !(cloud_max_range_m > cloud_min_range_m)) {
    fail("cloud range must satisfy 0 <= cloud_min_range_m < cloud_max_range_m");
  }
}

ObstaclePipeline::ObstaclePipeline(const PipelineParams& params)
    : params_(params), voxel_index_(std::make_unique<detail::VoxelHashSet>()) {
  params_.validate();
  inverse_resolution_ = 1.0 / params_.resolution_m;
  // A point p kept by the crop test has lo <= p <= hi per axis, so its key component
  // floor(p / r) + offset, computed by voxel_key as floor(p * (1 / r)) (rounded products are
  // monotone), lies between those of lo and hi computed the same way.
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    auto key_of = [&](double c) { return static_cast<int>(std::floor(inverse_resolution_ * c)) + kVoxelKeyOffset; };
    crop_key_min_[a] = key_of(params_.crop_W.min()[a]);
    crop_key_dims_[a] = static_cast<std::size_t>(key_of(params_.crop_W.max()[a]) - crop_key_min_[a] + 1);
    cells *= crop_key_dims_[a];
  }
  // Up to 8 MB; a larger crop box (fine resolution, big cell) keeps the hash set.
  if (cells <= (std::size_t{1} << 26)) voxel_seen_.assign((cells + 63) / 64, 0);
}

ObstaclePipeline::~ObstaclePipeline() = default;
ObstaclePipeline::ObstaclePipeline(ObstaclePipeline&&) noexcept = default;
ObstaclePipeline& ObstaclePipeline::operator=(ObstaclePipeline&&) noexcept = default;

// Inline: one bit test per classified point (only this file calls it).
inline bool ObstaclePipeline::static_bit(const VoxelKey& key) const {
  if (static_bits_.empty()) return false;
  const int x = key.x - static_min_.x;
  const int y = key.y - static_min_.y;
  const int z = key.z - static_min_.z;
  if (x < 0 || y < 0 || z < 0 || x >= static_dims_[0] || y >= static_dims_[1] || z >= static_dims_[2]) return false;
  const std::size_t i = (static_cast<std::size_t>(x) * static_dims_[1] + y) * static_dims_[2] + z;
  return (static_bits_[i >> 6] >> (i & 63)) & 1u;
}

// ----------------------------------------------------------------------------------------------
// Static scene (set-up code)

void ObstaclePipeline::add_static_shapes(std::span<const geometry::PlacedShape> shapes_W) {
  static_shapes_.insert(static_shapes_.end(), shapes_W.begin(), shapes_W.end());
  static_prepared_.clear();
  for (const auto& s : static_shapes_) {
    const double r = geometry::bounding_radius(s.shape) + params_.static_padding_m;
    static_prepared_.push_back(
        {&s.shape, s.X_WS.inverse(Eigen::Isometry), s.X_WS.translation(), r * r, params_.static_padding_m});
  }
}

void ObstaclePipeline::learn_static(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC) {
  camera.validate("learn_static");
  if (image.width != camera.width || image.height != camera.height ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    throw InputError("learn_static: depth image is " + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + ", camera is " + std::to_string(camera.width) + "x" +
                     std::to_string(camera.height));
  }
  if (!(image.metres_per_unit > 0.0)) throw InputError("learn_static: depth scale must be positive");
  FrameCounts counts;
  for_each_depth_point(image, camera, X_WC, false, counts, [&](const Eigen::Vector3f& p_W) {
    VoxelKey k;
    if (params_.crop_W.contains(p_W.cast<double>()) && voxel_key(p_W, inverse_resolution_, k)) {
      learned_static_.push_back(k.packed());
    }
  });
  rebuild_static_map();
  build_known_pixels(image, camera, X_WC);
}

bool ObstaclePipeline::KnownPixels::matches(const DepthImage& image, const CameraModel& c,
                                            const Eigen::Isometry3d& X_WC_now) const {
  return !pixels.empty() && image.metres_per_unit == metres_per_unit && c.width == camera.width &&
         c.height == camera.height && c.fx == camera.fx && c.fy == camera.fy && c.cx == camera.cx &&
         c.cy == camera.cy && c.min_depth == camera.min_depth && c.max_depth == camera.max_depth &&
         X_WC_now.matrix() == X_WC;
}

void ObstaclePipeline::build_known_pixels(const DepthImage& image, const CameraModel& camera,
                                          const Eigen::Isometry3d& X_WC) {
  const double scale = image.metres_per_unit;
  known_.camera = camera;
  known_.X_WC = X_WC.matrix();
  known_.metres_per_unit = scale;
  known_.pixels.assign(image.pixels.size(), KnownPixel{1, 0, 0, 0});
  // Depth values in range, with the frames' own test.
  int& dmin = known_.min_depth_units;
  int& dmax = known_.max_depth_units;
  dmin = 1;
  dmax = 0;
  for (int d = 1; d <= 0xffff; ++d) {
    const double z = d * scale;
    if (z < camera.min_depth || z > camera.max_depth) continue;
    if (dmax < dmin) dmin = d;
    dmax = d;
  }
  if (dmax < dmin) return;
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d t = X_WC.translation();
  const Eigen::Vector3d lo = params_.crop_W.min();
  const Eigen::Vector3d hi = params_.crop_W.max();
  // First depth in [first, last] where the monotone test `pred` (false, then true) holds; last + 1
  // if none.
  auto first_true = [](int first, int last, auto&& pred) {
    int n = last - first + 1;
    while (n > 0) {
      const int half = n / 2;
      if (!pred(first + half)) {
        first += half + 1;
        n -= half + 1;
      } else {
        n = half;
      }
    }
    return first;
  };
  constexpr int kMaxRun = 2048;
  std::size_t i = 0;
  for (int v = 0; v < image.height; ++v) {
    const Eigen::Vector3d row = R.col(1) * ((v - camera.cy) / camera.fy) + R.col(2);
    for (int u = 0; u < image.width; ++u, ++i) {
      const double a_u = (u - camera.cx) / camera.fx;
      auto point = [&](int d) { return depth_point(row, R.col(0), t, a_u, d * scale).cast<double>().eval(); };
      auto inside = [&](int d) { return params_.crop_W.contains(point(d)); };
      // Inside the crop box: each coordinate of the point is a monotone function of the depth
      // value (products and sums of a fixed ray with a growing depth, each rounded, are monotone),
      // so the depths inside form one interval, found by bisection per coordinate and checked at
      // its ends.
      int first = dmin;
      int last = dmax;
      for (int k = 0; k < 3 && first <= last; ++k) {
        const bool rising = point(dmax)[k] >= point(dmin)[k];
        auto above_lo = [&](int d) { return point(d)[k] >= lo[k]; };
        auto below_hi = [&](int d) { return point(d)[k] <= hi[k]; };
        if (rising) {
          first = std::max(first, first_true(dmin, dmax, above_lo));
          last = std::min(last, first_true(dmin, dmax, [&](int d) { return !below_hi(d); }) - 1);
        } else {
          first = std::max(first, first_true(dmin, dmax, below_hi));
          last = std::min(last, first_true(dmin, dmax, [&](int d) { return !above_lo(d); }) - 1);
        }
      }
      KnownPixel& known = known_.pixels[i];
      const bool checked = first > last || (inside(first) && inside(last) && (first == dmin || !inside(first - 1)) &&
                                            (last == dmax || !inside(last + 1)));
      if (!checked) {
        known.inside_first = static_cast<std::uint16_t>(dmin);  // unknown: every depth takes the full path
        known.inside_last = static_cast<std::uint16_t>(dmax);
        continue;
      }
      if (first > last) continue;  // the ray misses the crop box: {1, 0}, every depth is cropped
      known.inside_first = static_cast<std::uint16_t>(first);
      known.inside_last = static_cast<std::uint16_t>(last);
      // Static: the run of depth values around the empty cell's depth that all land in a static
      // voxel, each value checked with the frames' arithmetic. The map only grows afterwards
      // (more learned frames), so a run stays valid.
      auto is_static = [&](int d) {
        if (d < first || d > last) return false;
        const Eigen::Vector3f p_W = depth_point(row, R.col(0), t, a_u, d * scale);
        VoxelKey key;
        return voxel_key(p_W, inverse_resolution_, key) && static_bit(key);
      };
      const int d0 = image.pixels[i];
      if (!is_static(d0)) continue;
      int s_lo = d0;
      int s_hi = d0;
      while (s_hi - s_lo < kMaxRun && is_static(s_lo - 1)) --s_lo;
      while (s_hi - s_lo < kMaxRun && is_static(s_hi + 1)) ++s_hi;
      known.static_first = static_cast<std::uint16_t>(s_lo);
      known.static_length = static_cast<std::uint16_t>(s_hi - s_lo);
    }
  }
}

void ObstaclePipeline::learn_static(const PointCloud& cloud, const Eigen::Isometry3d& X_WS) {
  FrameCounts counts;
  for_each_cloud_point(cloud, X_WS, counts, [&](const Eigen::Vector3f& p_W) {
    VoxelKey k;
    if (params_.crop_W.contains(p_W.cast<double>()) && voxel_key(p_W, inverse_resolution_, k)) {
      learned_static_.push_back(k.packed());
    }
  });
  rebuild_static_map();
}

void ObstaclePipeline::rebuild_static_map() {
  std::sort(learned_static_.begin(), learned_static_.end());
  learned_static_.erase(std::unique(learned_static_.begin(), learned_static_.end()), learned_static_.end());
  static_bits_.clear();
  static_voxels_ = 0;
  if (learned_static_.empty()) return;
  const int d = params_.static_dilation_voxels;
  int lo[3] = {65535, 65535, 65535};
  int hi[3] = {0, 0, 0};
  for (std::uint64_t p : learned_static_) {
    const VoxelKey k = VoxelKey::unpack(p);
    const int c[3] = {k.x, k.y, k.z};
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], c[i]);
      hi[i] = std::max(hi[i], c[i]);
    }
  }
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::max(0, lo[i] - d);
    hi[i] = std::min(65535, hi[i] + d);
    static_dims_[i] = hi[i] - lo[i] + 1;
  }
  static_min_ = {static_cast<std::uint16_t>(lo[0]), static_cast<std::uint16_t>(lo[1]),
                 static_cast<std::uint16_t>(lo[2])};
  const std::size_t cells = static_cast<std::size_t>(static_dims_[0]) * static_dims_[1] * static_dims_[2];
  static_bits_.assign((cells + 63) / 64, 0);
  for (std::uint64_t p : learned_static_) {
    const VoxelKey k = VoxelKey::unpack(p);
    for (int dx = -d; dx <= d; ++dx) {
      for (int dy = -d; dy <= d; ++dy) {
        for (int dz = -d; dz <= d; ++dz) {
          const int x = k.x + dx - lo[0];
          const int y = k.y + dy - lo[1];
          const int z = k.z + dz - lo[2];
          if (x < 0 || y < 0 || z < 0 || x >= static_dims_[0] || y >= static_dims_[1] || z >= static_dims_[2]) continue;
          const std::size_t i = (static_cast<std::size_t>(x) * static_dims_[1] + y) * static_dims_[2] + z;
          static_bits_[i >> 6] |= std::uint64_t{1} << (i & 63);
        }
      }
    }
  }
  for (std::uint64_t w : static_bits_) static_voxels_ += std::popcount(w);
}

long ObstaclePipeline::static_voxel_count() const { return static_voxels_; }

// ----------------------------------------------------------------------------------------------
// Per-frame stages

template <typename Visit>
void ObstaclePipeline::for_each_depth_point(const DepthImage& image, const CameraModel& camera,
                                            const Eigen::Isometry3d& X_WC, bool use_known_pixels, FrameCounts& counts,
                                            Visit&& visit) {
  // p_W = R (z a_u, z b_v, z) + t = z (R.col(1) b_v + R.col(2) + R.col(0) a_u) + t: per row the
  // first two terms are constant, per pixel one multiply-add gives the world ray. a_u comes from a
  // per-column table (the same values as dividing per pixel, without the division).
  const Eigen::Matrix3d R = X_WC.linear();
  const Eigen::Vector3d t = X_WC.translation();
  const double scale = image.metres_per_unit;
  column_rays_.resize(static_cast<std::size_t>(image.width));
  for (int u = 0; u < image.width; ++u) column_rays_[u] = (u - camera.cx) / camera.fx;
  // At the pose the static scene was learned at, most pixels are settled by their depth value
  // alone, without any arithmetic: out of range, cropped, or known background (see
  // build_known_pixels; same verdicts as the full path, tested).
  use_known_pixels = use_known_pixels && known_.matches(image, camera, X_WC);
  const std::uint16_t* pixel = image.pixels.data();
  const KnownPixel* known = known_.pixels.data();
  const int dmin = known_.min_depth_units;
  const int dmax = known_.max_depth_units;
  std::size_t i = 0;
  counts.points_in += static_cast<long>(image.width) * image.height;
  for (int v = 0; v < image.height; ++v) {
    const Eigen::Vector3d row = R.col(1) * ((v - camera.cy) / camera.fy) + R.col(2);
    for (int u = 0; u < image.width; ++u, ++pixel, ++i) {
      const int d = *pixel;
      if (d == 0) {
        ++counts.invalid;
        continue;
      }
      if (use_known_pixels) {
        // The static run lies inside the crop interval, which lies in range: the most common
        // verdict first, one unsigned comparison per interval (an empty crop interval {1, 0} has
        // span 0, so no depth is inside).
        const KnownPixel& k = known[i];
        if (static_cast<unsigned>(d - k.static_first) <= k.static_length) {
          ++counts.static_removed;
          continue;
        }
        if (static_cast<unsigned>(d - k.inside_first) >= static_cast<unsigned>(k.inside_last - k.inside_first + 1)) {
          if (d < dmin || d > dmax) {
            ++counts.out_of_range;
          } else {
            ++counts.cropped;
          }
          continue;
        }
      }
      const double z = d * scale;
      if (z < camera.min_depth || z > camera.max_depth) {
        ++counts.out_of_range;
        continue;
      }
      visit(depth_point(row, R.col(0), t, column_rays_[u], z));
    }
  }
  counts.valid = counts.points_in - counts.invalid - counts.out_of_range;
}

template <typename Visit>
void ObstaclePipeline::for_each_cloud_point(const PointCloud& cloud, const Eigen::Isometry3d& X_WS, FrameCounts& counts,
                                            Visit&& visit) const {
  const double min_sq = params_.cloud_min_range_m * params_.cloud_min_range_m;
  const double max_sq = params_.cloud_max_range_m * params_.cloud_max_range_m;
  counts.points_in += static_cast<long>(cloud.points.size());
  for (const Eigen::Vector3f& p_S : cloud.points) {
    const Eigen::Vector3d p = p_S.cast<double>();
    const double r_sq = p.squaredNorm();
    if (!p.allFinite() || r_sq == 0.0) {
      ++counts.invalid;
      continue;
    }
    if (r_sq < min_sq || r_sq > max_sq) {
      ++counts.out_of_range;
      continue;
    }
    visit((X_WS * p).cast<float>().eval());
  }
  counts.valid = counts.points_in - counts.invalid - counts.out_of_range;
}

void ObstaclePipeline::prepare_robot(std::span<const geometry::PlacedShape> robot_W) {
  robot_prepared_.clear();
  for (const auto& s : robot_W) {
    const double r = geometry::bounding_radius(s.shape) + params_.self_padding_m;
    robot_prepared_.push_back(
        {&s.shape, s.X_WS.inverse(Eigen::Isometry), s.X_WS.translation(), r * r, params_.self_padding_m});
  }
}

ObstaclePipeline::PointFate ObstaclePipeline::classify(const Eigen::Vector3f& p_W) {
  const Eigen::Vector3d p = p_W.cast<double>();
  VoxelKey key;
  if (!params_.crop_W.contains(p) || !voxel_key(p_W, inverse_resolution_, key)) return PointFate::kCropped;
  if (static_bit(key)) return PointFate::kStatic;
  auto inside = [&p](const PreparedShape& s) {
    return (p - s.centre_W).squaredNorm() <= s.reject_radius_sq &&
           geometry::distance_to_shape(*s.shape, s.X_SW * p) <= s.padding;
  };
  for (const auto& s : static_prepared_) {
    if (inside(s)) return PointFate::kStatic;
  }
  for (const auto& s : robot_prepared_) {
    if (inside(s)) return PointFate::kSelf;
  }
  points_W_.push_back(p_W);
  point_keys_.push_back(key);
  return PointFate::kObstacle;
}

void ObstaclePipeline::begin_frame(double timestamp_s, ObstacleSet& out) {
  frame_start_s_ = now_s();
  out.invalidate_octree();
  out.timestamp_s = timestamp_s;
  out.resolution_m = params_.resolution_m;
  out.hull_margin_m = 0.0;
  out.timings = {};
  out.counts = {};
  out.obstacles.clear();
  out.voxels.clear();
  points_W_.clear();
  point_keys_.clear();
  clusters_.clear();
  reduced_.clear();
}

FrameStatus ObstaclePipeline::prepare(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s,
                                      ObstacleSet& out) {
  begin_frame(timestamp_s, out);
  const bool usable = image.width == camera.width && image.height == camera.height && image.width > 0 &&
                      image.height > 0 && image.pixels.size() == static_cast<std::size_t>(image.width) * image.height &&
                      image.metres_per_unit > 0.0 && std::isfinite(image.metres_per_unit) && X_WC.matrix().allFinite();
  if (!usable) return out.status = FrameStatus::kBadInput;
  prepare_robot(robot_W);
  FrameCounts& c = out.counts;
  for_each_depth_point(image, camera, X_WC, true, c, [&](const Eigen::Vector3f& p_W) {
    switch (classify(p_W)) {
      case PointFate::kCropped:
        ++c.cropped;
        break;
      case PointFate::kStatic:
        ++c.static_removed;
        break;
      case PointFate::kSelf:
        ++c.self_removed;
        break;
      default:
        break;
    }
  });
  return finish_prepare(out);
}

FrameStatus ObstaclePipeline::prepare(const PointCloud& cloud, const Eigen::Isometry3d& X_WS,
                                      std::span<const geometry::PlacedShape> robot_W, double timestamp_s,
                                      ObstacleSet& out) {
  begin_frame(timestamp_s, out);
  if (cloud.points.empty() || !X_WS.matrix().allFinite()) return out.status = FrameStatus::kBadInput;
  prepare_robot(robot_W);
  FrameCounts& c = out.counts;
  for_each_cloud_point(cloud, X_WS, c, [&](const Eigen::Vector3f& p_W) {
    switch (classify(p_W)) {
      case PointFate::kCropped:
        ++c.cropped;
        break;
      case PointFate::kStatic:
        ++c.static_removed;
        break;
      case PointFate::kSelf:
        ++c.self_removed;
        break;
      default:
        break;
    }
  });
  return finish_prepare(out);
}

bool ObstaclePipeline::voxelize_dense() {
  if (voxel_seen_.empty()) return false;
  const std::size_t nx = crop_key_dims_[0];
  const std::size_t ny = crop_key_dims_[1];
  const std::size_t nz = crop_key_dims_[2];
  // Unsigned: a component below the box wraps to a large value.
  auto offsets = [&](const VoxelKey& k) {
    return std::array<std::size_t, 3>{static_cast<std::size_t>(k.x - crop_key_min_[0]),
                                      static_cast<std::size_t>(k.y - crop_key_min_[1]),
                                      static_cast<std::size_t>(k.z - crop_key_min_[2])};
  };
  auto seen_bit = [&](const std::array<std::size_t, 3>& o) { return (o[0] * ny + o[1]) * nz + o[2]; };
  auto clear_seen = [&] {
    for (const VoxelKey& k : voxels_) voxel_seen_[seen_bit(offsets(k)) >> 6] = 0;
  };
  for (const VoxelKey& k : point_keys_) {
    const std::array<std::size_t, 3> o = offsets(k);
    if (o[0] >= nx || o[1] >= ny || o[2] >= nz) {
      // Not expected (see the constructor); the hash set takes any key.
      clear_seen();
      voxels_.clear();
      return false;
    }
    const std::size_t b = seen_bit(o);
    const std::uint64_t bit = std::uint64_t{1} << (b & 63);
    std::uint64_t& word = voxel_seen_[b >> 6];
    if ((word & bit) != 0) continue;
    word |= bit;
    voxels_.push_back(k);
  }
  // All clear again for the next frame: only the words of this frame's voxels were touched.
  clear_seen();
  return true;
}

FrameStatus ObstaclePipeline::finish_prepare(ObstacleSet& out) {
  FrameCounts& c = out.counts;
  StageTimings& t = out.timings;
  double mark = now_s();
  t.filter_s = mark - frame_start_s_;
  c.obstacle_points = static_cast<long>(points_W_.size());
  if (c.valid == 0) return out.status = FrameStatus::kNoValidPoints;

  // Voxels: unique keys in order of first hit.
  voxels_.clear();
  if (!voxelize_dense()) {
    voxel_index_->clear();
    voxel_index_->reserve(point_keys_.size());
    // Neighbouring pixels often fall into one voxel: a repeat of the previous key is skipped
    // before the hash look-up (the order of first hits is unchanged).
    std::uint64_t previous = ~std::uint64_t{0};
    for (const VoxelKey& k : point_keys_) {
      const std::uint64_t p = k.packed();
      if (p == previous) continue;
      previous = p;
      bool inserted = false;
      voxel_index_->insert(p, inserted);
    }
    for (std::uint64_t p : voxel_index_->keys()) voxels_.push_back(VoxelKey::unpack(p));
  }
  c.voxels = static_cast<long>(voxels_.size());
  double next = now_s();
  t.voxelize_s = next - mark;
  mark = next;

  // Clusters; the small ones are noise.
  clustering_.run(voxels_);
  for (int k = 0; k < clustering_.cluster_count(); ++k) {
    const auto members = clustering_.cluster(k);
    if (static_cast<int>(members.size()) < params_.min_cluster_voxels) {
      ++c.noise_clusters;
      c.noise_voxels += static_cast<long>(members.size());
      continue;
    }
    ClusterInfo info{static_cast<int>(out.voxels.size()),
                     static_cast<int>(members.size()),
                     0,
                     0,
                     Eigen::Vector3d::Zero(),
                     Eigen::AlignedBox3d()};
    for (int i : members) {
      const VoxelKey& v = voxels_[i];
      out.voxels.push_back(v);
      const Eigen::Vector3d centre = voxel_centre(v, params_.resolution_m);
      info.centroid_W += centre;
      info.aabb_W.extend(centre);
    }
    info.centroid_W /= static_cast<double>(members.size());
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * params_.resolution_m);
    info.aabb_W = Eigen::AlignedBox3d(info.aabb_W.min() - half, info.aabb_W.max() + half);
    clusters_.push_back(info);
  }
  c.clusters = static_cast<long>(clusters_.size());
  next = now_s();
  t.cluster_s = next - mark;
  mark = next;

  // Inner-voxel deletion per cluster.
  for (ClusterInfo& info : clusters_) {
    const std::span<const VoxelKey> voxels{out.voxels.data() + info.first_voxel,
                                           static_cast<std::size_t>(info.voxel_count)};
    info.first_reduced = static_cast<int>(reduced_.size());
    switch (params_.inner_deletion) {
      case InnerDeletion::kFast:
        deletion_.run(voxels, cluster_reduced_);
        break;
      case InnerDeletion::kPaper:
        delete_inner_voxels_multimap(voxels, cluster_reduced_);
        break;
      case InnerDeletion::kNone:
        cluster_reduced_.assign(voxels.begin(), voxels.end());
        break;
    }
    reduced_.insert(reduced_.end(), cluster_reduced_.begin(), cluster_reduced_.end());
    info.reduced_count = static_cast<int>(cluster_reduced_.size());
    c.voxels_after_deletion += info.reduced_count;
  }
  next = now_s();
  t.inner_deletion_s = next - mark;
  t.total_s = next - frame_start_s_;
  return out.status = FrameStatus::kOk;
}

FrameStatus ObstaclePipeline::build_hulls(ObstacleSet& out) {
  if (out.status != FrameStatus::kOk) return out.status;
  const double start = now_s();
  out.obstacles.clear();
  out.counts.hull_vertices = 0;
  for (const ClusterInfo& info : clusters_) {
    const std::span<const VoxelKey> reduced{reduced_.data() + info.first_reduced,
                                            static_cast<std::size_t>(info.reduced_count)};
    try {
      out.obstacles.push_back({voxel_hull(reduced, params_.resolution_m, nullptr, params_.hull_method), info.centroid_W,
                               info.aabb_W, info.voxel_count, info.reduced_count, info.first_voxel});
    } catch (const InputError&) {
      out.status = FrameStatus::kHullFallback;
      out.obstacles.push_back({geometry::box_polytope(info.aabb_W), info.centroid_W, info.aabb_W, info.voxel_count,
                               info.reduced_count, info.first_voxel});
    }
    out.counts.hull_vertices += out.obstacles.back().hull_W.vertex_count();
  }
  const double end = now_s();
  out.timings.hull_s = end - start;
  out.timings.total_s = end - frame_start_s_;
  return out.status;
}

FrameStatus ObstaclePipeline::process(const DepthImage& image, const CameraModel& camera, const Eigen::Isometry3d& X_WC,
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
