// Stepping off the static scene. The plant's tracking error (a new path taken up while the arm moves) can leave the
// arm a fraction of a millimetre inside the static scene's model, a table say. From there no motion can be proven to
// keep off the scene and no plan can start: stopped for good. At rest there, the arm first moves one or two joints a
// little, the way that takes it farthest off the scene, on a motion along which its static clearance only grows and its
// clearance from where the obstacles are stays above what a path must keep (or what the arm has, when
// less). The path ahead is then judged from there as usual.
#include <algorithm>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "controller_state.hpp"

namespace veer::avoidance::detail {
namespace {

// Joint steps (rad) tried, one joint at a time, both ways.
constexpr double kSteps[] = {0.01, 0.02, 0.04};
// Points at which a step's clearances are sampled (the steps are a few millimetres of link motion).
constexpr int kSamples = 8;
// Static clearance (m) a step must reach: clear of the model by more than the plant's tracking error.
constexpr double kOffBy = 0.004;

// Static clearance grows along q -> target from `static_here` (what q has), and the clearance from where the
// obstacles are stays at or above `kept`.
bool steps_off(const ControllerContext& c, const ObstacleQuery& where_they_are, const Eigen::VectorXd& q,
               const Eigen::VectorXd& target, double static_here, double kept) {
  double previous = static_here;
  for (int k = 1; k <= kSamples; ++k) {
    const Eigen::VectorXd p = q + (static_cast<double>(k) / kSamples) * (target - q);
    const double clearance = c.checker.static_clearance(p);
    if (!(clearance > previous) || !(where_they_are.dynamic_clearance(p) >= kept)) return false;
    previous = clearance;
  }
  return true;
}

}  // namespace

Decision step_off_static(ControllerContext& c, ControllerMemory& m, const ControllerInput& in, Decision d) {
  if (!at_rest(in)) return d;
  const double static_here = c.checker.static_clearance(c.q);
  if (!(static_here < kStaticSlack)) return d;
  const std::optional<planning::PathPosition> position = c.arm_position(in);
  if (!position) return d;
  const Eigen::VectorXd& q = c.q;
  const ObstacleQuery where_they_are = c.query(m.seen, 0.0, 0.0);
  // What the step must keep from the obstacles: the path clearance, or what the arm has when less.
  const double kept = std::min(where_they_are.dynamic_clearance(q), c.path_clearance());
  // One joint at a time; then the one joint that steps off most combined with each other joint's steps (where the
  // first alone would bring the arm closer to the obstacles, a second can keep it away).
  struct Candidate {
    Eigen::VectorXd q;
    double static_clearance;
  };
  std::vector<Candidate> candidates;
  int off_joint = -1;
  double off_most = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd off_step = Eigen::VectorXd::Zero(q.size());
  for (int j = 0; j < q.size(); ++j) {
    for (double step : kSteps) {
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd delta = Eigen::VectorXd::Zero(q.size());
        delta[j] = sign * step;
        const double clearance = c.checker.static_clearance(q + delta);
        if (clearance > off_most) {
          off_most = clearance;
          off_joint = j;
          off_step = delta;
        }
        candidates.push_back({q + delta, clearance});
      }
    }
  }
  for (int k = 0; k < q.size(); ++k) {
    if (k == off_joint) continue;
    for (double step : kSteps) {
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd candidate = q + off_step;
        candidate[k] += sign * step;
        const double clearance = c.checker.static_clearance(candidate);
        candidates.push_back({std::move(candidate), clearance});
      }
    }
  }
  double best_clearance = kOffBy;
  Eigen::VectorXd best;
  for (const Candidate& candidate : candidates) {
    const std::span<const double> values(candidate.q.data(), static_cast<std::size_t>(candidate.q.size()));
    if (!c.robot.chain.within_limits(values)) continue;
    if (candidate.static_clearance > best_clearance &&
        steps_off(c, where_they_are, q, candidate.q, static_here, kept)) {
      best_clearance = candidate.static_clearance;
      best = candidate.q;
    }
  }
  if (best.size() != q.size()) return d;
  // Off the scene, then on along the rest of the path from the arm's place on it.
  std::vector<Eigen::VectorXd> waypoints = {q, best};
  const planning::JointPath rest = in.path->sub_path(*position);
  waypoints.insert(waypoints.end(), rest.waypoints().begin(), rest.waypoints().end());
  d = issue(c, in, m, std::move(d), std::move(waypoints), Reason::kReplanned, nullptr);
  d.escalated = true;
  return d;
}

}  // namespace veer::avoidance::detail
