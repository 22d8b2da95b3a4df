#include "veer/sim/depth_camera_sim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "depth_noise_sampling.hpp"
#include "ray_cast_kernels.hpp"
#include "veer/error.hpp"
#include "veer/sim/scene.hpp"

namespace veer::sim {
namespace {

using noise_sampling::angle_factor;
using noise_sampling::AngleFactor;
using noise_sampling::NormalSource;
using noise_sampling::uniform53;

constexpr float kNoHit = std::numeric_limits<float>::infinity();
constexpr float kInvalid = std::numeric_limits<float>::quiet_NaN();

// Pixel rectangle [u0, u1] x [v0, v1] (inclusive) that a shape can cover.
struct Rect {
  int u0{0}, u1{-1}, v0{0}, v1{-1};
  double z_min{0.0};  // nearest depth any point of the shape can have, m
  [[nodiscard]] bool empty() const { return u0 > u1 || v0 > v1; }
  [[nodiscard]] std::int64_t area() const { return empty() ? 0 : std::int64_t{u1 - u0 + 1} * (v1 - v0 + 1); }
};

// Axis-aligned bounds of a shape in its local frame.
struct LocalBounds {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
};

struct BoundsOf {
  LocalBounds operator()(const geometry::Sphere& s) const {
    return {Eigen::Vector3d::Constant(-s.radius), Eigen::Vector3d::Constant(s.radius)};
  }
  LocalBounds operator()(const geometry::Capsule& c) const {
    const Eigen::Vector3d e(c.radius, c.radius, 0.5 * c.length + c.radius);
    return {-e, e};
  }
  LocalBounds operator()(const geometry::Cylinder& c) const {
    const Eigen::Vector3d e(c.radius, c.radius, 0.5 * c.length);
    return {-e, e};
  }
  LocalBounds operator()(const geometry::Box& b) const { return {-b.half_extents, b.half_extents}; }
  LocalBounds operator()(const geometry::ConvexPolytope& p) const {
    LocalBounds b{p.vertices()[0], p.vertices()[0]};
    for (const auto& v : p.vertices()) {
      b.lo = b.lo.cwiseMin(v);
      b.hi = b.hi.cwiseMax(v);
    }
    return b;
  }
};

// Pixels whose rays can meet a shape inside `bounds` placed at X_CS: the rectangle around its eight projected
// corners. The projection of a convex set in front of the camera lies in the convex hull of its projected
// corners, so the rectangle is conservative. A box that reaches behind the image plane gets the whole image;
// one wholly behind the camera or wholly beyond max_depth (whose returns would be invalid anyway) gets none.
Rect screen_rect(const LocalBounds& bounds, const Eigen::Isometry3d& X_CS, const perception::CameraModel& cam) {
  constexpr double kNearPlane = 1e-6;  // m; corners nearer than this cannot be projected safely
  double z_min = std::numeric_limits<double>::infinity();
  double z_max = -z_min;
  double u_min = z_min, u_max = -z_min, v_min = z_min, v_max = -z_min;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) ? bounds.hi.x() : bounds.lo.x(), (k & 2) ? bounds.hi.y() : bounds.lo.y(),
                                 (k & 4) ? bounds.hi.z() : bounds.lo.z());
    const Eigen::Vector3d p_C = X_CS * corner;
    z_min = std::min(z_min, p_C.z());
    z_max = std::max(z_max, p_C.z());
    if (p_C.z() > kNearPlane) {
      const Eigen::Vector2d uv = cam.project(p_C);
      u_min = std::min(u_min, uv.x());
      u_max = std::max(u_max, uv.x());
      v_min = std::min(v_min, uv.y());
      v_max = std::max(v_max, uv.y());
    }
  }
  Rect r;
  r.z_min = z_min;
  if (z_max <= 0.0 || z_min > cam.max_depth) return r;
  if (z_min <= kNearPlane) return Rect{0, cam.width - 1, 0, cam.height - 1, z_min};
  // One pixel of margin: a pixel centre exactly on the rectangle's edge must not be lost to rounding.
  r.u0 = static_cast<int>(std::max(0.0, std::floor(u_min) - 1.0));
  r.u1 = static_cast<int>(std::min(cam.width - 1.0, std::ceil(u_max) + 1.0));
  r.v0 = static_cast<int>(std::max(0.0, std::floor(v_min) - 1.0));
  r.v1 = static_cast<int>(std::min(cam.height - 1.0, std::ceil(v_max) + 1.0));
  return r;
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

DepthNoise DepthNoise::none() {
  DepthNoise n;
  n.axial = false;
  n.dropout_fraction = 0.0;
  n.edge_dropout = false;
  n.max_incidence_rad = 0.5 * std::numbers::pi;
  return n;
}

double DepthNoise::sigma_m(double z_m, double theta_rad) const {
  const double grazing = 0.5 * std::numbers::pi - theta_rad;
  const double angle_term = theta_rad * theta_rad / (grazing * grazing);
  const double mm = c0_mm + c1_mm_per_m * z_m + c2_mm_per_m2 * z_m * z_m + c3_mm * z_m * std::sqrt(z_m) * angle_term;
  return 1e-3 * mm;
}

void DepthNoise::validate(const std::string& where, double min_depth_m, double max_depth_m) const {
  auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(where + "." + field + ": " + what);
  };
  for (auto [field, value] :
       {std::pair{"c0_mm", c0_mm}, {"c1_mm_per_m", c1_mm_per_m}, {"c2_mm_per_m2", c2_mm_per_m2}, {"c3_mm", c3_mm}}) {
    if (!std::isfinite(value)) fail(field, "not finite");
  }
  if (c3_mm < 0.0) fail("c3_mm", "must be >= 0 (got " + number(c3_mm) + ")");
  if (!(dropout_fraction >= 0.0 && dropout_fraction < 1.0)) {
    fail("dropout_fraction", "must lie in [0, 1) (got " + number(dropout_fraction) + ")");
  }
  if (!(std::isfinite(edge_jump_m) && edge_jump_m > 0.0)) {
    fail("edge_jump_m", "must be positive and finite (got " + number(edge_jump_m) + ")");
  }
  if (!(max_incidence_rad > 0.0 && max_incidence_rad <= 0.5 * std::numbers::pi)) {
    fail("max_incidence_rad", "must lie in (0, pi/2] (got " + number(max_incidence_rad) + ")");
  }
  if (axial) {
    // sigma is a quadratic in z plus a non-negative angle term: checking the facing-camera case on a fine grid
    // of the depth range catches a negative sigma (the grid bounds the quadratic's minimum to 1e-4 of the span).
    for (int i = 0; i <= 10000; ++i) {
      const double z = min_depth_m + (max_depth_m - min_depth_m) * i / 10000.0;
      if (sigma_m(z, 0.0) < 0.0) fail("c0_mm", "sigma_z is negative at " + number(z) + " m");
    }
  }
}

DepthCameraSim::DepthCameraSim(const perception::CameraModel& camera, const DepthNoise& noise)
    : camera_(camera), noise_(noise) {
  camera_.validate("depth camera");
  noise_.validate("depth camera: noise", camera_.min_depth, camera_.max_depth);
  ray_x_.resize(camera_.width);
  ray_y_.resize(camera_.height);
  for (int u = 0; u < camera_.width; ++u) ray_x_[u] = (u - camera_.cx) / camera_.fx;
  for (int v = 0; v < camera_.height; ++v) ray_y_[v] = (v - camera_.cy) / camera_.fy;
  const std::size_t n = static_cast<std::size_t>(camera_.width) * camera_.height;
  normal_dot_ray_.resize(n);
  sigma_.resize(n);
  edge_.resize(n);
}

RenderStats DepthCameraSim::render(std::span<const geometry::PlacedShape> shapes_W, const Eigen::Isometry3d& X_WC,
                                   std::uint64_t seed, std::vector<float>& depth_m) {
  validate_pose(X_WC, "depth camera: X_WC");
  for (std::size_t i = 0; i < shapes_W.size(); ++i) {
    // The message (an allocation) is only built for an invalid shape.
    if (!is_valid_shape(shapes_W[i])) validate_shape(shapes_W[i], "depth camera: shape[" + std::to_string(i) + "]");
  }
  const int w = camera_.width;
  depth_m.assign(static_cast<std::size_t>(w) * camera_.height, kNoHit);
  float* depth = depth_m.data();
  float* normal_dot_ray = normal_dot_ray_.data();

  // Front to back by the nearest depth a shape can have: a pixel already nearer than that skips the shape.
  RenderStats stats;
  const Eigen::Isometry3d X_CW = X_WC.inverse(Eigen::Isometry);
  order_.clear();
  for (std::size_t i = 0; i < shapes_W.size(); ++i) {
    const Eigen::Isometry3d X_CS = X_CW * shapes_W[i].X_WS;
    const Rect rect = screen_rect(std::visit(BoundsOf{}, shapes_W[i].shape), X_CS, camera_);
    if (!rect.empty()) order_.push_back({i, rect.u0, rect.u1, rect.v0, rect.v1, rect.z_min});
  }
  // Ties broken by index: the order, and so the image, does not depend on the sort algorithm.
  std::sort(order_.begin(), order_.end(), [](const DrawItem& a, const DrawItem& b) {
    return a.z_min < b.z_min || (a.z_min == b.z_min && a.shape < b.shape);
  });

  for (const DrawItem& item : order_) {
    const geometry::PlacedShape& placed = shapes_W[item.shape];
    const Rect rect{item.u0, item.u1, item.v0, item.v1, item.z_min};
    ++stats.shapes_drawn;
    stats.rays += rect.area();
    // Rounded down, so that the early-out never skips a hit the shape could still win.
    const float z_min = std::nextafter(static_cast<float>(rect.z_min), -kNoHit);
    // The ray through pixel (u, v) is d_C = (x_u, y_v, 1): its parameter t at a hit is the depth. In the
    // shape's frame it starts at o_S and runs along d_S = R_SC d_C = x_u R_SC.col(0) + y_v R_SC.col(1) +
    // R_SC.col(2), so a pixel costs three multiply-adds before the intersection itself.
    const Eigen::Isometry3d X_SC = (X_CW * placed.X_WS).inverse(Eigen::Isometry);
    const Eigen::Vector3d o = X_SC.translation();
    const Eigen::Vector3d ex = X_SC.linear().col(0);
    const Eigen::Vector3d ey = X_SC.linear().col(1);
    const Eigen::Vector3d ez = X_SC.linear().col(2);
    auto draw = [&](auto&& cast) {
      for (int v = rect.v0; v <= rect.v1; ++v) {
        const Eigen::Vector3d row = ey * ray_y_[v] + ez;
        const std::size_t row_start = static_cast<std::size_t>(v) * w;
        for (int u = rect.u0; u <= rect.u1; ++u) {
          const std::size_t i = row_start + u;
          if (depth[i] <= z_min) continue;  // a nearer surface is already there
          const Eigen::Vector3d d = row + ex * ray_x_[u];
          const std::optional<RayHit> hit = cast(d);
          if (hit && hit->t < depth[i]) {
            depth[i] = static_cast<float>(hit->t);
            normal_dot_ray[i] = static_cast<float>(std::abs(hit->normal.dot(d)));
          }
        }
      }
    };
    std::visit(
        [&](const auto& s) {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, geometry::Sphere>) {
            draw([&](const Eigen::Vector3d& d) { return detail::cast_ball(Eigen::Vector3d::Zero(), s.radius, o, d); });
          } else if constexpr (std::is_same_v<S, geometry::Capsule>) {
            const double h = 0.5 * s.length;
            draw([&](const Eigen::Vector3d& d) { return detail::cast_capsule(s.radius, h, o, d); });
          } else if constexpr (std::is_same_v<S, geometry::Cylinder>) {
            const double h = 0.5 * s.length;
            draw([&](const Eigen::Vector3d& d) { return detail::cast_cylinder(s.radius, h, o, d); });
          } else if constexpr (std::is_same_v<S, geometry::Box>) {
            const detail::FrontFaceBox box(s.half_extents, o);
            draw([&](const Eigen::Vector3d& d) { return box.cast(d); });
          } else {
            face_planes(s, planes_);
            const std::span<const Eigen::Vector4d> planes(planes_);
            draw([&](const Eigen::Vector3d& d) { return detail::cast_planes(planes, o, d); });
          }
        },
        placed.shape);
  }
  post_process(seed, depth_m, stats);
  return stats;
}

RenderStats DepthCameraSim::render(std::span<const geometry::PlacedShape> shapes_W, const Eigen::Isometry3d& X_WC,
                                   std::uint64_t seed, perception::DepthImage& image) {
  const RenderStats stats = render(shapes_W, X_WC, seed, metres_);
  to_millimetres(metres_, camera_.width, camera_.height, image);
  return stats;
}

void DepthCameraSim::post_process(std::uint64_t seed, std::vector<float>& depth_m, RenderStats& stats) {
  const int w = camera_.width;
  const int h = camera_.height;
  float* z = depth_m.data();
  const float min_depth = static_cast<float>(camera_.min_depth);
  const float max_depth = static_cast<float>(camera_.max_depth);

  // Flying pixels: a pixel whose 4-neighbour lies more than edge_jump_m nearer or farther (or shows no surface
  // at all) straddles a depth edge. Judged on the exact depths, before anything is invalidated.
  if (noise_.edge_dropout) {
    const float jump = static_cast<float>(noise_.edge_jump_m);
    auto differs = [&](float a, float b) { return !(std::abs(a - b) <= jump); };  // true for an infinite b
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        const float zc = z[i];
        edge_[i] = std::isfinite(zc) && ((u > 0 && differs(zc, z[i - 1])) || (u + 1 < w && differs(zc, z[i + 1])) ||
                                         (v > 0 && differs(zc, z[i - w])) || (v + 1 < h && differs(zc, z[i + w])));
      }
    }
  }

  // Pass 1, no randomness: range, edge and grazing checks, and each surviving pixel's sigma (m). A pixel that
  // survives is a candidate for the random part, marked by sigma >= 0 (sigma_ < 0 marks an invalid pixel).
  const AngleFactor& angle = angle_factor();
  const bool grazing_limit = noise_.max_incidence_rad < 0.5 * std::numbers::pi;
  const double cos_max_incidence = std::cos(noise_.max_incidence_rad);
  const bool axial = noise_.axial;
  const bool edge_dropout = noise_.edge_dropout;
  const double c0 = 1e-3 * noise_.c0_mm;
  const double c1 = 1e-3 * noise_.c1_mm_per_m;
  const double c2 = 1e-3 * noise_.c2_mm_per_m2;
  const double c3 = 1e-3 * noise_.c3_mm;
  float* sigma = sigma_.data();
  int candidates = 0;
  for (int v = 0; v < h; ++v) {
    const double y2 = ray_y_[v] * ray_y_[v];
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const float zc = z[i];
      sigma[i] = -1.0f;
      if (!(zc >= min_depth && zc <= max_depth)) {  // no hit, inside a shape, or out of range
        z[i] = kInvalid;
        continue;
      }
      if (edge_dropout && edge_[i]) {
        z[i] = kInvalid;
        ++stats.dropped_pixels;
        continue;
      }
      if (!grazing_limit && !axial) {
        sigma[i] = 0.0f;
        ++candidates;
        continue;
      }
      // cos(incidence) = |n . d| / |d| with d = (x_u, y_v, 1).
      const double cos_incidence = normal_dot_ray_[i] / std::sqrt(1.0 + ray_x_[u] * ray_x_[u] + y2);
      if (grazing_limit && cos_incidence < cos_max_incidence) {
        z[i] = kInvalid;
        ++stats.dropped_pixels;
        continue;
      }
      const double zd = zc;
      sigma[i] =
          axial ? static_cast<float>(c0 + zd * (c1 + c2 * zd) + c3 * zd * std::sqrt(zd) * angle(cos_incidence)) : 0.0f;
      ++candidates;
    }
  }

  // Pass 2, in row-major order over the candidates: random dropout, then the axial Gaussian noise.
  // Random dropout is i.i.d. Bernoulli(p), drawn as geometric gaps between dropped pixels,
  // P(gap = k) = (1 - p)^k p, k = floor(ln U / ln(1 - p)): one draw per dropped pixel, not one per pixel.
  std::mt19937_64 rng(seed);
  NormalSource gauss(rng);
  const bool random_dropout = noise_.dropout_fraction > 0.0;
  const double inv_log_keep = random_dropout ? 1.0 / std::log1p(-noise_.dropout_fraction) : 0.0;
  auto next_gap = [&]() -> std::uint64_t {
    const double gap = std::floor(std::log(1.0 - uniform53(rng())) * inv_log_keep);  // U in (0, 1]
    return gap < 1e18 ? static_cast<std::uint64_t>(gap) : std::numeric_limits<std::uint64_t>::max();
  };
  std::uint64_t until_dropout = random_dropout ? next_gap() : std::numeric_limits<std::uint64_t>::max();
  const std::size_t n = static_cast<std::size_t>(w) * h;
  int valid = 0;
  for (std::size_t i = 0; i < n && (axial || random_dropout); ++i) {
    if (sigma[i] < 0.0f) continue;
    if (until_dropout == 0) {
      until_dropout = next_gap();
      z[i] = kInvalid;
      ++stats.dropped_pixels;
      continue;
    }
    if (random_dropout) --until_dropout;
    if (axial) {
      const float noisy = static_cast<float>(z[i] + sigma[i] * gauss());
      if (!(noisy >= min_depth && noisy <= max_depth)) {
        z[i] = kInvalid;
        ++stats.dropped_pixels;
        continue;
      }
      z[i] = noisy;
    }
    ++valid;
  }
  stats.valid_pixels = (axial || random_dropout) ? valid : candidates;
}

void to_millimetres(std::span<const float> depth_m, int width, int height, perception::DepthImage& image) {
  if (width < 0 || height < 0 || depth_m.size() != static_cast<std::size_t>(width) * height) {
    throw InputError("to_millimetres: " + std::to_string(depth_m.size()) + " depths for a " + std::to_string(width) +
                     " x " + std::to_string(height) + " image");
  }
  image.width = width;
  image.height = height;
  image.metres_per_unit = 0.001;
  image.pixels.resize(depth_m.size());
  for (std::size_t i = 0; i < depth_m.size(); ++i) {
    const float z = depth_m[i];
    if (!std::isfinite(z)) {
      image.pixels[i] = 0;
      continue;
    }
    const double mm = std::round(1000.0 * static_cast<double>(z));  // half away from zero, any rounding mode
    image.pixels[i] = static_cast<std::uint16_t>(std::clamp(mm, 1.0, 65535.0));
  }
}

std::uint64_t frame_seed(std::uint64_t run_seed, std::uint64_t frame_index) {
  std::uint64_t x = run_seed + 0x9E3779B97F4A7C15ull * (frame_index + 1);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace veer::sim
