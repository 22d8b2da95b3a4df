#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/path_checker.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/motion_checker.hpp"
#include "veer/planning/state_checker.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/kinematic_chain.hpp"

namespace veer::avoidance {

/// The collision layer behind the planners' questions: the arm's padded link shapes against the perceived
/// obstacles (hulls grown by a margin, contacts confirmed against the octree) and against the known static
/// scene. States are checked with the DistanceMonitor (GJK), motions with the adaptive, tunnelling-free path
/// checker, so every edge a planner keeps is proven collision-free at the required clearances. The obstacle
/// sets are referenced and must outlive their use. Not thread-safe (its monitors keep warm-start caches).
class ObstacleChecker final : public planning::StateChecker, public planning::MotionChecker {
 public:
  /// Copies the robot description and takes the static scene (e.g. static_obstacle_set()). Throws
  /// veer::InputError when `model` does not fit `chain`.
  ObstacleChecker(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                  perception::ObstacleSet static_scene);

  /// Perceived obstacles for the following queries (nullptr: none known; queries then fail safe).
  void set_obstacles(const perception::ObstacleSet* obstacles);
  /// Clearances (m) valid states and motions keep from the perceived obstacles, each grown by
  /// `obstacle_margin_m` (>= 0; the clearance may be negative down to minus the margin: a way out of an overlap
  /// with the grown hull that keeps off the hull itself), and from the static scene (>= 0).
  void set_requirements(double dynamic_clearance_m, double obstacle_margin_m, double static_clearance_m);
  /// Confirm hull contacts against the perceived obstacles' voxels (FCL octree).
  void set_use_octree(bool use_octree) { use_octree_ = use_octree; }
  /// Bound on samples per motion check (beyond it the motion counts as not proven valid).
  void set_max_checks(int max_checks) { max_checks_ = max_checks; }

  /// Within the joint limits and at least the required clearances from both obstacle sets.
  [[nodiscard]] bool is_valid(const Eigen::Ref<const Eigen::VectorXd>& q) const override;
  /// Clearance (m) to the nearest grown perceived obstacle (what the local goal and the planners weigh; the
  /// static scene enters is_valid() only). -infinity without usable obstacle data or on invalid input.
  [[nodiscard]] double clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const override;
  /// Clearance to the grown perceived obstacles (m), -infinity without usable data or on invalid input.
  [[nodiscard]] double dynamic_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Clearance to the static scene alone (m), +infinity when it is empty.
  [[nodiscard]] double static_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Every configuration of the straight motion keeps the required clearances (adaptive DCD, both sets).
  [[nodiscard]] bool is_motion_valid(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                     const Eigen::Ref<const Eigen::VectorXd>& q_b) const override;
  /// The fraction of the motion the path checker proved valid (its checked arc length over the length).
  [[nodiscard]] double valid_fraction(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                      const Eigen::Ref<const Eigen::VectorXd>& q_b) const override;

  /// State and motion queries answered since construction (for statistics).
  [[nodiscard]] std::size_t state_queries() const { return state_queries_; }
  [[nodiscard]] std::size_t motion_queries() const { return motion_queries_; }

 private:
  // Arc length proven free from q_a towards q_b against `set` at `clearance`, and whether all of it is.
  double proven_length(collision::PathChecker& checker, const perception::ObstacleSet& set, double clearance,
                       bool octree, bool& complete) const;
  [[nodiscard]] bool fits(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  robot::KinematicChain chain_;
  perception::ObstacleSet static_scene_;
  const perception::ObstacleSet* obstacles_{nullptr};
  double dynamic_clearance_m_{0.0};
  double obstacle_margin_m_{0.0};
  double static_clearance_m_{0.0};
  bool use_octree_{true};
  int max_checks_{20000};
  mutable collision::DistanceMonitor dynamic_monitor_;
  mutable collision::DistanceMonitor static_monitor_;
  mutable collision::PathChecker dynamic_paths_;
  mutable collision::PathChecker static_paths_;
  mutable std::array<Eigen::VectorXd, 2> segment_;
  mutable std::size_t state_queries_{0};
  mutable std::size_t motion_queries_{0};
};

}  // namespace veer::avoidance
