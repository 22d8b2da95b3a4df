// Stage 2: discrete collision detection along the rest of the path.
//
// Adaptive steps by conservative advancement (Schwarzer, Saha, Latombe, IEEE T-RO 2005): at a
// sample q with clearance c_k of link k (distance of its padded shapes to the obstacles grown by
// the required clearance), robot::MotionBound gives, for the direction of the segment, the largest
// step h such that no point of link k moves farther than c_k - epsilon while the arm goes from q
// to q + h dir. Every point of the link stays outside the grown obstacles over the whole step, so
// the path up to the next sample is proven free: nothing can slip between samples. The hull
// clearance is a lower bound of the voxel clearance (the hull contains the voxel cubes), so the
// proof covers the voxels too. See docs/collision.md for the full argument and the time-aware case.
#include "veer/collision/path_checker.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "veer/assert.hpp"

namespace veer::collision {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Clearances are capped before they set a step so that the closed forms stay finite.
constexpr double kMaxClearance = 100.0;

}  // namespace

const char* to_string(PathStatus status) {
  switch (status) {
    case PathStatus::kFree:
      return "free";
    case PathStatus::kCollision:
      return "collision";
    case PathStatus::kCheckLimit:
      return "check_limit";
    case PathStatus::kNoObstacleData:
      return "no_obstacle_data";
    case PathStatus::kInvalidInput:
      return "invalid_input";
  }
  return "?";
}

const char* to_string(CollisionSource source) {
  switch (source) {
    case CollisionSource::kNone:
      return "none";
    case CollisionSource::kHull:
      return "hull";
    case CollisionSource::kOctree:
      return "octree";
    case CollisionSource::kMinStep:
      return "min_step";
  }
  return "?";
}

struct PathChecker::Query {
  const PathCheckOptions& options;
  const TimeAware* time_aware;
  const perception::ObstacleSet& obstacles;
  bool adaptive;
  bool octree;
  double obstacle_speed;  // m/s: fastest obstacle plus the growth of its uncertainty (time-aware)
};

PathChecker::PathChecker(const robot::KinematicChain& chain, const robot::CollisionModel& model)
    : PathChecker(robot::RobotDescription::make(chain, model, "path checker")) {}

PathChecker::PathChecker(robot::RobotDescriptionPtr robot)
    : robot_((VEER_DEMAND(robot != nullptr, "a path checker needs a robot description"), std::move(robot))),
      bound_(&robot_->motion_bound()),
      monitor_(robot_),
      octree_(robot_),
      dof_(robot_->dof()),
      poses_(robot_->chain()),
      q_(Eigen::VectorXd::Zero(dof_)),
      dir_(Eigen::VectorXd::Zero(dof_)),
      probe_(Eigen::VectorXd::Zero(dof_)),
      cutoff_(robot_->chain().link_count(), kInf),
      clearance_(robot_->chain().link_count(), kInf),
      step_clearance_(robot_->chain().link_count(), kInf) {
  result_.profile.reserve(1024);
}

bool PathChecker::valid(std::span<const Eigen::VectorXd> waypoints, const PathPosition& start,
                        const PathCheckOptions& o, const perception::ObstacleSet& obstacles,
                        const TimeAware* time_aware) const {
  if (waypoints.empty()) return false;
  for (const auto& w : waypoints) {
    if (w.size() != dof_ || !w.allFinite()) return false;
  }
  const int segments = std::max(1, static_cast<int>(waypoints.size()) - 1);
  if (start.segment < 0 || start.segment >= segments || !(start.t >= 0.0 && start.t <= 1.0)) return false;
  auto non_negative = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!non_negative(o.required_clearance_m) || !non_negative(o.epsilon_m) || !(o.min_step > 0.0) ||
      !std::isfinite(o.min_step) || !(o.fixed_step > 0.0) || !std::isfinite(o.fixed_step) || o.max_checks < 1) {
    return false;
  }
  if (time_aware != nullptr) {
    const auto& ta = *time_aware;
    if (!ta.arrival_time || !std::isfinite(ta.now_s) || !non_negative(ta.uncertainty_m) ||
        !non_negative(ta.uncertainty_growth_mps)) {
      return false;
    }
    const std::size_t n = ta.velocity_W.size();
    if (n != 1 && n != obstacles.obstacles.size() && !(n == 0 && obstacles.obstacles.empty())) return false;
    for (const auto& v : ta.velocity_W) {
      if (!v.allFinite()) return false;
    }
  }
  return true;
}

void PathChecker::declare(PathStatus status, CollisionSource source, const PathPosition& position, double s, int link,
                          int obstacle) {
  result_.status = status;
  result_.source = source;
  result_.collision = position;
  result_.collision_s = s;
  result_.link = link;
  result_.obstacle = obstacle;
}

bool PathChecker::check_sample(const Query& query, const PathPosition& position, double s,
                               const Eigen::VectorXd& segment_end) {
  ++result_.checks;
  const PathCheckOptions& o = query.options;
  robot::forward_kinematics(robot_->chain(), std::span<const double>(q_.data(), dof_), poses_);

  // Where the obstacles are when the arm gets here, and how much they are grown.
  double margin = o.required_clearance_m;
  Eigen::Vector3d common_shift = Eigen::Vector3d::Zero();
  MeasureRequest request;
  double look_ahead = 0.0;
  if (query.time_aware != nullptr) {
    const TimeAware& ta = *query.time_aware;
    look_ahead = std::max(0.0, ta.arrival_time(position) - ta.now_s);
    margin += ta.uncertainty_m + ta.uncertainty_growth_mps * look_ahead;
    if (ta.velocity_W.size() == 1) {
      common_shift = ta.velocity_W[0] * look_ahead;
    } else {
      for (std::size_t k = 0; k < shifts_.size(); ++k) shifts_[k] = ta.velocity_W[k] * look_ahead;
      request.obstacle_shifts_W = shifts_;
    }
  }
  request.obstacle_margin_m = margin;
  request.obstacle_shift_W = common_shift;
  if (query.adaptive) {
    // A link's clearance needs to be exact only up to what lets the step reach the segment's end.
    request.per_link = true;
    const double ahead = query.time_aware != nullptr
                             ? query.obstacle_speed * (query.time_aware->arrival_time({position.segment, 1.0}) -
                                                       query.time_aware->arrival_time(position))
                             : 0.0;
    for (int k = 0; k < robot_->chain().link_count(); ++k) {
      // The uniform bound (cheap, >= the bound at q) keeps the cutoff on the safe side.
      cutoff_[k] = bound_->link_bound(k, std::span<const double>(q_.data(), dof_),
                                      std::span<const double>(segment_end.data(), dof_)) +
                   std::max(0.0, ahead) + 2.0 * o.epsilon_m;
    }
    request.link_cutoff_m = cutoff_;
  } else {
    request.cutoff_m = o.epsilon_m;  // a yes/no check: stop each pair once it is proven apart
  }
  const MonitorResult& r = monitor_.measure(poses_, request);
  double c = r.distance;
  if (r.status == MonitorStatus::kNoObstacles) {
    std::fill(clearance_.begin(), clearance_.end(), kInf);
    c = kInf;
  } else if (r.status != MonitorStatus::kOk) {
    declare(PathStatus::kInvalidInput, CollisionSource::kNone, position, s, -1, -1);
    return false;
  } else if (query.adaptive) {
    std::copy(r.link_distance.begin(), r.link_distance.end(), clearance_.begin());
  }

  if (c <= o.epsilon_m) {
    if (!query.octree) {
      declare(PathStatus::kCollision, CollisionSource::kHull, position, s, r.link, r.obstacle);
      result_.min_clearance_m = std::min(result_.min_clearance_m, c);
      return false;
    }
    // The hull is in contact: the exact voxels decide.
    ++result_.octree_checks;
    const std::span<const Eigen::Isometry3d> X_WS = monitor_.shape_poses();
    const OctreeHit hit = octree_.collide(X_WS, margin, common_shift);
    if (hit.hit) {
      declare(PathStatus::kCollision, CollisionSource::kOctree, position, s, robot_->collision().shapes[hit.shape].link,
              r.obstacle);
      result_.min_clearance_m = std::min(result_.min_clearance_m, std::min(c, 0.0));
      return false;
    }
    // The voxels are clear of the grown link shapes (the hull is larger than the voxels here): the
    // distance to the voxels is the clearance of the links whose hull clearance was in contact.
    c = kInf;
    for (int k = 0; k < robot_->chain().link_count(); ++k) {
      if (!query.adaptive) break;
      if (clearance_[k] > o.epsilon_m) continue;
      double voxel = kInf;
      for (std::size_t sh = 0; sh < robot_->collision().shapes.size(); ++sh) {
        if (robot_->collision().shapes[sh].link != k) continue;
        voxel = std::min(voxel, octree_.distance(static_cast<int>(sh), X_WS[sh], common_shift) - margin);
      }
      clearance_[k] = voxel;
    }
    if (query.adaptive) c = *std::min_element(clearance_.begin(), clearance_.end());
    if (!query.adaptive) c = 0.0;
  }
  result_.min_clearance_m = std::min(result_.min_clearance_m, c);
  if (o.record_profile) result_.profile.push_back({position, s, c});
  return true;
}

double PathChecker::adaptive_step(const Query& query, const PathPosition& position, double segment_length, double u) {
  const double eps = query.options.epsilon_m;
  const std::span<const double> q(q_.data(), dof_);
  const std::span<const double> dir(dir_.data(), dof_);
  auto step_for = [&](double obstacle_travel) {
    for (std::size_t k = 0; k < clearance_.size(); ++k) {
      step_clearance_[k] = std::min(kMaxClearance, clearance_[k] - eps - obstacle_travel);
    }
    return bound_->max_step(poses_, q, dir, step_clearance_);
  };
  double h = step_for(0.0);
  if (query.time_aware == nullptr || query.obstacle_speed == 0.0) return h;
  // Moving obstacles: the obstacles may close in by speed x (arrival time difference) during the
  // step, so the step must satisfy bound(h) + travel(h) <= c. travel grows with h (arrival times
  // are non-decreasing), so shrinking the clearance by the travel of a longer step is safe.
  const TimeAware& ta = *query.time_aware;
  const double t_here = ta.arrival_time(position);
  auto travel = [&](double step) {
    const double u_next = std::min(segment_length, u + step);
    const PathPosition next{position.segment, segment_length > 0.0 ? u_next / segment_length : 1.0};
    return query.obstacle_speed * std::max(0.0, ta.arrival_time(next) - t_here);
  };
  double c_min = kInf;
  for (double c : clearance_) c_min = std::min(c_min, c);
  double probe = h;
  for (int k = 0; k < 40; ++k) {
    const double o = travel(probe);
    if (o < c_min - eps) return std::min(probe, step_for(o));
    probe *= 0.5;  // the obstacle alone would use up the clearance: try a shorter step
  }
  return 0.0;
}

const PathCheckResult& PathChecker::check(std::span<const Eigen::VectorXd> waypoints, const PathPosition& start,
                                          const perception::ObstacleSet& obstacles, const PathCheckOptions& options,
                                          const TimeAware* time_aware) {
  const auto started = std::chrono::steady_clock::now();
  result_.status = PathStatus::kFree;
  result_.collision = start;
  result_.collision_s = 0.0;
  result_.link = -1;
  result_.obstacle = -1;
  result_.source = CollisionSource::kNone;
  result_.min_clearance_m = kInf;
  result_.checked_s = 0.0;
  result_.checks = 0;
  result_.octree_checks = 0;
  result_.profile.clear();
  auto finish = [&]() -> const PathCheckResult& {
    result_.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result_;
  };
  if (!valid(waypoints, start, options, obstacles, time_aware)) {
    declare(PathStatus::kInvalidInput, CollisionSource::kNone, start, 0.0, -1, -1);
    return finish();
  }
  if (!perception::usable(obstacles.status)) {
    declare(PathStatus::kNoObstacleData, CollisionSource::kNone, start, 0.0, -1, -1);
    return finish();
  }
  monitor_.set_obstacles(obstacles);
  shifts_.resize(obstacles.obstacles.size());

  double speed = 0.0;
  bool common_velocity = true;
  if (time_aware != nullptr) {
    for (const auto& v : time_aware->velocity_W) speed = std::max(speed, v.norm());
    speed += time_aware->uncertainty_growth_mps;
    common_velocity = time_aware->velocity_W.size() <= 1;
  }
  // The octree holds every obstacle's voxels in one tree, so it can only follow a common motion.
  const bool octree = options.use_octree && !obstacles.voxels.empty() && common_velocity;
  if (octree) octree_.set_octree(obstacles.octree());
  const Query query{options, time_aware, obstacles, options.method == StepMethod::kAdaptive, octree, speed};

  const int segments = std::max(1, static_cast<int>(waypoints.size()) - 1);
  double s = 0.0;  // arc length from the start position
  bool checked_here = false;
  for (int seg = start.segment; seg < segments; ++seg) {
    const Eigen::VectorXd& a = waypoints[seg];
    const Eigen::VectorXd& b = waypoints.size() == 1 ? waypoints[0] : waypoints[seg + 1];
    const double length = (b - a).norm();
    if (length > 0.0) dir_ = (b - a) / length;
    double u = seg == start.segment ? start.t * length : 0.0;
    for (;;) {
      const PathPosition position{seg, length > 0.0 ? u / length : 1.0};
      if (!checked_here) {
        if (result_.checks >= options.max_checks) {
          declare(PathStatus::kCheckLimit, CollisionSource::kNone, position, s, -1, -1);
          return finish();
        }
        if (u >= length) {
          q_ = b;  // waypoints exactly
        } else {
          q_ = a + (u / length) * (b - a);
        }
        // A sample at a waypoint is reused for the next segment (below): its clearances, exact only up to a
        // cutoff set by the motion still to come, must be good for that segment's motion, not for none.
        const bool at_waypoint = u >= length && seg + 1 < segments;
        if (!check_sample(query, position, s, at_waypoint ? waypoints[seg + 2] : b)) return finish();
      }
      checked_here = false;
      result_.checked_s = s;
      if (u >= length) break;
      double h = options.fixed_step;
      if (query.adaptive) {
        h = adaptive_step(query, position, length, u);
        // The last stretch of a segment needs only its own length, not a whole minimum step.
        if (!(h >= std::min(options.min_step, length - u))) {
          int link = -1;
          double c = kInf;
          for (int k = 0; k < static_cast<int>(clearance_.size()); ++k) {
            if (clearance_[k] < c) {
              c = clearance_[k];
              link = k;
            }
          }
          declare(PathStatus::kCollision, CollisionSource::kMinStep, position, s, link, -1);
          return finish();
        }
      }
      const double u_next = std::min(length, u + h);
      s += u_next - u;
      u = u_next;
    }
    // The next segment starts at this waypoint, already checked: only the direction changes.
    checked_here = true;
  }
  result_.checked_s = s;
  return finish();
}

}  // namespace veer::collision
