#pragma once
// The settings, warm-start cache and result of a distance query (distance.hpp), apart from the
// templated kernel so that the kernel's parts can name them.

#include <Eigen/Core>
#include <array>
#include <limits>

namespace veer::geometry {

/// How a distance query ended. Every status fills every field of DistanceResult.
enum class DistanceStatus {
  kSeparated,     ///< converged: distance > tolerance, within tolerance of the true distance
  kTouching,      ///< converged: |distance| <= tolerance
  kPenetrating,   ///< converged: distance < -tolerance is minus the penetration depth (within tolerance)
  kAboveCutoff,   ///< stopped early: lower_bound > DistanceOptions::cutoff; distance = lower_bound
  kBounded,       ///< stopped with proven bounds (iteration cap, numerical stall, EPA capacity)
  kInvalidInput,  ///< a pose is not finite: distance = lower_bound = -inf, upper_bound = +inf (fails safe)
};

/// Lower-case name of a status, as the CLI prints it ("separated", "touching", ...).
[[nodiscard]] const char* to_string(DistanceStatus status);

/// Settings of a distance query. Defaults are tuned for shapes of 1e-4 m to 1e3 m.
struct DistanceOptions {
  /// Metres. A converged query's distance is within max(absolute_tolerance, relative_tolerance *
  /// |core distance|) of the true one; core distances below it count as contact (touching or EPA).
  double absolute_tolerance{1e-9};
  double relative_tolerance{1e-12};  ///< unitless, see absolute_tolerance (covers huge scales)
  /// Metres. Stop as soon as the distance is proven to exceed this (status kAboveCutoff).
  double cutoff{std::numeric_limits<double>::infinity()};
  int max_iterations{64};  ///< GJK iterations (support calls) before stopping with kBounded
};

/// Warm-start state of one shape pair, owned by the caller (zero-initialised = cold). Holds the last
/// query's simplex as pairs of support points in each shape's own frame, which stay points of the
/// shapes when they move, so the next query restarts from them. Use one cache per (A, B) pair, in
/// the same order; warm and cold queries give the same answer within the tolerance.
struct DistanceCache {
  std::array<Eigen::Vector3d, 4> a{};  ///< support points of A's core, A's frame (metres)
  std::array<Eigen::Vector3d, 4> b{};  ///< matching support points of B's core, B's frame (metres)
  int count{0};                        ///< simplex size, 0..4; 0 = cold start
  int hint_a{-1};                      ///< A's support hint (last support vertex of a polytope), -1 = none
  int hint_b{-1};                      ///< B's support hint, -1 = none
  /// Forgets everything: the next query starts cold.
  void reset() { *this = DistanceCache{}; }
};

/// Outcome of a distance query; all points and directions are in the world frame W.
struct DistanceResult {
  DistanceStatus status{DistanceStatus::kInvalidInput};  ///< see DistanceStatus
  /// Signed distance in metres: the gap between the shapes, or minus the penetration depth.
  double distance{-std::numeric_limits<double>::infinity()};
  double lower_bound{-std::numeric_limits<double>::infinity()};  ///< metres, proven: true distance >= this
  double upper_bound{std::numeric_limits<double>::infinity()};   ///< metres, proven: true distance <= this
  Eigen::Vector3d p_WA{Eigen::Vector3d::Zero()};                 ///< witness point on A (W); on A's surface
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};  ///< witness point on B (W); distance = (p_WB - p_WA)·normal_W
  /// Unit, W: translating B along it increases the distance at rate 1 (from A towards B when apart).
  Eigen::Vector3d normal_W{Eigen::Vector3d::UnitZ()};
  int iterations{0};              ///< GJK iterations (one support call of each shape each)
  int penetration_iterations{0};  ///< EPA support calls (0 unless the cores overlap)
};

}  // namespace veer::geometry
