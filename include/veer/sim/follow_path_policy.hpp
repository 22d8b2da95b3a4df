#pragma once

#include "veer/sim/policy.hpp"

namespace veer::sim {

/// The baseline without any avoidance (`--policy none`): always follows the global path at the scenario's
/// speed, whatever the camera sees. It shows what happens without veer; runs with it are reported as
/// "no avoidance".
class FollowPathPolicy final : public Policy {
 public:
  /// Always kFollow at full speed (a default Decision).
  Decision step(const PolicyInput& input) override;
};

}  // namespace veer::sim
