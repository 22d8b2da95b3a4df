#include "path_length_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "veer/planning/joint_path.hpp"

namespace veer::sim {
namespace {

Eigen::Vector3d hand_at(const robot::LinkPoses& poses) { return poses.X_WL.back().translation(); }

}  // namespace

PathLengthRecorder::PathLengthRecorder(const Scenario& scenario) {
  const planning::JointPath path(scenario.waypoints);
  planned_joint_ = path.length();
  robot::LinkPoses poses(scenario.robot.chain);
  const auto n = static_cast<long>(std::ceil(planned_joint_ / kPlannedStep));
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (long i = 0; i <= std::max(0L, n); ++i) {
    const double s = n > 0 ? planned_joint_ * static_cast<double>(i) / static_cast<double>(n) : 0.0;
    const Eigen::VectorXd q = path.at(s);
    robot::forward_kinematics(scenario.robot.chain,
                              std::span<const double>(q.data(), static_cast<std::size_t>(q.size())), poses);
    const Eigen::Vector3d p = hand_at(poses);
    if (i > 0) planned_hand_ += (p - previous).norm();
    previous = p;
  }
}

void PathLengthRecorder::record(const Eigen::VectorXd& q, const robot::LinkPoses& poses) {
  const Eigen::Vector3d hand = hand_at(poses);
  if (previous_q_) {
    joint_ += (q - *previous_q_).norm();
    hand_ += (hand - previous_hand_).norm();
    *previous_q_ = q;
  } else {
    previous_q_ = q;
  }
  previous_hand_ = hand;
}

void PathLengthRecorder::write(Report& r) const {
  r.joint_path_length_rad = joint_;
  r.hand_path_length_m = hand_;
  r.planned_joint_path_length_rad = planned_joint_;
  r.planned_hand_path_length_m = planned_hand_;
  r.joint_path_length_ratio = planned_joint_ > 0.0 ? joint_ / planned_joint_ : Report::kNaN;
  r.hand_path_length_ratio = planned_hand_ > 0.0 ? hand_ / planned_hand_ : Report::kNaN;
}

}  // namespace veer::sim
