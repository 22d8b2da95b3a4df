// Rejoining: on a path this controller made (a local re-plan or a step aside), once the way is free, go straight
// to the farthest later waypoint (of the last few) that a proven-free motion reaches, instead of every detour the
// path still has. Tried once per frame; the global path itself is never shortcut (its waypoints are the user's).
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "controller_state.hpp"

namespace veer::avoidance::detail {
namespace {

// The path is the last one this controller issued (its waypoints after the first, which is where the arm was).
bool on_issued_path(const ControllerMemory& m, const planning::JointPath& path) {
  if (path.waypoint_count() != static_cast<int>(m.issued.size()) || m.issued.size() < 2) return false;
  for (int i = 1; i < path.waypoint_count(); ++i) {
    if (path.waypoint(i) != m.issued[static_cast<std::size_t>(i)]) return false;
  }
  return true;
}

}  // namespace

Decision rejoin(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, double distance, Decision d) {
  const planning::JointPath& path = *in.path;
  if (!in.new_frame || std::isnan(in.path_s) || !on_issued_path(m, path)) return d;
  const std::optional<planning::PathPosition> here = c.arm_position(in);
  if (!here) return d;
  const int next = here->segment + 1;  // the waypoint the arm is heading to
  if (path.waypoint_count() - next < 2) return d;
  const double t_rejoin = c.clock();
  const ObstacleQuery free_way =
      c.query(m.ahead, std::clamp(distance - kClearanceSlack, c.config.stop_distance_m, c.path_clearance()),
              c.static_requirement(c.checker.static_clearance(c.q)));
  int target = -1;
  for (int k = path.waypoint_count() - 1; k > next && k >= path.waypoint_count() - 3; --k) {
    if (free_way.is_motion_valid(c.q, path.waypoint(k))) {
      target = k;
      break;
    }
  }
  d.times.replan_s += c.elapsed_since(t_rejoin);
  // Back from a step aside (its target reached): the rest of the way at the task's speed, not at the step's.
  const int target_index = evasion_target_index(m, path);
  const bool back_from_step_aside = target_index > 0 && here->segment >= target_index;
  if (target < 0 && back_from_step_aside) target = next;
  if (target < 0) return d;
  std::vector<Eigen::VectorXd> waypoints = {c.q};
  waypoints.insert(waypoints.end(), path.waypoints().begin() + target, path.waypoints().end());
  m.evasion_target.resize(0);
  return issue(c, in, m, std::move(d), std::move(waypoints), Reason::kReplanned, &free_way);
}

}  // namespace veer::avoidance::detail
