// A new path starts from the arm's momentum. The executor keeps the arm's speed along a new path's first direction
// and the plant cannot shed the rest at once: it carries the arm on, off the path, while its feedback pulls it
// back. Every check the controller made of the path would then be of a motion the arm does not make. So when the
// velocity a new path does not carry would move the arm noticeably, the path first brakes along the arm's own
// velocity, a straight line the arm follows exactly (a stop does the same), and goes on from where it rests.
#include <algorithm>
#include <cmath>
#include <span>

#include "controller_state.hpp"
#include "veer/error.hpp"

namespace veer::avoidance::detail {
namespace {

// The largest joint displacement (rad) the arm may drift off a new path while it sheds the velocity the path does
// not carry; beyond it the path brakes along the arm's velocity first.
constexpr double kCarriedTolerance = 0.02;
// The braking line is made this much longer than the braking distance at the controller's deceleration, so that
// the executor never has to cut the arm's speed to stop at its end.
constexpr double kBrakingLineMargin = 1.05;

// The first direction of the path (unit), zero when every segment has zero length.
Eigen::VectorXd first_direction(const std::vector<Eigen::VectorXd>& waypoints) {
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Eigen::VectorXd d = waypoints[i] - waypoints[0];
    if (d.norm() > 1e-12) return d.normalized();
  }
  return Eigen::VectorXd::Zero(waypoints.front().size());
}

// How far (rad, worst joint) the velocity the path does not carry moves the arm while it is braked.
double drift_off(const ControllerContext& c, const std::vector<Eigen::VectorXd>& waypoints,
                 const Eigen::VectorXd& qdot) {
  const Eigen::VectorXd u = first_direction(waypoints);
  double carried = 0.0;
  if (qdot.dot(u) > 0.0) {
    try {
      carried = carried_speed(c, planning::JointPath(waypoints), u, qdot);
    } catch (const InputError&) {
      carried = 0.0;
    }
  }
  const Eigen::VectorXd lost = qdot - carried * u;
  return (lost.array().square() / (2.0 * c.motion_limits.max_acceleration.array())).maxCoeff();
}

// Where the arm comes to rest braking along a straight line in the direction of `qdot` at the controller's
// deceleration (with a margin); none at rest or when that line leaves the joint limits.
std::optional<Eigen::VectorXd> braking_line_end(const ControllerContext& c, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qdot) {
  const double speed = qdot.norm();
  if (!(speed > 0.0)) return std::nullopt;
  const Eigen::VectorXd u = qdot / speed;
  // Along a straight line the deceleration is the one the slowest-braking joint allows in that direction.
  const double deceleration = (c.motion_limits.max_acceleration.array() / u.array().abs()).minCoeff();
  Eigen::VectorXd end = q + u * (kBrakingLineMargin * speed * speed / (2.0 * deceleration));
  if (!c.robot.chain.within_limits(std::span<const double>(end.data(), static_cast<std::size_t>(end.size())))) {
    return std::nullopt;  // the arm cannot brake along a straight line within its limits: no line to follow
  }
  return end;
}

}  // namespace

double carried_speed(const ControllerContext& c, const planning::JointPath& path, const Eigen::VectorXd& u,
                     const Eigen::VectorXd& qdot) {
  return std::min(std::max(0.0, qdot.dot(u)),
                  planning::TimeParameterization::max_start_speed(path, c.motion_limits, 0.0));
}

std::vector<Eigen::VectorXd> start_from_momentum(const ControllerContext& c, const ControllerInput& in,
                                                 std::vector<Eigen::VectorXd> waypoints, const ObstacleQuery* join) {
  if (waypoints.size() < 2) return waypoints;
  const Eigen::VectorXd& q = waypoints.front();
  const Eigen::VectorXd qdot = Eigen::Map<const Eigen::VectorXd>(in.qdot.data(), q.size());
  if (drift_off(c, waypoints, qdot) <= kCarriedTolerance) return waypoints;
  const std::optional<Eigen::VectorXd> rest = braking_line_end(c, q, qdot);
  if (!rest) return waypoints;
  // From where the arm comes to rest straight on to the path's next waypoint when that motion is proven clear;
  // otherwise back along the braking line to where the path was planned from (the configurations of the braking
  // itself, which a stop would pass through too).
  std::vector<Eigen::VectorXd> out;
  out.reserve(waypoints.size() + 2);
  out.push_back(q);
  out.push_back(*rest);
  if (join == nullptr || !join->is_motion_valid(*rest, waypoints[1])) out.push_back(q);
  out.insert(out.end(), waypoints.begin() + 1, waypoints.end());
  return out;
}

}  // namespace veer::avoidance::detail
