// The step aside (Reason::kEvading). Stopping is safe only where no obstacle is coming. When the arm's own
// configuration is within the safe distance of where the obstacles may be (the swept volumes of moving ones, the
// hulls of still ones), it steps aside: to the candidate nearby configuration (EvasionSettings) with the most
// clearance from where the obstacles may be, at least the safe distance, reached by a straight motion proven to
// keep the clearance the arm has now (less the slack) from the obstacles where they are and the static
// clearance; then back to here and on along the path, re-checked every step.
#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "controller_state.hpp"

namespace veer::avoidance::detail {
namespace {

// The arm's configuration q moved along `path` and joint by joint, as the settings list them (within limits).
std::vector<Eigen::VectorXd> candidates_near(const ControllerContext& c, const planning::JointPath& path,
                                             double s_here) {
  const Eigen::VectorXd& q = c.q;
  std::vector<Eigen::VectorXd> candidates;
  for (double ds : c.evasion.path_offsets_rad) {
    if (s_here + ds > 0.0 && s_here + ds < path.length()) candidates.push_back(path.at(s_here + ds));
  }
  for (int j = 0; j < q.size(); ++j) {
    for (double delta : c.evasion.joint_offsets_rad) {
      Eigen::VectorXd candidate = q;
      candidate[j] += delta;
      const std::span<const double> values(candidate.data(), static_cast<std::size_t>(candidate.size()));
      if (c.robot.chain.within_limits(values)) candidates.push_back(std::move(candidate));
    }
  }
  return candidates;
}

}  // namespace

Evasion evade(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d) {
  if (!c.config.evade) return {false, std::move(d)};
  const Eigen::VectorXd& q = c.q;
  const planning::JointPath& path = *in.path;
  // On the way to a step aside already: keep going while the motion there stays clear (re-deciding every frame
  // would restart the arm from rest each time and get it nowhere).
  if (m.evasion_target.size() == q.size() && path.waypoint_count() >= 2 && path.waypoint(1) == m.evasion_target &&
      (std::isnan(in.path_s) || in.path_s < path.arc_length_at_waypoint(1))) {
    // The target must still be clear of where the obstacles may be, and the way there of where they are.
    bool clear =
        c.query(m.ahead, 0.0, 0.0).dynamic_clearance(m.evasion_target) >= m.evasion_clearance - c.evasion.min_gain_m;
    clear = clear && c.query(m.seen, distance - kClearanceSlack, 0.0).is_motion_valid(q, m.evasion_target);
    if (clear) {
      d.action = Action::kFollow;
      d.reason = Reason::kEvading;
      d.speed_factor = 1.0;
      d.path.reset();
      return {true, std::move(d)};
    }
  }
  if (!in.new_frame) return {false, std::move(d)};
  const ObstacleQuery where_they_may_be = c.query(m.ahead, 0.0, 0.0);
  const double threat = where_they_may_be.dynamic_clearance(q);
  if (!(threat < c.config.safe_distance_m)) return {false, std::move(d)};
  const std::optional<planning::PathPosition> position = c.arm_position(in);
  if (!position) return {false, std::move(d)};
  const planning::PathPosition here = *position;
  const double t_evade = c.clock();
  const std::vector<Eigen::VectorXd> candidates = candidates_near(c, path, path.arc_length(here));
  std::vector<std::pair<double, int>> ranked;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    // The safe distance if it can be had; otherwise as far as possible from where the obstacles may be, on the
    // way there as well as at the end (a target beyond the obstacle's path is no way out).
    double clearance = where_they_may_be.dynamic_clearance(candidates[i]);
    for (double f : c.evasion.probe_fractions) {
      clearance = std::min(clearance, where_they_may_be.dynamic_clearance(q + f * (candidates[i] - q)));
    }
    if (clearance >= std::min(c.config.safe_distance_m, threat + c.evasion.min_gain_m)) {
      ranked.emplace_back(-clearance, static_cast<int>(i));
    }
  }
  if (ranked.empty()) {
    // Nothing nearby gets clear of everywhere the obstacles may go: then away from where they are, gaining
    // clearance at every probe of the way (better than waiting for them where they are heading).
    const ObstacleQuery where_they_are_now = c.query(m.seen, 0.0, 0.0);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      double clearance = where_they_are_now.dynamic_clearance(candidates[i]);
      for (double f : c.evasion.probe_fractions) {
        clearance = std::min(clearance, where_they_are_now.dynamic_clearance(q + f * (candidates[i] - q)));
      }
      if (clearance >= distance + c.evasion.min_gain_m) ranked.emplace_back(-clearance, static_cast<int>(i));
    }
  }
  std::sort(ranked.begin(), ranked.end());
  // The motion itself is checked against the obstacles where they are now.
  const ObstacleQuery where_they_are =
      c.query(m.seen, distance - kClearanceSlack, c.static_requirement(c.checker.static_clearance(q)));
  int chosen = -1;
  double chosen_clearance = 0.0;
  for (const auto& [negative_clearance, i] : ranked) {
    const Eigen::VectorXd& candidate = candidates[static_cast<std::size_t>(i)];
    if (c.checker.static_clearance(candidate) < 0.0) continue;
    if (where_they_are.is_motion_valid(q, candidate)) {
      chosen = i;
      chosen_clearance = -negative_clearance;
      break;
    }
  }
  d.times.replan_s += c.elapsed_since(t_evade);
  if (chosen < 0) return {false, std::move(d)};
  const Eigen::VectorXd& target = candidates[static_cast<std::size_t>(chosen)];
  std::vector<Eigen::VectorXd> waypoints = {q, target, q};
  const planning::JointPath rest = path.sub_path(here);
  waypoints.insert(waypoints.end(), rest.waypoints().begin() + 1, rest.waypoints().end());
  m.evasion_target = target;
  m.evasion_clearance = std::min(c.config.safe_distance_m, chosen_clearance);
  d = issue(m, std::move(d), std::move(waypoints), Reason::kEvading);
  d.path_speed_scale = c.config.evade_speed_scale;
  return {true, std::move(d)};
}

}  // namespace veer::avoidance::detail
