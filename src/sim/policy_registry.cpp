// The policies built into veer: the avoidance controller (the default), the baseline without avoidance and the
// industry's baselines (speed and separation monitoring on the path; halt and re-plan globally).
#include <algorithm>
#include <array>

#include "replan_global_policy.hpp"
#include "ssm_stop_policy.hpp"
#include "veer/sim/avoidance_policy.hpp"
#include "veer/sim/follow_path_policy.hpp"
#include "veer/sim/policy.hpp"

namespace veer::sim {
namespace {

std::unique_ptr<Policy> make_follow_path(const Scenario& /*scenario*/) { return std::make_unique<FollowPathPolicy>(); }
std::unique_ptr<Policy> make_avoidance(const Scenario& scenario) { return std::make_unique<AvoidancePolicy>(scenario); }
std::unique_ptr<Policy> make_ssm_stop(const Scenario& scenario) { return std::make_unique<SsmStopPolicy>(scenario); }
std::unique_ptr<Policy> make_replan_global(const Scenario& scenario) {
  return std::make_unique<ReplanGlobalPolicy>(scenario);
}

constexpr std::array kPolicies = {
    PolicyInfo{"avoid",
               "veer's avoidance controller: monitor, path check, local goal and re-plan through the camera (default)",
               true, &make_avoidance},
    PolicyInfo{"none", "no avoidance: follows the global path whatever the camera sees (baseline)", false,
               &make_follow_path},
    PolicyInfo{"ssm_stop",
               "speed and separation monitoring on the unchanged path: slow, stop, resume when clear (baseline)", true,
               &make_ssm_stop},
    PolicyInfo{"replan_global",
               "halt when the path ahead is blocked, re-plan the whole path (RRT-Connect, FCL octree), resume "
               "(baseline)",
               true, &make_replan_global},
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
