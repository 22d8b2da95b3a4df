#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "veer/collision/distance_monitor.hpp"
#include "veer/collision/path_checker.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/planning/motion_checker.hpp"
#include "veer/planning/state_checker.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/kinematic_chain.hpp"
#include "veer/robot/robot_description.hpp"

namespace veer::avoidance {

/// What a batch of state and motion queries asks: against which perceived obstacles, at which clearances. A
/// plain value; each query view carries its own (no modal state in the checker).
struct CheckRequest {
  /// The perceived obstacles (referenced, must outlive the queries); nullptr: none known, queries fail safe.
  const perception::ObstacleSet* obstacles{nullptr};
  /// Clearance (m) from the perceived obstacles, each grown by `obstacle_margin_m`; may be negative down to minus
  /// the margin (a way out of an overlap with the grown hull that keeps off the hull itself).
  double dynamic_clearance_m{0.0};
  double obstacle_margin_m{0.0};   ///< m, >= 0 (negative values count as 0)
  double static_clearance_m{0.0};  ///< clearance (m, >= 0) from the known static scene
  bool use_octree{true};           ///< confirm hull contacts against the obstacles' voxels (FCL octree)
  int max_checks{20000};           ///< samples per motion check; beyond it the motion counts as not proven valid
};

class ObstacleChecker;

/// The planners' questions for one CheckRequest, answered with an ObstacleChecker's workspaces. A light view:
/// make one per request (ObstacleChecker::query), valid while its checker lives. Not thread-safe.
class ObstacleQuery final : public planning::StateChecker, public planning::MotionChecker {
 public:
  /// Within the joint limits and at least the required clearances from both obstacle sets.
  [[nodiscard]] bool is_valid(const Eigen::Ref<const Eigen::VectorXd>& q) const override;
  /// Clearance (m) to the nearest grown perceived obstacle (what the local goal and the planners weigh; the
  /// static scene enters is_valid() only). -infinity without usable obstacle data or on invalid input.
  [[nodiscard]] double clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const override;
  /// The same as clearance().
  [[nodiscard]] double dynamic_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Clearance to the static scene alone (m), +infinity when it is empty.
  [[nodiscard]] double static_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Every configuration of the straight motion keeps the required clearances (adaptive DCD, both sets).
  [[nodiscard]] bool is_motion_valid(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                     const Eigen::Ref<const Eigen::VectorXd>& q_b) const override;
  /// The fraction of the motion the path checker proved valid (its checked arc length over the length).
  [[nodiscard]] double valid_fraction(const Eigen::Ref<const Eigen::VectorXd>& q_a,
                                      const Eigen::Ref<const Eigen::VectorXd>& q_b) const override;
  /// The request answered.
  [[nodiscard]] const CheckRequest& request() const { return request_; }

 private:
  friend class ObstacleChecker;
  ObstacleQuery(ObstacleChecker& owner, const CheckRequest& request, int slot);

  ObstacleChecker* owner_;
  CheckRequest request_;
  int slot_;  // the owner's workspace for request_.obstacles, -1 without obstacles
};

/// The collision layer behind the planners' questions: the arm's padded link shapes against the perceived
/// obstacles (hulls grown by a margin, contacts confirmed against the octree) and against the known static
/// scene. States are checked with the DistanceMonitor (GJK), motions with the adaptive, tunnelling-free path
/// checker, so every edge a planner keeps is proven collision-free at the required clearances. Holds the
/// workspaces only (the robot description is shared): one monitor and path checker for the static scene and one
/// per obstacle set it is used with (up to kObstacleSlots at a time, e.g. the newest frame and its swept volumes),
/// so that switching between sets keeps every set's warm-start caches. Not thread-safe.
class ObstacleChecker {
 public:
  /// Obstacle sets whose workspaces are kept at the same time (the least recently used one is reused beyond).
  static constexpr int kObstacleSlots = 2;

  /// Checks `robot` (shared, not null) against perceived obstacles and the static scene (e.g.
  /// static_obstacle_set()).
  ObstacleChecker(robot::RobotDescriptionPtr robot, perception::ObstacleSet static_scene);
  /// Makes its own robot description. Throws veer::InputError when `model` does not fit `chain`.
  ObstacleChecker(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                  perception::ObstacleSet static_scene);

  /// A view answering queries for `request`. Refreshes the workspace of request.obstacles (its hulls' bounds;
  /// pairs whose hull is unchanged keep their warm start), so make a new view after the set is refilled.
  [[nodiscard]] ObstacleQuery query(const CheckRequest& request);
  /// Clearance to the static scene alone (m), +infinity when it is empty, -infinity on invalid input.
  [[nodiscard]] double static_clearance(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// State and motion queries answered since construction (for statistics).
  [[nodiscard]] std::size_t state_queries() const { return state_queries_; }
  [[nodiscard]] std::size_t motion_queries() const { return motion_queries_; }

 private:
  friend class ObstacleQuery;
  struct Slot {  // the workspaces for one obstacle set
    const perception::ObstacleSet* set{nullptr};
    std::size_t last_used{0};
    collision::DistanceMonitor monitor;
    collision::PathChecker paths;
  };
  // Arc length proven free from segment_[0] towards segment_[1] against `set`, and whether all of it is.
  double proven_length(collision::PathChecker& checker, const perception::ObstacleSet& set, double clearance,
                       bool octree, int max_checks, bool& complete) const;
  [[nodiscard]] bool fits(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  robot::RobotDescriptionPtr robot_;
  perception::ObstacleSet static_scene_;
  mutable collision::DistanceMonitor static_monitor_;
  mutable collision::PathChecker static_paths_;
  mutable std::vector<Slot> slots_;  // kObstacleSlots of them
  std::size_t uses_{0};
  mutable std::array<Eigen::VectorXd, 2> segment_;
  mutable std::size_t state_queries_{0};
  mutable std::size_t motion_queries_{0};
};

}  // namespace veer::avoidance
