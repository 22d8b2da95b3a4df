// The forearm scene of the geometry benchmark and the FCL agreement test: a forearm-sized cylinder
// against the hull of points on a human-forearm ellipsoid, and pose sets for separated, near-touching,
// penetrating and warm-started (1 mm per step) queries. Fixed seeds: same poses on every run.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/geometry/cylinder.hpp"
#include "veer/geometry/distance.hpp"

namespace veer::test {

inline const geometry::Cylinder kArm{0.06, 0.35};                 // radius, length (m)
inline const Eigen::Vector3d kForearmSemiAxes{0.05, 0.08, 0.25};  // m
inline constexpr double kNearTouchingMax = 1e-3;                  // m

/// Hull of `n` random points on the forearm ellipsoid (every such point is a hull vertex).
geometry::ConvexPolytope forearm_hull(int n, unsigned seed);

/// Signed distance of the arm at X_WC to the hull at the origin (tight tolerance, cold).
double arm_distance(const geometry::ConvexPolytope& hull, const Eigen::Isometry3d& X_WC);

/// A random arm pose whose centre lies on a random ray from the hull's centre, at the point of the
/// ray where the signed distance equals `target` (bisection: the distance grows along the ray).
Eigen::Isometry3d pose_at_distance(const geometry::ConvexPolytope& hull, std::mt19937& rng, double target);

enum class Case { kSeparated, kNearTouching, kPenetrating };

/// `count` poses of the arm for a case: (a) 0.01-0.5 m apart, (b) 0-1 mm apart, (c) 1-20 mm deep.
std::vector<Eigen::Isometry3d> poses(const geometry::ConvexPolytope& hull, Case c, int count, unsigned seed);

/// A closed loop of poses, each 1 mm (translation) and 0.1 degree (rotation) from the previous,
/// wandering 5-150 mm from the hull: out along a random walk, then back the same way.
std::vector<Eigen::Isometry3d> warm_sequence(const geometry::ConvexPolytope& hull, int half_length, unsigned seed);

/// Proven interval [lower, upper] of the true distance from a result's witnesses and normal,
/// checked without GJK: the witness gap (plus how far the points stray off their shapes) bounds it
/// from above, the separation of the two shapes along the normal (closed-form cylinder support,
/// full vertex scan of the hull) from below. Only for separated results.
struct Certificate {
  double lower;
  double upper;
};

/// The certificate of result `r` of the arm at X_WC (shape A) against the hull at the origin (B).
Certificate certify(const geometry::ConvexPolytope& hull, const Eigen::Isometry3d& X_WC,
                    const geometry::DistanceResult& r);

}  // namespace veer::test
