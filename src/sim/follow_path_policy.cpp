#include "veer/sim/follow_path_policy.hpp"

namespace veer::sim {

Decision FollowPathPolicy::step(const PolicyInput& /*input*/) {
  Decision d;
  d.action = Action::kFollow;
  d.reason = "no avoidance";
  return d;
}

}  // namespace veer::sim
