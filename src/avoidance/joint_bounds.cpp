#include "veer/avoidance/joint_bounds.hpp"

#include <cmath>

#include "veer/error.hpp"

namespace veer::avoidance {

planning::JointBounds joint_bounds(const robot::KinematicChain& chain, const std::string& who) {
  planning::JointBounds b{Eigen::VectorXd(chain.dof()), Eigen::VectorXd(chain.dof())};
  for (int j = 0; j < chain.dof(); ++j) {
    b.lower[j] = chain.lower_limits()[j];
    b.upper[j] = chain.upper_limits()[j];
    if (!std::isfinite(b.lower[j]) || !std::isfinite(b.upper[j]) || !(b.lower[j] < b.upper[j])) {
      throw InputError(who + ": joint " + chain.dof_names()[j] +
                       " needs finite, increasing position limits for planning");
    }
  }
  return b;
}

}  // namespace veer::avoidance
