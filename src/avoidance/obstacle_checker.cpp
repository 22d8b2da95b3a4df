#include "veer/avoidance/obstacle_checker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

namespace veer::avoidance {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::span<const double> values(const Eigen::Ref<const Eigen::VectorXd>& q) {
  return {q.data(), static_cast<std::size_t>(q.size())};
}

}  // namespace

ObstacleChecker::ObstacleChecker(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                                 perception::ObstacleSet static_scene)
    : chain_(chain),
      static_scene_(std::move(static_scene)),
      dynamic_monitor_(chain, model),
      static_monitor_(chain, model),
      dynamic_paths_(chain, model),
      static_paths_(chain, model) {
  static_monitor_.set_obstacles(static_scene_);
  for (auto& q : segment_) q.resize(chain.dof());
}

void ObstacleChecker::set_obstacles(const perception::ObstacleSet* obstacles) {
  obstacles_ = obstacles;
  if (obstacles_ != nullptr) {
    dynamic_monitor_.set_obstacles(*obstacles_);
  } else {
    dynamic_monitor_.clear_obstacles();
  }
}

void ObstacleChecker::set_requirements(double dynamic_clearance_m, double obstacle_margin_m,
                                       double static_clearance_m) {
  obstacle_margin_m_ = std::max(0.0, obstacle_margin_m);
  dynamic_clearance_m_ = std::max(-obstacle_margin_m_, dynamic_clearance_m);
  static_clearance_m_ = std::max(0.0, static_clearance_m);
}

bool ObstacleChecker::fits(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return q.size() == chain_.dof() && q.allFinite() && chain_.within_limits(values(q));
}

double ObstacleChecker::dynamic_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  ++state_queries_;
  if (obstacles_ == nullptr || q.size() != chain_.dof() || !q.allFinite()) return -kInf;
  collision::MeasureRequest request;
  request.obstacle_margin_m = obstacle_margin_m_;
  const collision::MonitorResult& r = dynamic_monitor_.measure(values(q), request);
  return r.distance;
}

double ObstacleChecker::static_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (static_scene_.obstacles.empty()) return kInf;
  if (q.size() != chain_.dof() || !q.allFinite()) return -kInf;
  return static_monitor_.measure(values(q)).distance;
}

double ObstacleChecker::clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const { return dynamic_clearance(q); }

bool ObstacleChecker::is_valid(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (!fits(q)) return false;
  // Not `<`: a NaN clearance must make the state invalid.
  if (!(dynamic_clearance(q) >= dynamic_clearance_m_)) return false;
  return static_clearance(q) >= static_clearance_m_;
}

double ObstacleChecker::proven_length(collision::PathChecker& checker, const perception::ObstacleSet& set,
                                      double clearance, bool octree, bool& complete) const {
  collision::PathCheckOptions options;
  options.required_clearance_m = clearance;
  options.use_octree = octree;
  options.max_checks = max_checks_;
  options.record_profile = false;
  const collision::PathCheckResult& r = checker.check(segment_, collision::PathPosition{0, 0.0}, set, options);
  complete = r.status == collision::PathStatus::kFree;
  return complete ? kInf : r.checked_s;
}

double ObstacleChecker::valid_fraction(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                       const Eigen::Ref<const Eigen::VectorXd>& q_b) const {
  ++motion_queries_;
  if (obstacles_ == nullptr || !fits(q_a) || !fits(q_b)) return 0.0;
  segment_[0] = q_a;
  segment_[1] = q_b;
  const double length = (q_b - q_a).norm();
  bool dynamic_free = false;
  bool static_free = true;
  double proven = proven_length(dynamic_paths_, *obstacles_, dynamic_clearance_m_ + obstacle_margin_m_,
                                use_octree_ && !obstacles_->voxels.empty(), dynamic_free);
  if (!static_scene_.obstacles.empty()) {
    proven = std::min(proven, proven_length(static_paths_, static_scene_, static_clearance_m_, false, static_free));
  }
  if (dynamic_free && static_free) return 1.0;
  if (!(length > 0.0)) return 0.0;
  return std::clamp(proven / length, 0.0, 1.0);
}

bool ObstacleChecker::is_motion_valid(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                      const Eigen::Ref<const Eigen::VectorXd>& q_b) const {
  return valid_fraction(q_a, q_b) >= 1.0;
}

}  // namespace veer::avoidance
