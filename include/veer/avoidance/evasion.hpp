#pragma once

#include <array>

namespace veer::avoidance {

/// The candidates of a step aside (Reason::kEvading) and its preference for the one under way. When stopping would
/// leave the arm where an obstacle is (or is coming), the controller tries nearby configurations: points of the
/// executed path a little behind and ahead of the arm, and the arm's configuration with one joint moved at a time;
/// it takes the one with the best forecast clearance that a proven-free straight motion reaches.
struct EvasionSettings {
  /// Arc lengths (rad) from the arm along the executed path, behind (< 0) and ahead (> 0), in the order tried.
  std::array<double, 6> path_offsets_rad{-0.15, -0.3, -0.5, 0.15, 0.3, 0.5};
  /// Offsets (rad) applied to one joint at a time, every joint, in the order tried.
  std::array<double, 6> joint_offsets_rad{0.25, -0.25, 0.5, -0.5, 0.8, -0.8};
  /// A step aside under way is preferred to a new one by this much forecast clearance (m), so that noise does not
  /// switch the arm from one to the next.
  double min_gain_m{0.03};
};

}  // namespace veer::avoidance
