#include "support/forearm_scene.hpp"

#include <algorithm>
#include <cmath>

#include "veer/perception/convex_hull.hpp"

namespace veer::test {

geometry::ConvexPolytope forearm_hull(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < n; ++k) {
    points.push_back(kForearmSemiAxes.cwiseProduct(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized()));
  }
  return perception::convex_hull(points);
}

double arm_distance(const geometry::ConvexPolytope& hull, const Eigen::Isometry3d& X_WC) {
  geometry::DistanceCache cache;
  return geometry::distance(geometry::support_map(kArm), X_WC, geometry::support_map(hull),
                            Eigen::Isometry3d::Identity(), {}, cache)
      .distance;
}

Eigen::Isometry3d pose_at_distance(const geometry::ConvexPolytope& hull, std::mt19937& rng, double target) {
  std::normal_distribution<double> g;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  double lo = 0.0;
  double hi = 2.0;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    X.translation() = mid * u;
    (arm_distance(hull, X) < target ? lo : hi) = mid;
  }
  X.translation() = hi * u;
  return X;
}

std::vector<Eigen::Isometry3d> poses(const geometry::ConvexPolytope& hull, Case c, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> separated(0.01, 0.5);
  std::uniform_real_distribution<double> near(1e-6, kNearTouchingMax);
  std::uniform_real_distribution<double> deep(-0.02, -0.001);
  std::vector<Eigen::Isometry3d> out;
  for (int k = 0; k < count; ++k) {
    const double target = c == Case::kSeparated ? separated(rng) : c == Case::kNearTouching ? near(rng) : deep(rng);
    out.push_back(pose_at_distance(hull, rng, target));
  }
  return out;
}

std::vector<Eigen::Isometry3d> warm_sequence(const geometry::ConvexPolytope& hull, int half_length, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::Isometry3d X = pose_at_distance(hull, rng, 0.05);
  std::vector<Eigen::Isometry3d> out{X};
  Eigen::Vector3d heading = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
  for (int k = 1; k < half_length; ++k) {
    heading = (heading + 0.3 * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
    Eigen::Isometry3d next = X;
    next.translation() += 1e-3 * heading;
    next.linear() = next.linear() * Eigen::AngleAxisd(0.1 * M_PI / 180.0, axis).toRotationMatrix();
    const double d = arm_distance(hull, next);
    if (d < 0.005 || d > 0.15) {  // turn back towards the band
      heading = -heading;
      continue;
    }
    X = next;
    out.push_back(X);
  }
  for (int k = static_cast<int>(out.size()) - 2; k > 0; --k) out.push_back(out[k]);
  return out;
}

Certificate certify(const geometry::ConvexPolytope& hull, const Eigen::Isometry3d& X_WC,
                    const geometry::DistanceResult& r) {
  // Arm is A, hull (at the origin) is B.
  const Eigen::Vector3d p_CA = X_WC.inverse() * r.p_WA;
  const double off_arm =
      std::max({0.0, std::hypot(p_CA.x(), p_CA.y()) - kArm.radius, std::abs(p_CA.z()) - 0.5 * kArm.length});
  double off_hull = 0.0;
  const auto v = hull.vertices();
  for (const auto& t : hull.triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    off_hull = std::max(off_hull, n.dot(r.p_WB - v[t[0]]));
  }
  const Eigen::Vector3d n = r.normal_W.normalized();
  const double arm_reach = n.dot(X_WC * kArm.support(X_WC.linear().transpose() * n));
  double hull_low = INFINITY;
  for (const auto& p : v) hull_low = std::min(hull_low, n.dot(p));
  return {hull_low - arm_reach, (r.p_WB - r.p_WA).norm() + off_arm + off_hull};
}

}  // namespace veer::test
