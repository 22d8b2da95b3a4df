#include "veer/sim/follow_path_policy.hpp"

namespace veer::sim {

Decision FollowPathPolicy::step(const PolicyInput& /*input*/) {
  return Decision();  // follow at full speed
}

}  // namespace veer::sim
