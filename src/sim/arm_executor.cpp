#include "arm_executor.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "veer/error.hpp"

namespace veer::sim {
namespace {

planning::JointMotionLimits limits_of(const robot::KinematicChain& chain, const Eigen::VectorXd& max_acceleration) {
  const std::span<const double> v = chain.velocity_limits();
  return {Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())), max_acceleration};
}

double max_abs_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

ArmExecutor::ArmExecutor(const robot::KinematicChain& chain, planning::JointPath path,
                         const Eigen::VectorXd& max_acceleration, double speed_scale)
    : chain_(chain),
      limits_(limits_of(chain, max_acceleration)),
      scenario_scale_(speed_scale),
      trajectory_(std::move(path), limits_, speed_scale, 0.0),
      path_scale_(speed_scale) {}

void ArmExecutor::apply(const Decision& d, double t_apply) {
  switch (d.action) {
    case Action::kFollow:
      if (mode_ != Mode::kNominal) {
        trajectory_ = trajectory_.retimed(t_apply, path_scale_);
        mode_ = Mode::kNominal;
        factor_ = 1.0;
      }
      return;
    case Action::kScaleSpeed:
      scale_speed(std::isfinite(d.speed_factor) ? std::clamp(d.speed_factor, 0.0, 1.0) : 0.0, t_apply);
      return;
    case Action::kStop:
      stop(t_apply);
      return;
    case Action::kNewPath:
      if (!take_path(d, t_apply)) {
        ++counts_.rejected_decisions;
        stop(t_apply);
      }
      return;
  }
}

void ArmExecutor::scale_speed(double f, double t_apply) {
  if (mode_ == Mode::kScaled && f == factor_) return;
  if (mode_ == Mode::kNominal && f >= 1.0) return;
  if (f < 1.0 && (mode_ != Mode::kScaled || f < factor_)) ++counts_.slowdowns;
  trajectory_ = trajectory_.retimed(t_apply, path_scale_ * f);
  mode_ = f >= 1.0 ? Mode::kNominal : Mode::kScaled;
  factor_ = f;
}

void ArmExecutor::stop(double t_apply) {
  if (mode_ == Mode::kStopping) return;
  trajectory_ = trajectory_.retimed(t_apply, 0.0);
  mode_ = Mode::kStopping;
  ++counts_.stops;
}

// Switches to the decision's path; false when it cannot be followed from the arm's state at t_apply.
bool ArmExecutor::take_path(const Decision& d, double t_apply) {
  if (!d.path || d.path->dimension() != chain_.dof()) return false;
  const planning::TrajectoryPoint now = trajectory_.state_at(t_apply);
  if (max_abs_difference(d.path->front(), now.q) > kPathStartTolerance) return false;
  for (const auto& w : d.path->waypoints()) {
    if (!chain_.within_limits(std::span<const double>(w.data(), static_cast<std::size_t>(w.size())))) return false;
  }
  std::vector<Eigen::VectorXd> waypoints = d.path->waypoints();
  waypoints.front() = now.q;  // exact continuity of position
  try {
    planning::JointPath path(std::move(waypoints));
    // Keep the arm's speed along the new path's first direction (the rest of its velocity is lost: a policy should
    // turn smoothly); never start faster than the path allows.
    double sdot = 0.0;
    for (int i = 0; i < path.segment_count(); ++i) {
      if (path.segment_length(i) > 0.0) {
        const Eigen::VectorXd u = (path.waypoint(i + 1) - path.waypoint(i)).normalized();
        sdot = std::max(0.0, now.qdot.dot(u));
        break;
      }
    }
    sdot = std::min(sdot, planning::TimeParameterization::max_start_speed(path, limits_, 0.0));
    // A policy may ask for another speed on its new path (a step aside as fast as the arm can); otherwise the
    // scenario's. It holds for this path, until the next one.
    const double scale = d.path_speed_scale > 0.0 ? std::min(1.0, d.path_speed_scale) : scenario_scale_;
    trajectory_ = planning::TimeParameterization(std::move(path), limits_, scale, t_apply, {0.0, sdot});
    path_scale_ = scale;
  } catch (const InputError&) {
    return false;
  }
  mode_ = Mode::kNominal;
  factor_ = 1.0;
  ++counts_.replans;
  return true;
}

}  // namespace veer::sim
