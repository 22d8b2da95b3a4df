// Ground truth for path checks: brute-force distances of a robot's padded link shapes to obstacle
// shapes, and dense sampling of a piecewise-linear joint path.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <span>

#include "veer/geometry/shape.hpp"
#include "veer/robot/collision_model.hpp"
#include "veer/robot/forward_kinematics.hpp"
#include "veer/robot/kinematic_chain.hpp"
#include "veer/robot/motion_bound.hpp"

namespace veer::test {

/// Smallest distance (m) of the padded link shapes at `poses` to the shapes `obstacles`, each grown by
/// `margin`: brute force over all pairs, cold GJK through the variant interface. `link`, when given,
/// receives the link of the closest shape.
double brute_force_distance(const robot::CollisionModel& model, const robot::LinkPoses& poses,
                            std::span<const geometry::PlacedShape> obstacles, double margin, int* link = nullptr);

/// What dense sampling of a path found.
struct DenseTruth {
  bool collides{false};  ///< some sample's brute-force distance is < 0
  double first_s{0.0};   ///< arc length (joint space) of the first colliding sample
  double min_clearance{std::numeric_limits<double>::infinity()};  ///< smallest distance over the samples, m
  int samples{0};                                                 ///< samples taken
};

/// Ground truth by dense sampling of the piecewise-linear path `waypoints`: samples so close that no
/// point of any padded link moves more than `resolution_m` between two of them (robot::MotionBound,
/// uniform form). With `stop_at_first`, stops at the first sample whose brute-force distance to
/// `obstacles` (grown by `margin`) is < 0.
DenseTruth dense_truth(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                       const robot::MotionBound& bound, std::span<const Eigen::VectorXd> waypoints,
                       std::span<const geometry::PlacedShape> obstacles, double margin, double resolution_m,
                       bool stop_at_first = true);

}  // namespace veer::test
