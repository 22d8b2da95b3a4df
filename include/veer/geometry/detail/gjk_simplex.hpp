#pragma once
// GJK's working simplex. Part of the distance kernel, not API: installed only because the
// templated distance() includes it.

#include <Eigen/Core>
#include <array>

#include "veer/geometry/detail/minkowski_difference.hpp"
#include "veer/geometry/detail/simplex.hpp"

namespace veer::geometry::detail {

// GJK's simplex as parallel arrays (the sub-algorithm reads only w), compacted in place.
struct GjkSimplex {
  std::array<Eigen::Vector3d, 4> w;  // a - b, A's frame
  std::array<Eigen::Vector3d, 4> a;  // A's core support points, A's frame
  std::array<Eigen::Vector3d, 4> b;  // B's core support points, B's frame
  int n{0};

  void push(const SupportPoint& p) {
    w[n] = p.w;
    a[n] = p.a;
    b[n] = p.b;
    ++n;
  }
  void pop() { --n; }
  // The closest point to the origin and its sub-simplex (indices ascending); see
  // closest_point_to_origin for `newest_last`.
  [[nodiscard]] SimplexSolution solve(bool newest_last) const { return closest_point_to_origin(w, n, newest_last); }
  // Keeps only the sub-simplex of `sol` (compacted in place, safe as indices ascend) and re-indexes it.
  void keep(SimplexSolution& sol) {
    for (int k = 0; k < sol.count; ++k) {
      const int from = sol.index[k];
      if (from != k) {
        w[k] = w[from];
        a[k] = a[from];
        b[k] = b[from];
      }
      sol.index[k] = k;
    }
    n = sol.count;
  }
};

}  // namespace veer::geometry::detail
