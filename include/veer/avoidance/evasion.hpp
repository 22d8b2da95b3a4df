#pragma once

#include <array>

namespace veer::avoidance {

/// The candidates of a step aside (Reason::kEvading) and what one must gain. When stopping would leave the arm
/// where an obstacle is (or is coming), the controller tries nearby configurations: points of the executed path
/// a little behind and ahead of the arm, and the arm's configuration with one joint moved at a time; it takes the
/// one with the most clearance from where the obstacles may be that a proven-free straight motion reaches.
struct EvasionSettings {
  /// Arc lengths (rad) from the arm along the executed path, behind (< 0) and ahead (> 0), in the order tried.
  std::array<double, 6> path_offsets_rad{-0.15, -0.3, -0.5, 0.15, 0.3, 0.5};
  /// Offsets (rad) applied to one joint at a time, every joint, in the order tried.
  std::array<double, 6> joint_offsets_rad{0.25, -0.25, 0.5, -0.5, 0.8, -0.8};
  /// Points of the straight motion to a candidate (fractions of the way) whose clearance also counts, so that a
  /// target beyond the obstacle's path is no way out.
  std::array<double, 2> probe_fractions{1.0 / 3.0, 2.0 / 3.0};
  /// A candidate that cannot reach the safe distance must gain at least this much clearance (m); a step aside
  /// under way is kept while its target keeps its clearance within this much.
  double min_gain_m{0.03};
};

}  // namespace veer::avoidance
