#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/sim/policy.hpp"
#include "veer/sim/report.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// One camera frame of a run as the replay viewer shows it (world frame, m, s).
struct ReplayFrame {
  double t_s{0.0};                               ///< capture time of the frame
  std::vector<geometry::PlacedShape> links;      ///< the arm's true link shapes at t_s
  std::vector<geometry::PlacedShape> obstacles;  ///< the true obstacle shapes at t_s
  std::vector<geometry::ConvexPolytope> hulls;   ///< the hulls the pipeline made of this frame
  /// The perceived closest arm-hull pair: the policy's when it reported one, else measured by the simulator for
  /// display (padded-free link shapes against the hulls); empty when there is no hull.
  std::optional<ClosestPair> closest;
  double clearance_true{0.0};        ///< m, ground truth at t_s (+inf when there is no obstacle: written as null)
  Action decision{Action::kFollow};  ///< the decision of the cycle that processed this frame
  avoidance::Reason reason{avoidance::Reason::kClear};  ///< why (avoidance::to_string names it)
  double cycle_ms{0.0};                                 ///< that cycle's compute time, ms (pipeline + policy)
};

/// The replay format's name of an action (docs/replay-format.md, `frames[].decision`): "follow", "replan",
/// "slow", "stop": avoidance::to_string, the one name table of the actions; the viewer reads these names.
[[nodiscard]] const char* action_name(Action action);

/// The run as a replay (docs/replay-format.md, "veer-replay" version 1): scenario name, the report as summary,
/// safe distance, static shapes, camera and the frames. `options.timing = false` writes no cycle times.
[[nodiscard]] std::string replay_json(const Scenario& scenario, const Report& report,
                                      std::span<const ReplayFrame> frames, const ReportJsonOptions& options = {});

}  // namespace veer::sim
