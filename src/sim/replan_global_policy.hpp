#pragma once

#include <memory>

#include "veer/sim/policy.hpp"

namespace veer::sim {

/// The `replan_global` baseline, the MoveIt way: follow the path; on every new frame check the rest of it against
/// the perceived voxels; when a configuration ahead comes closer to an occupied voxel than the safe distance less
/// kCheckSlack, halt (brake to rest), then plan a whole new path from the rest configuration to the goal from scratch
/// with OMPL RRT-Connect, every state checked by FCL against the frame's octree (link shapes grown by the safe
/// distance) and against the known static scene, every edge sampled at MoveIt's default resolution; follow it. A
/// failed plan is retried after MoveGroupInterface's default replan delay (2 s) for as long as the run lasts (MoveIt
/// gives up after one attempt by default). MoveIt's default planning time is 5 s of wall clock; here the budget is
/// planner iterations (kPlanIterations), so the same scenario and seed give the same run. Missing, unusable or stale
/// data stops the arm, as it does the controller's. No speed and separation monitoring (MoveIt has none).
class ReplanGlobalPolicy final : public Policy {
 public:
  /// RRT-Connect iterations of one plan, the budget in place of MoveIt's 5 s (the suite's longest plan took 0.56 s of
  /// wall clock: data/scenarios/README.md).
  static constexpr std::size_t kPlanIterations = 5000;
  /// Random shortcut attempts on a plan (OMPL's simplifySolution() in MoveIt's pipeline).
  static constexpr int kShortcutAttempts = 256;
  /// Wait after a failed plan before the next attempt, s (MoveGroupInterface's replan_delay default).
  static constexpr double kReplanDelay_s = 2.0;
  /// Edge and path sampling: this fraction of the joint box's diagonal (the longest_valid_segment_fraction MoveIt's
  /// Setup Assistant writes).
  static constexpr double kSegmentFraction = 0.005;
  /// The path ahead counts as blocked only this much (m) closer to the voxels than a plan keeps, so that the next
  /// frame's depth noise does not invalidate a plan that runs along its clearance.
  static constexpr double kCheckSlack = 0.02;

  /// For the scenario's robot, static scene, goal, safe distance, latencies and seed (the controller's settings
  /// for them). Throws veer::InputError when a joint has no finite limits or a static shape is invalid.
  explicit ReplanGlobalPolicy(const Scenario& scenario);
  ~ReplanGlobalPolicy() override;
  ReplanGlobalPolicy(const ReplanGlobalPolicy&) = delete;
  ReplanGlobalPolicy& operator=(const ReplanGlobalPolicy&) = delete;

  Decision step(const PolicyInput& input) override;
  /// Path checks and plans go in the decisions' stage times.
  [[nodiscard]] bool reports_stage_times() const override { return true; }

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace veer::sim
