// Signed-volume sub-algorithm of GJK (Montanari et al. 2017, section 3).
#include "veer/geometry/detail/simplex.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace veer::geometry::detail {
namespace {

using Points = std::array<Eigen::Vector3d, 4>;

// True when a and b are both strictly positive or both strictly negative; a zero never matches,
// so a point exactly on a facet's plane sends the search to that facet (which contains it).
// Bitwise operators: no branches (the outcome is unpredictable inside GJK).
bool same_sign(double a, double b) { return ((a > 0.0) & (b > 0.0)) | ((a < 0.0) & (b < 0.0)); }

SimplexSolution vertex(const Points& w, int i) {
  SimplexSolution s;
  s.count = 1;
  s.index[0] = i;
  s.lambda[0] = 1.0;
  s.v = w[i];
  return s;
}

// Segment w[i] w[j]: the origin's projection on the line, clamped to the segment.
SimplexSolution segment(const Points& w, int i, int j) {
  const Eigen::Vector3d t = w[j] - w[i];
  const double tt = t.squaredNorm();
  if (tt == 0.0) return vertex(w, j);  // repeated point
  const double u = -w[i].dot(t) / tt;
  if (u <= 0.0) return vertex(w, i);
  if (u >= 1.0) return vertex(w, j);
  SimplexSolution s;
  s.count = 2;
  s.index = {i, j, 0, 0};
  s.lambda = {1.0 - u, u, 0.0, 0.0};
  s.v = (1.0 - u) * w[i] + u * w[j];
  return s;
}

// Keeps the candidate closer to the origin.
void keep_closest(SimplexSolution& best, double& best_sq, const SimplexSolution& candidate) {
  const double sq = candidate.v.squaredNorm();
  if (sq < best_sq) {
    best = candidate;
    best_sq = sq;
  }
}

// Signed areas of the triangles (p b c), (a p c), (a b p) projected on the coordinate plane (X, Y):
// the barycentric numerators of p in the triangle (a b c) with that plane's orientation.
template <int X, int Y>
std::array<double, 3> projected_areas(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                      const Eigen::Vector3d& p) {
  auto area = [](double ux, double uy, double vx, double vy, double wx, double wy) {
    return (vx - ux) * (wy - uy) - (vy - uy) * (wx - ux);
  };
  return {area(p[X], p[Y], b[X], b[Y], c[X], c[Y]), area(a[X], a[Y], p[X], p[Y], c[X], c[Y]),
          area(a[X], a[Y], b[X], b[Y], p[X], p[Y])};
}

// Triangle w[i] w[j] w[k] (S2D). With `newest_last`, w[k] is GJK's newest point and the edge
// w[i] w[j] (the previous simplex) cannot hold the closest point, so it is not searched.
SimplexSolution triangle(const Points& w, int i, int j, int k, bool newest_last) {
  const Eigen::Vector3d& a = w[i];
  const Eigen::Vector3d& b = w[j];
  const Eigen::Vector3d& c = w[k];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  if (nn > 0.0) {
    // Projection of the origin on the triangle's plane, then signed areas in the coordinate plane
    // where the triangle's projection is largest (|n_axis| maximal): best-conditioned 2D problem.
    const Eigen::Vector3d p0 = (a.dot(n) / nn) * n;
    const Eigen::Vector3d m = n.cwiseAbs();
    const int axis = m.x() >= m.y() ? (m.x() >= m.z() ? 0 : 2) : (m.y() >= m.z() ? 1 : 2);
    const double mu = n[axis];
    const std::array<double, 3> area = axis == 0   ? projected_areas<1, 2>(a, b, c, p0)
                                       : axis == 1 ? projected_areas<2, 0>(a, b, c, p0)
                                                   : projected_areas<0, 1>(a, b, c, p0);
    const double c0 = area[0];
    const double c1 = area[1];
    const double c2 = area[2];
    const bool in0 = same_sign(mu, c0);
    const bool in1 = same_sign(mu, c1);
    const bool in2 = same_sign(mu, c2);
    if (in0 && in1 && in2) {
      SimplexSolution s;
      s.count = 3;
      s.index = {i, j, k, 0};
      const double inv = 1.0 / mu;
      s.lambda = {c0 * inv, c1 * inv, c2 * inv, 0.0};
      s.v = s.lambda[0] * a + s.lambda[1] * b + s.lambda[2] * c;
      return s;
    }
    // The projection lies outside the edge opposite each vertex whose area has the wrong sign: the
    // closest point is on one of those edges (edge jk opposite i, ik opposite j, ij opposite k).
    SimplexSolution best;
    double best_sq = INFINITY;
    if (!in0) keep_closest(best, best_sq, segment(w, std::min(j, k), std::max(j, k)));
    if (!in1) keep_closest(best, best_sq, segment(w, std::min(i, k), std::max(i, k)));
    if (!in2 && !newest_last) keep_closest(best, best_sq, segment(w, std::min(i, j), std::max(i, j)));
    if (best.count > 0) return best;
  }
  // Collinear or repeated points: the closest point is on an edge.
  SimplexSolution best;
  double best_sq = INFINITY;
  keep_closest(best, best_sq, segment(w, i, j));
  keep_closest(best, best_sq, segment(w, j, k));
  keep_closest(best, best_sq, segment(w, i, k));
  return best;
}

double triple(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return a.dot(b.cross(c));
}

// Tetrahedron w[0..3] (S3D). With `newest_last`, the face w[0] w[1] w[2] (the previous simplex) is
// not searched.
SimplexSolution tetrahedron(const Points& w, bool newest_last) {
  // Cofactors of [w0 w1 w2 w3; 1 1 1 1]: c[m] is the signed volume with w[m] replaced by the origin.
  const std::array<double, 4> c = {triple(w[1], w[2], w[3]), -triple(w[0], w[2], w[3]), triple(w[0], w[1], w[3]),
                                   -triple(w[0], w[1], w[2])};
  const double total = c[0] + c[1] + c[2] + c[3];
  if (same_sign(total, c[0]) && same_sign(total, c[1]) && same_sign(total, c[2]) && same_sign(total, c[3])) {
    SimplexSolution s;
    s.count = 4;
    s.index = {0, 1, 2, 3};
    s.v.setZero();
    for (int m = 0; m < 4; ++m) {
      s.lambda[m] = c[m] / total;
      s.v += s.lambda[m] * w[m];
    }
    return s;
  }
  // The origin is outside the face opposite each vertex whose cofactor has the wrong sign (all faces
  // when the tetrahedron is flat): the closest point is on one of those faces.
  SimplexSolution best;
  double best_sq = INFINITY;
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (int m = 0; m < 4; ++m) {
    if (same_sign(total, c[m]) || (newest_last && m == 3)) continue;
    keep_closest(best, best_sq, triangle(w, kFace[m][0], kFace[m][1], kFace[m][2], newest_last));
  }
  return best;
}

}  // namespace

SimplexSolution closest_point_to_origin(const Points& w, int count, bool newest_last) {
  switch (count) {
    case 1:
      return vertex(w, 0);
    case 2:
      return segment(w, 0, 1);
    case 3:
      return triangle(w, 0, 1, 2, newest_last);
    default:
      return tetrahedron(w, newest_last);
  }
}

}  // namespace veer::geometry::detail
