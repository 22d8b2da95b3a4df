#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "frame_scheduler.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_set.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/sim/policy.hpp"
#include "veer/sim/replay.hpp"

namespace veer::sim {

/// The closest pair between the arm's link shapes arm_W (the collision model's shapes, in order, world frame) and
/// the hulls of `set`, each grown by the set's hull margin: GJK on every pair, the smallest signed distance wins
/// (the first pair on ties). nullopt when the set has no hull.
[[nodiscard]] std::optional<ClosestPair> perceived_closest(const robot::CollisionModel& collision,
                                                           std::span<const geometry::PlacedShape> arm_W,
                                                           const perception::ObstacleSet& set);

/// A run's replay frames: per processed camera frame the truth at capture (arm, obstacles, clearance), the hulls
/// the pipeline made of it, the closest pair (the policy's, else perceived_closest() for display) and the cycle's
/// decision and compute time.
class ReplayRecorder {
 public:
  /// For a robot with collision model `collision`, which must outlive the recorder.
  explicit ReplayRecorder(const robot::CollisionModel& collision) : collision_(collision) {}

  /// One processed frame: `set` is what the pipeline made of `frame`, `decision` the policy's answer to it after
  /// `cycle_s` seconds of compute.
  void record(const CapturedFrame& frame, const perception::ObstacleSet& set, const Decision& decision, double cycle_s);

  /// The frames recorded so far, in time order; leaves the recorder empty.
  [[nodiscard]] std::vector<ReplayFrame> take() { return std::exchange(frames_, {}); }

 private:
  const robot::CollisionModel& collision_;
  std::vector<ReplayFrame> frames_;
};

}  // namespace veer::sim
