// Brute-force references for the distance tests: independent of GJK/EPA and of each other's code.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "veer/geometry/convex_polytope.hpp"
#include "veer/perception/convex_hull.hpp"

namespace veer::geometry::test {

// Distance from p to the segment [a, b] (clamped projection).
inline double point_segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len_sq = ab.squaredNorm();
  const double t = len_sq == 0.0 ? 0.0 : std::clamp((p - a).dot(ab) / len_sq, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// Distance between segments [a0, a1] and [b0, b1]: the distance is convex in the two parameters,
// so nested ternary searches converge to it (to ~1e-13 relative after 200 halvings each).
inline double segment_segment_distance(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                                       const Eigen::Vector3d& b1) {
  auto inner = [&](double s) { return point_segment_distance(a0 + s * (a1 - a0), b0, b1); };
  double lo = 0.0;
  double hi = 1.0;
  for (int k = 0; k < 200; ++k) {
    const double m1 = lo + (hi - lo) / 3.0;
    const double m2 = hi - (hi - lo) / 3.0;
    if (inner(m1) < inner(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({inner(0.5 * (lo + hi)), inner(0.0), inner(1.0)});
}

// Distance from p to the triangle (a, b, c): the projection when it falls inside, else the nearest edge.
inline double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  double best =
      std::min({point_segment_distance(p, a, b), point_segment_distance(p, b, c), point_segment_distance(p, c, a)});
  const double nn = n.squaredNorm();
  if (nn > 0.0) {
    const Eigen::Vector3d q = p - (p - a).dot(n) / nn * n;
    const bool inside =
        (b - a).cross(q - a).dot(n) >= 0.0 && (c - b).cross(q - b).dot(n) >= 0.0 && (a - c).cross(q - c).dot(n) >= 0.0;
    if (inside) best = std::min(best, (p - q).norm());
  }
  return best;
}

inline std::vector<Eigen::Vector3d> world_vertices(const ConvexPolytope& p, const Eigen::Isometry3d& X_WP) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& v : p.vertices()) out.push_back(X_WP * v);
  return out;
}

// Signed distance between two full-dimensional polytopes through their Minkowski difference
// D = conv{a_i - b_j}, built by Qhull: outside D, the distance from the origin to D's triangles;
// inside, minus the smallest distance from the origin to D's face planes (the penetration depth).
inline double polytope_signed_distance(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  std::vector<Eigen::Vector3d> diff;
  for (const auto& p : a) {
    for (const auto& q : b) diff.push_back(p - q);
  }
  const ConvexPolytope d = perception::convex_hull(diff);
  const auto v = d.vertices();
  double min_plane = std::numeric_limits<double>::infinity();
  double min_tri = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (const auto& t : d.triangles()) {
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    const double plane = n.dot(v[t[0]]);  // > 0: origin on the inner side
    if (plane < 0.0) inside = false;
    min_plane = std::min(min_plane, plane);
    min_tri = std::min(min_tri, point_triangle_distance(Eigen::Vector3d::Zero(), v[t[0]], v[t[1]], v[t[2]]));
  }
  return inside ? -min_plane : min_tri;
}

// Penetration depth by the separating-axis search: over the face normals of both polytopes and the
// cross products of every edge pair, the smallest translation of B along an axis u that separates,
// h_A(u) - min_j b_j·u, minimised over the axes (both signs). Exact for polytopes.
inline double sat_penetration_depth(const std::vector<Eigen::Vector3d>& a, const ConvexPolytope& pa,
                                    const std::vector<Eigen::Vector3d>& b, const ConvexPolytope& pb) {
  std::vector<Eigen::Vector3d> axes;
  auto add_faces = [&axes](const std::vector<Eigen::Vector3d>& v, const ConvexPolytope& p) {
    for (const auto& t : p.triangles()) axes.push_back((v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]));
  };
  add_faces(a, pa);
  add_faces(b, pb);
  auto edges = [](const ConvexPolytope& p) {
    std::vector<std::pair<int, int>> e;
    for (int i = 0; i < p.vertex_count(); ++i) {
      for (int j : p.neighbours(i)) {
        if (i < j) e.emplace_back(i, j);
      }
    }
    return e;
  };
  for (const auto& [i, j] : edges(pa)) {
    for (const auto& [k, l] : edges(pb)) axes.push_back((a[j] - a[i]).cross(b[l] - b[k]));
  }
  double depth = std::numeric_limits<double>::infinity();
  for (Eigen::Vector3d u : axes) {
    if (u.norm() < 1e-12) continue;
    u.normalize();
    for (int sign : {1, -1}) {
      const Eigen::Vector3d axis = sign * u;
      double ha = -std::numeric_limits<double>::infinity();
      double lb = std::numeric_limits<double>::infinity();
      for (const auto& p : a) ha = std::max(ha, p.dot(axis));
      for (const auto& q : b) lb = std::min(lb, q.dot(axis));
      depth = std::min(depth, ha - lb);
    }
  }
  return depth;
}

// The minimum of `value` over the great circle perpendicular to unit `e`: `samples` evenly spaced directions, then
// golden-section refinement of the best three within one spacing of each (`refinements` steps). Every value is
// `value` at some direction: an upper bound of the circle's minimum.
template <typename Value>
double great_circle_minimum(const Value& value, const Eigen::Vector3d& e, int samples, int refinements) {
  constexpr double kTwoPi = 6.283185307179586;
  const Eigen::Vector3d c1 = e.unitOrthogonal();
  const Eigen::Vector3d c2 = e.cross(c1);
  auto on_circle = [&](double phi) { return value(Eigen::Vector3d(std::cos(phi) * c1 + std::sin(phi) * c2)); };
  std::vector<std::pair<double, double>> ring;
  for (int k = 0; k < samples; ++k) ring.emplace_back(on_circle(kTwoPi * k / samples), kTwoPi * k / samples);
  std::partial_sort(ring.begin(), ring.begin() + 3, ring.end());
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 3; ++s) {
    double lo = ring[s].second - kTwoPi / samples;
    double hi = ring[s].second + kTwoPi / samples;
    for (int k = 0; k < refinements; ++k) {
      const double m1 = lo + (hi - lo) * 0.381966011250105;
      const double m2 = hi - (hi - lo) * 0.381966011250105;
      if (on_circle(m1) < on_circle(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    best = std::min({best, ring[s].first, on_circle(0.5 * (lo + hi))});
  }
  return best;
}

// Penetration depth of a cylinder (radius, half_length, along z of X_WC) and a convex polytope (its
// world vertices) as the smallest separating translation h(u) = h_C(u) + max_j(-v_j·u) over the
// directions u where it can be least, by the features that touch at the end (no GJK or EPA): minus a
// face normal of the polytope (the cylinder against a face); the great circle perpendicular to each
// polytope edge (the cylinder against an edge: a dense sample, then golden-section refinement of
// the best few); and, for each vertex, the cylinder's radial and axial directions through it.
// Every value is h at some direction, an upper bound of the depth; the true minimum is among them.
inline double cylinder_polytope_depth(double radius, double half_length, const Eigen::Isometry3d& X_WC,
                                      const std::vector<Eigen::Vector3d>& vertices, const ConvexPolytope& polytope) {
  auto value = [&](const Eigen::Vector3d& u) {
    const Eigen::Vector3d u_C = X_WC.linear().transpose() * u;
    double back = -std::numeric_limits<double>::infinity();
    for (const auto& v : vertices) back = std::max(back, -v.dot(u));
    return X_WC.translation().dot(u) + radius * std::hypot(u_C.x(), u_C.y()) + half_length * std::abs(u_C.z()) + back;
  };
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : polytope.triangles()) {
    const Eigen::Vector3d& a = vertices[t[0]];
    best = std::min(best, value(-(vertices[t[1]] - a).cross(vertices[t[2]] - a).normalized()));
  }
  const Eigen::Vector3d axis = X_WC.linear().col(2);
  for (const auto& v : vertices) {
    const Eigen::Vector3d off = v - X_WC.translation();
    const Eigen::Vector3d radial = off - off.dot(axis) * axis;
    if (radial.norm() > 0.0) best = std::min(best, value(radial.normalized()));
    best = std::min({best, value(axis), value(-axis)});
  }
  constexpr int kSamples = 360;
  for (int i = 0; i < polytope.vertex_count(); ++i) {
    for (int j : polytope.neighbours(i)) {
      if (j < i) continue;
      const Eigen::Vector3d e = (vertices[j] - vertices[i]).normalized();
      best = std::min(best, great_circle_minimum(value, e, kSamples, 70));
    }
  }
  return best;
}

// Hull of n random points in a box of half-size `half` around the origin.
inline ConvexPolytope random_polytope(std::mt19937& rng, int n, double half) {
  std::uniform_real_distribution<double> u(-half, half);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < n; ++k) pts.emplace_back(u(rng), u(rng), u(rng));
  return perception::convex_hull(pts);
}

// Hull of n points on the ellipsoid with semi-axes (ax, ay, az) (the benchmark's forearm shape).
inline ConvexPolytope ellipsoid_polytope(std::mt19937& rng, int n, const Eigen::Vector3d& semi_axes) {
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    pts.push_back(semi_axes.cwiseProduct(d));
  }
  return perception::convex_hull(pts);
}

inline Eigen::Isometry3d random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::normal_distribution<double> g;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

}  // namespace veer::geometry::test
