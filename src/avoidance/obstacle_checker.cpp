#include "veer/avoidance/obstacle_checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "veer/assert.hpp"

namespace veer::avoidance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::span<const double> values(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return {q.data(), static_cast<std::size_t>(q.size())};
}

// The request with its clearances in range: margin >= 0, dynamic >= -margin, static >= 0.
CheckRequest normalised(CheckRequest r) {
  r.obstacle_margin_m = std::max(0.0, r.obstacle_margin_m);
  r.dynamic_clearance_m = std::max(-r.obstacle_margin_m, r.dynamic_clearance_m);
  r.static_clearance_m = std::max(0.0, r.static_clearance_m);
  return r;
}

}  // namespace

ObstacleChecker::ObstacleChecker(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                                 perception::ObstacleSet static_scene)
    : ObstacleChecker(robot::RobotDescription::make(chain, model, "obstacle checker"), std::move(static_scene)) {}

ObstacleChecker::ObstacleChecker(robot::RobotDescriptionPtr robot, perception::ObstacleSet static_scene)
    : robot_((VEER_DEMAND(robot != nullptr, "an obstacle checker needs a robot description"), std::move(robot))),
      static_scene_(std::move(static_scene)),
      static_monitor_(robot_),
      static_paths_(robot_) {
  static_monitor_.set_obstacles(static_scene_);
  slots_.reserve(kObstacleSlots);
  for (int i = 0; i < kObstacleSlots; ++i) {
    slots_.push_back(Slot{nullptr, 0, collision::DistanceMonitor(robot_), collision::PathChecker(robot_)});
  }
  for (auto& q : segment_) q.resize(robot_->dof());
}

ObstacleQuery ObstacleChecker::query(const CheckRequest& request) {
  if (request.obstacles == nullptr) return ObstacleQuery(*this, request, -1);
  // The slot already used with this set, else the least recently used one.
  int chosen = 0;
  for (int i = 0; i < kObstacleSlots; ++i) {
    if (slots_[i].set == request.obstacles) {
      chosen = i;
      break;
    }
    if (slots_[i].last_used < slots_[chosen].last_used) chosen = i;
  }
  Slot& slot = slots_[chosen];
  slot.set = request.obstacles;
  slot.last_used = ++uses_;
  slot.monitor.set_obstacles(*request.obstacles);
  return ObstacleQuery(*this, request, chosen);
}

bool ObstacleChecker::fits(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return q.size() == robot_->dof() && q.allFinite() && robot_->chain().within_limits(values(q));
}

double ObstacleChecker::static_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (static_scene_.obstacles.empty()) return kInf;
  if (q.size() != robot_->dof() || !q.allFinite()) return -kInf;
  return static_monitor_.measure(values(q)).distance;
}

double ObstacleChecker::proven_length(collision::PathChecker& checker, const perception::ObstacleSet& set,
                                      double clearance, bool octree, int max_checks, bool& complete) const {
  collision::PathCheckOptions options;
  options.required_clearance_m = clearance;
  options.use_octree = octree;
  options.max_checks = max_checks;
  options.record_profile = false;
  const collision::PathCheckResult& r = checker.check(segment_, collision::PathPosition{0, 0.0}, set, options);
  complete = r.status == collision::PathStatus::kFree;
  return complete ? kInf : r.checked_s;
}

ObstacleQuery::ObstacleQuery(ObstacleChecker& owner, const CheckRequest& request, int slot)
    : owner_(&owner), request_(normalised(request)), slot_(slot) {}

double ObstacleQuery::dynamic_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  ++owner_->state_queries_;
  if (slot_ < 0 || q.size() != owner_->robot_->dof() || !q.allFinite()) return -kInf;
  collision::MeasureRequest request;
  request.obstacle_margin_m = request_.obstacle_margin_m;
  return owner_->slots_[slot_].monitor.measure(values(q), request).distance;
}

double ObstacleQuery::static_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return owner_->static_clearance(q);
}

double ObstacleQuery::clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const { return dynamic_clearance(q); }

bool ObstacleQuery::is_valid(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (!owner_->fits(q)) return false;
  // Not `<`: a NaN clearance must make the state invalid.
  if (!(dynamic_clearance(q) >= request_.dynamic_clearance_m)) return false;
  return static_clearance(q) >= request_.static_clearance_m;
}

double ObstacleQuery::valid_fraction(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                     const Eigen::Ref<const Eigen::VectorXd>& q_b) const {
  ObstacleChecker& o = *owner_;
  ++o.motion_queries_;
  if (slot_ < 0 || !o.fits(q_a) || !o.fits(q_b)) return 0.0;
  const perception::ObstacleSet& set = *request_.obstacles;
  o.segment_[0] = q_a;
  o.segment_[1] = q_b;
  const double length = (q_b - q_a).norm();
  bool dynamic_free = false;
  bool static_free = true;
  double proven = o.proven_length(o.slots_[slot_].paths, set, request_.dynamic_clearance_m + request_.obstacle_margin_m,
                                  request_.use_octree && !set.voxels.empty(), request_.max_checks, dynamic_free);
  if (!o.static_scene_.obstacles.empty()) {
    proven = std::min(proven, o.proven_length(o.static_paths_, o.static_scene_, request_.static_clearance_m, false,
                                              request_.max_checks, static_free));
  }
  if (dynamic_free && static_free) return 1.0;
  if (!(length > 0.0)) return 0.0;
  return std::clamp(proven / length, 0.0, 1.0);
}

bool ObstacleQuery::is_motion_valid(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                    const Eigen::Ref<const Eigen::VectorXd>& q_b) const {
  return valid_fraction(q_a, q_b) >= 1.0;
}

}  // namespace veer::avoidance
