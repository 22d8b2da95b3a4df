#include "replay_recorder.hpp"

#include "veer/geometry/distance.hpp"

namespace veer::sim {

std::optional<ClosestPair> perceived_closest(const robot::CollisionModel& collision,
                                             std::span<const geometry::PlacedShape> arm_W,
                                             const perception::ObstacleSet& set) {
  std::optional<ClosestPair> best;
  for (std::size_t j = 0; j < set.obstacles.size(); ++j) {
    const auto& hull = set.obstacles[j].hull_W;
    if (hull.vertices().empty()) continue;
    const geometry::PlacedShape hull_W{hull, Eigen::Isometry3d::Identity(), set.hull_margin_m};
    for (std::size_t i = 0; i < arm_W.size(); ++i) {
      geometry::DistanceCache cache;
      const geometry::DistanceResult r = geometry::distance(arm_W[i], hull_W, geometry::DistanceOptions{}, cache);
      if (r.status == geometry::DistanceStatus::kInvalidInput) continue;
      if (!best || r.distance < best->distance) {
        ClosestPair p;
        p.distance = r.distance;
        p.shape = static_cast<int>(i);
        p.link = collision.shapes[i].link;
        p.obstacle = static_cast<int>(j);
        p.p_arm_W = r.p_WA;
        p.p_obstacle_W = r.p_WB;
        best = p;
      }
    }
  }
  return best;
}

void ReplayRecorder::record(const CapturedFrame& frame, const perception::ObstacleSet& set, const Decision& decision,
                            double cycle_s) {
  ReplayFrame f;
  f.t_s = frame.t_s;
  f.links = frame.arm_W;
  f.obstacles = frame.obstacles_W;
  for (const auto& o : set.obstacles) f.hulls.push_back(o.hull_W);
  f.closest = decision.closest ? decision.closest : perceived_closest(collision_, frame.arm_W, set);
  f.clearance_true = frame.clearance_true;
  f.decision = decision.action;
  f.reason = decision.reason;
  f.cycle_ms = 1e3 * cycle_s;
  frames_.push_back(std::move(f));
}

}  // namespace veer::sim
