// Stage 1: closest distance between the padded link shapes and the obstacle hulls.
//
// Broad phase: each padded link shape lies in a ball about its frame origin (radius from the robot
// layer) and in a capsule about its axis, each hull in its vertex bounding box and in a ball, so
// |ball centre - box| - radius and |axis segment - hull ball centre| - capsule radius - ball radius
// (minus the margins) are lower bounds of the pair's distance; the larger one is used. Pairs are visited in increasing
// bound (insertion sort: the order changes little from frame to frame) and a pair whose bound cannot beat the best
// distance so far is skipped; GJK runs with that best distance as cutoff, so a pair that loses stops after a few
// iterations. Warm start: one geometry::DistanceCache per (shape, obstacle slot).
#include "veer/collision/distance_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <variant>

#include "link_support.hpp"
#include "veer/assert.hpp"

namespace veer::collision {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Enclosing capsule of a padded shape (segment along local z): exact for cylinders and capsules
// (every point of a cylinder is within its radius of its axis segment), a ball otherwise.
struct CapsuleOf {
  double padding;
  std::pair<double, double> operator()(const geometry::Cylinder& c) const {
    return {0.5 * c.length, c.radius + padding};
  }
  std::pair<double, double> operator()(const geometry::Capsule& c) const {
    return {0.5 * c.length, c.radius + padding};
  }
  template <class S>
  std::pair<double, double> operator()(const S& s) const {
    return {0.0, robot::bounding_radius(geometry::Shape(s)) + padding};
  }
};

// Distance from point p to the box [lo, hi].
double point_box_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.norm();
}

}  // namespace

const char* to_string(MonitorStatus status) {
  switch (status) {
    case MonitorStatus::kOk:
      return "ok";
    case MonitorStatus::kNoObstacles:
      return "no_obstacles";
    case MonitorStatus::kNoObstacleData:
      return "no_obstacle_data";
    case MonitorStatus::kInvalidInput:
      return "invalid_input";
  }
  return "?";
}

DistanceMonitor::DistanceMonitor(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                                 MonitorOptions options)
    : DistanceMonitor(robot::RobotDescription::make(chain, model, "distance monitor"), options) {}

DistanceMonitor::DistanceMonitor(robot::RobotDescriptionPtr robot, MonitorOptions options)
    : robot_(std::move(robot)), options_(options) {
  VEER_DEMAND(robot_ != nullptr, "a distance monitor needs a robot description");
  link_count_ = robot_->chain().link_count();
  shape_count_ = static_cast<int>(robot_->collision().shapes.size());
  for (const auto& s : robot_->collision().shapes) {
    shape_radius_.push_back(robot::bounding_radius(s.shape) + s.padding);
    const auto [half_length, radius] = std::visit(CapsuleOf{s.padding}, s.shape);
    shape_segment_.push_back({half_length, radius});
  }
  poses_.resize(robot_->chain());
  X_WS_.assign(shape_count_, Eigen::Isometry3d::Identity());
  link_distance_.assign(link_count_, kInf);
  result_.link_distance = link_distance_;
}

void DistanceMonitor::reset_caches() {
  for (auto& c : caches_) {
    c.count = 0;
    c.hint_a = -1;
    c.hint_b = -1;
  }
}

void DistanceMonitor::clear_obstacles() {
  set_ = nullptr;
  obstacle_count_ = 0;
}

void DistanceMonitor::set_obstacles(const perception::ObstacleSet& set) {
  set_ = &set;
  obstacle_count_ = perception::usable(set.status) ? static_cast<int>(set.obstacles.size()) : 0;
  if (obstacle_count_ > cache_stride_) {
    // Growing the per-pair storage (warm-up only): caches restart cold.
    const int stride = std::max(obstacle_count_, 2 * cache_stride_);
    caches_.clear();  // the new caches are default-constructed: count 0, no hints
    caches_.resize(static_cast<std::size_t>(shape_count_) * stride);
    seen_hulls_.resize(stride);
    bounds_.resize(stride);
    order_.reserve(static_cast<std::size_t>(shape_count_) * stride);
    pair_bound_.reserve(static_cast<std::size_t>(shape_count_) * stride);
    for (auto& h : seen_hulls_) h.clear();
    cache_stride_ = stride;
  }
  for (int o = 0; o < obstacle_count_; ++o) {
    const auto vertices = set.obstacles[o].hull_W.vertices();
    auto& seen = seen_hulls_[o];
    const bool same = seen.size() == vertices.size() && std::equal(vertices.begin(), vertices.end(), seen.begin());
    if (!same) {
      // A cached simplex names support points of the old hull; keep only the vertex hint (any
      // start vertex is valid for the hill climb).
      for (int s = 0; s < shape_count_; ++s) caches_[static_cast<std::size_t>(s) * cache_stride_ + o].count = 0;
      seen.assign(vertices.begin(), vertices.end());
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf);
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-kInf);
    for (const auto& v : vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    double radius_sq = 0.0;
    for (const auto& v : vertices) radius_sq = std::max(radius_sq, (v - centre).squaredNorm());
    bounds_[o] = {lo, hi, centre, std::sqrt(radius_sq)};
  }
}

void DistanceMonitor::fail(MonitorStatus status) {
  result_ = MonitorResult{};
  result_.status = status;
  result_.distance = status == MonitorStatus::kNoObstacles ? kInf : -kInf;
  std::fill(link_distance_.begin(), link_distance_.end(), result_.distance);
  result_.link_distance = link_distance_;
}

const MonitorResult& DistanceMonitor::measure(std::span<const double> q, const MeasureRequest& request) {
  if (robot::forward_kinematics(robot_->chain(), q, poses_) != robot::KinematicsStatus::kOk) {
    fail(MonitorStatus::kInvalidInput);
    return result_;
  }
  return measure(poses_, request);
}

const MonitorResult& DistanceMonitor::measure(const robot::LinkPoses& poses, const MeasureRequest& request) {
  if (set_ == nullptr || !perception::usable(set_->status)) {
    fail(MonitorStatus::kNoObstacleData);
    return result_;
  }
  if (static_cast<int>(poses.X_WL.size()) != link_count_ ||
      robot::shape_poses(robot_->collision(), poses, X_WS_) != robot::KinematicsStatus::kOk) {
    fail(MonitorStatus::kInvalidInput);
    return result_;
  }
  for (const auto& X : X_WS_) {
    if (!X.matrix().allFinite()) {
      fail(MonitorStatus::kInvalidInput);
      return result_;
    }
  }
  const bool shifts_fit =
      request.obstacle_shifts_W.empty() || static_cast<int>(request.obstacle_shifts_W.size()) == obstacle_count_;
  const bool cutoffs_fit =
      request.link_cutoff_m.empty() || static_cast<int>(request.link_cutoff_m.size()) == link_count_;
  if (!shifts_fit || !cutoffs_fit || !std::isfinite(request.obstacle_margin_m) || request.obstacle_margin_m < 0.0 ||
      !request.obstacle_shift_W.allFinite()) {
    fail(MonitorStatus::kInvalidInput);
    return result_;
  }
  if (obstacle_count_ == 0) {
    fail(MonitorStatus::kNoObstacles);
    return result_;
  }

  const double hull_margin = set_->hull_margin_m + request.obstacle_margin_m;
  auto shift_of = [&](int o) -> Eigen::Vector3d {
    return request.obstacle_shifts_W.empty() ? request.obstacle_shift_W
                                             : Eigen::Vector3d(request.obstacle_shift_W + request.obstacle_shifts_W[o]);
  };

  // Broad phase: a lower bound per pair, shape by shape (the shape's world axis and origin once,
  // each obstacle's shifted volumes from the set), then sorted by insertion from last call's order.
  const int pairs = shape_count_ * obstacle_count_;
  if (static_cast<int>(order_.size()) != pairs) {
    order_.clear();
    for (int p = 0; p < pairs; ++p) order_.push_back({0.0, p, p / obstacle_count_, p % obstacle_count_});
  }
  pair_bound_.resize(pairs);  // capacity reserved in set_obstacles(): no allocation
  for (int s = 0; s < shape_count_; ++s) {
    const Eigen::Vector3d p_WS = X_WS_[s].translation();
    const Eigen::Vector3d axis_W = X_WS_[s].linear().col(2);
    const double h = shape_segment_[s].half_length;
    const double ball_radius = shape_radius_[s] + hull_margin;
    const double capsule_radius = shape_segment_[s].radius + hull_margin;
    double* bound = pair_bound_.data() + static_cast<std::size_t>(s) * obstacle_count_;
    for (int o = 0; o < obstacle_count_; ++o) {
      const ObstacleBound& b = bounds_[o];
      // In the obstacle's frame (shifted): the shape origin against the box, the shape's axis
      // segment against the ball.
      const Eigen::Vector3d p = p_WS - shift_of(o);
      const double by_ball = point_box_distance(p, b.lo, b.hi) - ball_radius;
      const Eigen::Vector3d to_centre = b.centre - p;
      const double along = std::clamp(to_centre.dot(axis_W), -h, h);
      const double by_capsule = (to_centre - along * axis_W).norm() - capsule_radius - b.radius;
      bound[o] = std::max(by_ball, by_capsule);
    }
  }
  for (auto& entry : order_) entry.lower_bound = pair_bound_[entry.pair];
  for (std::size_t i = 1; i < order_.size(); ++i) {
    const PairOrder e = order_[i];
    std::size_t j = i;
    while (j > 0 && order_[j - 1].lower_bound > e.lower_bound) {
      order_[j] = order_[j - 1];
      --j;
    }
    order_[j] = e;
  }

  MonitorResult r;
  r.status = MonitorStatus::kOk;
  r.distance = kInf;
  r.pairs = pairs;
  std::fill(link_distance_.begin(), link_distance_.end(), kInf);
  geometry::DistanceOptions gjk = options_.gjk;
  const std::vector<robot::LinkShape>& shapes = robot_->collision().shapes;
  for (const auto& entry : order_) {
    const int s = entry.shape;
    const int o = entry.obstacle;
    const int link = shapes[s].link;
    double& link_best = link_distance_[link];
    const double to_beat = request.per_link ? link_best : r.distance;
    // Sorted: in the overall mode no later pair can beat the best either.
    if (entry.lower_bound >= to_beat) {
      if (request.per_link) continue;
      break;
    }
    const double cutoff =
        std::min(to_beat, request.per_link ? (request.link_cutoff_m.empty() ? kInf : request.link_cutoff_m[link])
                                           : request.cutoff_m);
    double value = entry.lower_bound;
    bool exact = false;
    geometry::DistanceResult d;
    bool ran = false;
    if (entry.lower_bound <= cutoff) {
      gjk.cutoff = cutoff;
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.translation() = shift_of(o);
      d = detail::link_hull_distance(shapes[s], X_WS_[s], set_->obstacles[o].hull_W, hull_margin, X_WB, gjk,
                                     caches_[static_cast<std::size_t>(s) * cache_stride_ + o]);
      ran = true;
      ++r.narrow_phase;
      r.gjk_iterations += d.iterations + d.penetration_iterations;
      value = detail::safe_distance_value(d);
      exact = d.status == geometry::DistanceStatus::kSeparated || d.status == geometry::DistanceStatus::kTouching ||
              d.status == geometry::DistanceStatus::kPenetrating;
    }
    link_best = std::min(link_best, value);
    if (value < r.distance) {
      r.distance = value;
      r.shape = s;
      r.link = link;
      r.obstacle = o;
      r.exact = exact;
      if (ran) {
        r.p_WA = d.p_WA;
        r.p_WB = d.p_WB;
        r.normal_W = d.normal_W;
      } else {
        // No narrow phase: the witnesses of the bound, the shape origin and its nearest box point.
        const Eigen::Vector3d shift = shift_of(o);
        r.p_WA = X_WS_[s].translation();
        r.p_WB = r.p_WA.cwiseMax(bounds_[o].lo + shift).cwiseMin(bounds_[o].hi + shift);
        const Eigen::Vector3d n = r.p_WB - r.p_WA;
        r.normal_W = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ();
      }
    }
  }
  // Per-link values are lower bounds only where every pair of the link was visited.
  r.link_distance = request.per_link ? std::span<const double>(link_distance_) : std::span<const double>{};
  result_ = r;
  return result_;
}

}  // namespace veer::collision
