// The avoidance tests' scene: Baxter's left arm sweeping horizontally about the shoulder, outstretched.
#pragma once

#include <Eigen/Core>
#include <span>

#include "veer/planning/joint_path.hpp"
#include "veer/robot/baxter.hpp"
#include "veer/robot/forward_kinematics.hpp"

namespace veer::avoidance::test_scene {

/// The outstretched arm with its shoulder turned to s0 (rad).
inline Eigen::VectorXd arm(double s0) {
  Eigen::VectorXd q(7);
  q << s0, 0.0, 0.0, 0.3, 0.0, 0.3, 0.0;
  return q;
}

/// The arm and its global path, a sweep from shoulder -0.6 to 0.6 rad.
struct ArmSweep {
  robot::RobotModel robot = robot::baxter_arm(robot::BaxterArm::kLeft);
  planning::JointPath path{{arm(-0.6), arm(0.6)}};

  /// Centre of the hand's collision shape (world frame) at configuration q.
  [[nodiscard]] Eigen::Vector3d hand_at(const Eigen::VectorXd& q) const {
    robot::LinkPoses poses(robot.chain);
    robot::forward_kinematics(robot.chain, std::span<const double>(q.data(), 7), poses);
    const auto& s = robot.collision.shapes.back();
    return (poses.X_WL[s.link] * s.X_LS).translation();
  }
};

}  // namespace veer::avoidance::test_scene
