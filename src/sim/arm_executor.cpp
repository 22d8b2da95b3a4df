#include "arm_executor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "veer/error.hpp"

namespace veer::sim {
namespace {

planning::JointMotionLimits command_limits(const PlantLimits& limits) {
  return {limits.max_velocity, limits.max_acceleration};
}

double max_abs_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

ArmExecutor::ArmExecutor(const robot::KinematicChain& chain, planning::JointPath path, const PlantLimits& limits,
                         double speed_scale)
    : chain_(chain),
      limits_(command_limits(limits)),
      scenario_scale_(speed_scale),
      trajectory_(std::move(path), limits_, speed_scale, 0.0),
      plant_(limits, trajectory_.path().front()),
      path_scale_(speed_scale) {}

void ArmExecutor::advance_to(double t) {
  if (t > t_) plant_.advance(trajectory_, t_, t - t_);
  t_ = std::max(t_, t);
}

planning::TrajectoryPoint ArmExecutor::state() const {
  planning::TrajectoryPoint p = trajectory_.state_at(t_);
  p.q = plant_.q();
  p.qdot = plant_.qdot();
  p.qddot = plant_.qddot();
  return p;
}

void ArmExecutor::apply(const Decision& d, double t_apply) {
  advance_to(t_apply);  // the arm has moved on to the time the command acts
  if (mode_ == Mode::kStopping && (d.action == Action::kFollow || d.action == Action::kScaleSpeed)) {
    // Out of a stop: the path goes on from where the arm came to rest.
    trajectory_ = braking_from_arm(t_apply);
    plant_.set_braking(false);
  }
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
  if (mode_ == Mode::kStopping && plant_.braking()) return;
  trajectory_ = braking_from_arm(t_apply);
  plant_.set_braking(true);
  mode_ = Mode::kStopping;
  ++counts_.stops;
}

// A stop acts on the arm as it is: it brakes from where the arm is on the path and how fast it moves along it.
// The arm lags its reference (tracking error), so braking the reference instead would drive the arm on to where
// the reference had got to: through a corner of a step aside, back towards what it stepped away from.
planning::TimeParameterization ArmExecutor::braking_from_arm(double t) const {
  const planning::JointPath& path = trajectory_.path();
  const planning::PathState reference = trajectory_.path_state_at(t);
  if (path.segment_count() == 0) return trajectory_.retimed(t, 0.0);
  const planning::PathPosition at_reference = path.position_at(reference.s);
  const Eigen::VectorXd& q = plant_.q();
  // The point of the path nearest to the arm, at or behind the reference (the arm lags, it does not lead).
  double best_s = reference.s;
  double best_distance = (path.at(at_reference) - q).norm();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(q.size());
  for (int i = at_reference.segment; i >= 0 && i >= at_reference.segment - 2; --i) {
    const Eigen::VectorXd a = path.waypoint(i);
    const Eigen::VectorXd ab = path.waypoint(i + 1) - a;
    const double length = path.segment_length(i);
    if (!(length > 0.0)) continue;
    double f = std::clamp((q - a).dot(ab) / (length * length), 0.0, 1.0);
    const double s_i = path.arc_length_at_waypoint(i) + f * length;
    if (s_i > reference.s) f = (reference.s - path.arc_length_at_waypoint(i)) / length;
    const double distance = (a + f * ab - q).norm();
    if (i == at_reference.segment || distance < best_distance) {
      u = ab / length;
    }
    if (distance < best_distance) {
      best_distance = distance;
      best_s = path.arc_length_at_waypoint(i) + f * length;
    }
  }
  double sdot = std::max(0.0, plant_.qdot().dot(u));
  sdot = std::min(sdot, planning::TimeParameterization::max_start_speed(path, limits_, best_s));
  try {
    return planning::TimeParameterization(path, limits_, 0.0, t, {best_s, sdot});
  } catch (const InputError&) {
    return trajectory_.retimed(t, 0.0);  // the reference's own braking is always feasible
  }
}

double ArmExecutor::nominal_path_speed() const {
  const planning::JointPath& path = trajectory_.path();
  if (path.segment_count() == 0) return 0.0;
  const planning::PathPosition here = trajectory_.state_at(t_).position;
  const int i = std::clamp(here.segment, 0, path.segment_count() - 1);
  const Eigen::VectorXd d = path.waypoint(i + 1) - path.waypoint(i);
  const double n = d.norm();
  if (!(n > 0.0)) return 0.0;
  double v = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < d.size(); ++j) {
    if (std::abs(d[j]) > 1e-12 * n) v = std::min(v, limits_.max_velocity[j] * n / std::abs(d[j]));
  }
  return std::isfinite(v) ? path_scale_ * v : 0.0;
}

// Switches to the decision's path; false when it cannot be followed from the arm's state at t_apply.
bool ArmExecutor::take_path(const Decision& d, double t_apply) {
  if (!d.path || d.path->dimension() != chain_.dof()) return false;
  advance_to(t_apply);
  const Eigen::VectorXd& q_now = plant_.q();
  const Eigen::VectorXd& qdot_now = plant_.qdot();
  if (max_abs_difference(d.path->front(), q_now) > kPathStartTolerance) return false;
  for (const auto& w : d.path->waypoints()) {
    if (!chain_.within_limits(std::span<const double>(w.data(), static_cast<std::size_t>(w.size())))) return false;
  }
  // The command starts where the arm is (the policy decided on a state predicted for when its command acts).
  std::vector<Eigen::VectorXd> waypoints = d.path->waypoints();
  waypoints.front() = q_now;
  try {
    planning::JointPath path(std::move(waypoints));
    // Keep the arm's speed along the new path's first direction (the rest of its velocity is lost: a policy should
    // turn smoothly); never start faster than the path allows.
    double sdot = 0.0;
    for (int i = 0; i < path.segment_count(); ++i) {
      if (path.segment_length(i) > 0.0) {
        const Eigen::VectorXd u = (path.waypoint(i + 1) - path.waypoint(i)).normalized();
        sdot = std::max(0.0, qdot_now.dot(u));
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
  plant_.set_braking(false);
  mode_ = Mode::kNominal;
  factor_ = 1.0;
  ++counts_.replans;
  return true;
}

}  // namespace veer::sim
