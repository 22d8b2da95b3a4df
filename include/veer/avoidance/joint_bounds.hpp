#pragma once

#include <string>

#include "veer/planning/local_planner.hpp"
#include "veer/robot/kinematic_chain.hpp"

namespace veer::avoidance {

/// The chain's joint position limits as the box the planners sample in. Throws veer::InputError naming
/// `who` and the joint when a limit is missing (continuous joint), non-finite or not increasing: a
/// planner cannot sample an unbounded joint.
[[nodiscard]] planning::JointBounds joint_bounds(const robot::KinematicChain& chain, const std::string& who);

}  // namespace veer::avoidance
