#include "support/dense_truth.hpp"

#include <algorithm>
#include <cmath>

#include "veer/geometry/distance.hpp"

namespace veer::test {

double brute_force_distance(const robot::CollisionModel& model, const robot::LinkPoses& poses,
                            std::span<const geometry::PlacedShape> obstacles, double margin, int* link) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : model.shapes) {
    const geometry::PlacedShape a{s.shape, poses.X_WL[s.link] * s.X_LS, s.padding};
    for (const auto& o : obstacles) {
      geometry::PlacedShape b = o;
      b.margin += margin;
      geometry::DistanceCache cache;
      const double d = geometry::distance(a, b, geometry::DistanceOptions{}, cache).distance;
      if (d < best) {
        best = d;
        if (link != nullptr) *link = s.link;
      }
    }
  }
  return best;
}

DenseTruth dense_truth(const robot::KinematicChain& chain, const robot::CollisionModel& model,
                       const robot::MotionBound& bound, std::span<const Eigen::VectorXd> waypoints,
                       std::span<const geometry::PlacedShape> obstacles, double margin, double resolution_m,
                       bool stop_at_first) {
  DenseTruth truth;
  robot::LinkPoses poses(chain);
  double s0 = 0.0;
  const int segments = std::max(1, static_cast<int>(waypoints.size()) - 1);
  for (int seg = 0; seg < segments; ++seg) {
    const Eigen::VectorXd& a = waypoints[seg];
    const Eigen::VectorXd& b = waypoints.size() == 1 ? a : waypoints[seg + 1];
    const double travel =
        bound.bound(std::span<const double>(a.data(), a.size()), std::span<const double>(b.data(), b.size()));
    const int n = std::max(1, static_cast<int>(std::ceil(travel / resolution_m)));
    const double length = (b - a).norm();
    for (int i = seg == 0 ? 0 : 1; i <= n; ++i) {
      const double f = static_cast<double>(i) / n;
      const Eigen::VectorXd q = i == n ? b : Eigen::VectorXd(a + f * (b - a));
      robot::forward_kinematics(chain, std::span<const double>(q.data(), q.size()), poses);
      const double d = brute_force_distance(model, poses, obstacles, margin);
      ++truth.samples;
      truth.min_clearance = std::min(truth.min_clearance, d);
      if (d < 0.0 && !truth.collides) {
        truth.collides = true;
        truth.first_s = s0 + f * length;
        if (stop_at_first) return truth;
      }
    }
    s0 += length;
  }
  return truth;
}

}  // namespace veer::test
