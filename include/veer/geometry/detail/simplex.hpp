#pragma once

#include <Eigen/Core>
#include <array>

namespace veer::geometry::detail {

/// The point of a simplex (1 to 4 points) closest to the origin, as GJK's sub-algorithm needs it:
/// the smallest sub-simplex whose hull contains that point, and its barycentric weights.
struct SimplexSolution {
  int count{0};                    ///< number of points kept, 1..4 (4: the origin is inside the tetrahedron)
  std::array<int, 4> index{};      ///< indices (into the input) of the points kept, ascending
  std::array<double, 4> lambda{};  ///< barycentric weight of each kept point, each in [0, 1], summing to 1
  Eigen::Vector3d v{Eigen::Vector3d::Zero()};  ///< the closest point, sum of lambda[k] * w[index[k]]
};

/// Closest point to the origin of the simplex spanned by w[0 .. count), count in 1..4, by the signed
/// volume method (Montanari, Petrinic, Barbieri, "Improving the GJK algorithm for faster and more
/// reliable distance queries between convex objects", ACM TOG 36(3), 2017): barycentric weights come
/// from signed volumes/areas projected on the best-conditioned axes, and degenerate (flat, collinear,
/// repeated) simplices fall back to their faces/edges instead of dividing by a vanishing determinant.
/// `newest_last` states GJK's precondition: w[count-1] was just added, and with v the closest point
/// of w[0 .. count-1), v·w[count-1] < v·v. Then the closest point cannot lie on that previous
/// facet (moving from v towards the new point gets closer), so the facet is not searched again.
[[nodiscard]] SimplexSolution closest_point_to_origin(const std::array<Eigen::Vector3d, 4>& w, int count,
                                                      bool newest_last = false);

}  // namespace veer::geometry::detail
