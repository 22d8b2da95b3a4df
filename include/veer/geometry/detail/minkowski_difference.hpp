#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "veer/geometry/detail/segment_pair.hpp"
#include "veer/geometry/support_map.hpp"

namespace veer::geometry::detail {

/// A point of the Minkowski difference of two cores, with the support points it came from.
struct SupportPoint {
  Eigen::Vector3d w{Eigen::Vector3d::Zero()};  ///< a - b, both in A's frame (metres)
  Eigen::Vector3d a{Eigen::Vector3d::Zero()};  ///< point of A's core, A's frame
  Eigen::Vector3d b{Eigen::Vector3d::Zero()};  ///< point of B's core, B's own frame (so it survives a motion)
};

/// The Minkowski difference A ⊖ B of the cores of two support maps, evaluated in A's frame: GJK and
/// EPA run there so that only B's directions and points are rotated (one rotation each way per call).
/// Holds references: `a` and `b` must outlive it.
template <SupportMap A, SupportMap B>
class MinkowskiDifference {
 public:
  /// `X_WA` and `X_WB` are the poses of A's and B's frames in a common frame W; B's pose in A's
  /// frame, X_AB = X_WA⁻¹ X_WB, is formed once here.
  MinkowskiDifference(const A& a, const B& b, const Eigen::Isometry3d& X_WA, const Eigen::Isometry3d& X_WB)
      : a_(a), b_(b) {
    const auto R_AW = X_WA.linear().transpose();
    R_AB_.noalias() = R_AW * X_WB.linear();
    p_AB_.noalias() = R_AW * (X_WB.translation() - X_WA.translation());
  }

  /// True when B's pose relative to A holds only finite numbers. A NaN or infinity in either pose
  /// given to the constructor makes some entry of the products that form it NaN or infinite (never
  /// finite again), so this also checks both poses (an isometry's constant last row is never read).
  [[nodiscard]] bool relative_pose_is_finite() const {
    // x * 0 is 0 for finite x and NaN otherwise, so one sum decides (four partial sums: a short
    // dependency chain on every query's path).
    const double* r = R_AB_.data();
    const double zero = ((r[0] * 0.0 + r[1] * 0.0) + (r[2] * 0.0 + r[3] * 0.0)) +
                        ((r[4] * 0.0 + r[5] * 0.0) + (r[6] * 0.0 + r[7] * 0.0)) +
                        ((r[8] * 0.0 + p_AB_[0] * 0.0) + (p_AB_[1] * 0.0 + p_AB_[2] * 0.0));
    return zero == 0.0;
  }
  /// Support point of A ⊖ B in direction `d` (A's frame, need not be unit): the support of A along d
  /// minus the support of B along -d. `hint_a` and `hint_b` are the maps' hints (see SupportMap).
  [[nodiscard]] SupportPoint support(const Eigen::Vector3d& d, int& hint_a, int& hint_b) const {
    SupportPoint s;
    s.a = a_.support(d, hint_a);
    s.b = b_.support(-direction_to_b(d), hint_b);
    s.w = s.a - to_a(s.b);
    return s;
  }
  /// As support(), for a direction close to the one the hints answered last (the first support
  /// call of a warm-started query; see near_support()). Same answer.
  [[nodiscard]] SupportPoint support_near(const Eigen::Vector3d& d, int& hint_a, int& hint_b) const {
    SupportPoint s;
    s.a = near_support(a_, d, hint_a);
    s.b = near_support(b_, -direction_to_b(d), hint_b);
    s.w = s.a - to_a(s.b);
    return s;
  }
  /// A point given in B's frame, expressed in A's frame.
  [[nodiscard]] Eigen::Vector3d to_a(const Eigen::Vector3d& p_B) const { return R_AB_ * p_B + p_AB_; }
  /// A point given in A's frame, expressed in B's frame.
  [[nodiscard]] Eigen::Vector3d to_b(const Eigen::Vector3d& p_A) const { return R_AB_.transpose() * (p_A - p_AB_); }
  /// The difference's point for a support pair stored earlier (after B moved relative to A).
  [[nodiscard]] SupportPoint rebuild(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return {a - to_a(b), a, b};
  }
  /// A direction given in A's frame, expressed in B's frame.
  [[nodiscard]] Eigen::Vector3d direction_to_b(const Eigen::Vector3d& d_A) const { return R_AB_.transpose() * d_A; }
  /// B's pose in A's frame, X_AB.
  [[nodiscard]] Eigen::Isometry3d pose_of_b() const {
    Eigen::Isometry3d X_AB = Eigen::Isometry3d::Identity();
    X_AB.linear() = R_AB_;
    X_AB.translation() = p_AB_;
    return X_AB;
  }
  /// Closest points of A's spine and B's spine (both in A's frame; see Spine).
  [[nodiscard]] SegmentPairClosest spine_pair() const {
    const Spine sa = a_.spine();
    const Spine sb = b_.spine();
    return closest_points_of_segments(sa.a, sa.b, to_a(sb.a), to_a(sb.b));
  }

 private:
  const A& a_;
  const B& b_;
  Eigen::Matrix3d R_AB_;
  Eigen::Vector3d p_AB_;
};

}  // namespace veer::geometry::detail
