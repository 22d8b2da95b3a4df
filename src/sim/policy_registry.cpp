// The policies built into veer: the avoidance controller (the default) and the baseline without avoidance.
#include <algorithm>
#include <array>

#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/follow_path_policy.hpp"
#include "veer/sim/policy.hpp"

namespace veer::sim {
namespace {

std::unique_ptr<Policy> make_follow_path(const Scenario& /*scenario*/) { return std::make_unique<FollowPathPolicy>(); }
std::unique_ptr<Policy> make_avoidance(const Scenario& scenario) { return std::make_unique<AvoidancePolicy>(scenario); }

constexpr std::array kPolicies = {
    PolicyInfo{"avoid",
               "veer's avoidance controller: monitor, path check, local goal and re-plan through the camera (default)",
               true, &make_avoidance},
    PolicyInfo{"none", "no avoidance: follows the global path whatever the camera sees (baseline)", false,
               &make_follow_path},
};

}  // namespace

std::span<const PolicyInfo> policies() { return kPolicies; }

const PolicyInfo* find_policy(std::string_view name) {
  const auto it = std::find_if(kPolicies.begin(), kPolicies.end(), [&](const PolicyInfo& p) { return name == p.name; });
  return it == kPolicies.end() ? nullptr : &*it;
}

const PolicyInfo* default_policy() {
  const auto it = std::find_if(kPolicies.begin(), kPolicies.end(), [](const PolicyInfo& p) { return p.avoids; });
  return it == kPolicies.end() ? nullptr : &*it;
}

}  // namespace veer::sim
