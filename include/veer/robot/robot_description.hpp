#pragma once

#include <memory>
#include <string>

#include "veer/robot/collision_model.hpp"
#include "veer/robot/kinematic_chain.hpp"
#include "veer/robot/motion_bound.hpp"
#include "veer/robot/robot_model.hpp"

namespace veer::robot {

/// The immutable description of one arm that its collision queries share: the kinematic chain, the link
/// collision model (validated against the chain) and the motion-bound precomputation. Made once and shared as
/// `std::shared_ptr<const RobotDescription>`; every query object (DistanceMonitor, PathChecker, OctreeChecker,
/// avoidance::ObstacleChecker) keeps only its own workspace, the split of Pinocchio's Model and Data. Thread-safe
/// to share (nothing in it changes after make()).
class RobotDescription {
 public:
  /// Validates `collision` against `chain` and precomputes the motion bound. Throws veer::InputError whose
  /// message starts with `where` when the model does not fit the chain.
  [[nodiscard]] static std::shared_ptr<const RobotDescription> make(KinematicChain chain, CollisionModel collision,
                                                                    const std::string& where = "robot description");
  /// The same for a RobotModel.
  [[nodiscard]] static std::shared_ptr<const RobotDescription> make(RobotModel robot,
                                                                    const std::string& where = "robot description");

  /// Joints, limits and link frames.
  [[nodiscard]] const KinematicChain& chain() const { return model_.chain; }
  /// Padded convex shapes per link.
  [[nodiscard]] const CollisionModel& collision() const { return model_.collision; }
  /// Chain and collision model together.
  [[nodiscard]] const RobotModel& model() const { return model_; }
  /// How far the padded shapes can move along a joint-space segment (precomputed coefficients).
  [[nodiscard]] const MotionBound& motion_bound() const { return bound_; }
  /// Number of joint coordinates.
  [[nodiscard]] int dof() const { return model_.chain.dof(); }

 private:
  RobotDescription(RobotModel model, const std::string& where);

  RobotModel model_;
  MotionBound bound_;
};

/// How query objects hold a description: shared, never changed.
using RobotDescriptionPtr = std::shared_ptr<const RobotDescription>;

}  // namespace veer::robot
