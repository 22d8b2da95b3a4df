#include "veer/perception/convex_hull.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "qhull_hull.hpp"
#include "veer/error.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace veer::perception {
namespace {

using geometry::ConvexPolytope;

// Principal axes of the points: lets us tell a real 3-D cloud from a point, a line or a plane
// before Qhull (which rejects flat input) sees it.
struct Spread {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;     // columns, largest spread first
  Eigen::Vector3d extents;  // max |projection| along each axis, same order
};

Spread principal_spread(std::span<const Eigen::Vector3d> points) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points) cov += (p - centre) * (p - centre).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  Spread s;
  s.centre = centre;
  for (int k = 0; k < 3; ++k) s.axes.col(k) = solver.eigenvectors().col(2 - k);
  s.extents.setZero();
  for (const auto& p : points) {
    s.extents = s.extents.cwiseMax((s.axes.transpose() * (p - centre)).cwiseAbs());
  }
  return s;
}

ConvexPolytope single_point(const Eigen::Vector3d& p) { return ConvexPolytope::from_adjacency({p}, {{}}); }

ConvexPolytope segment_hull(std::span<const Eigen::Vector3d> points, const Spread& s) {
  const Eigen::Vector3d axis = s.axes.col(0);
  auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                      [&](const auto& a, const auto& b) { return a.dot(axis) < b.dot(axis); });
  return ConvexPolytope::from_adjacency({*lo, *hi}, {{1}, {0}});
}

// Andrew's monotone chain in the plane of the two principal axes; returns a ring.
ConvexPolytope planar_hull(std::span<const Eigen::Vector3d> points, const Spread& s) {
  struct P2 {
    double u, v;
    int index;
  };
  std::vector<P2> q;
  q.reserve(points.size());
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Eigen::Vector3d r = points[i] - s.centre;
    q.push_back({r.dot(s.axes.col(0)), r.dot(s.axes.col(1)), i});
  }
  std::sort(q.begin(), q.end(), [](const P2& a, const P2& b) { return a.u < b.u || (a.u == b.u && a.v < b.v); });
  auto cross = [](const P2& o, const P2& a, const P2& b) {
    return (a.u - o.u) * (b.v - o.v) - (a.v - o.v) * (b.u - o.u);
  };
  std::vector<P2> hull(2 * q.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], q[i]) <= 0.0) --k;
    hull[k++] = q[i];
  }
  for (std::size_t i = q.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], q[i - 1]) <= 0.0) --k;
    hull[k++] = q[i - 1];
  }
  hull.resize(k > 1 ? k - 1 : k);
  if (hull.size() < 3) return segment_hull(points, s);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> ring(hull.size());
  const int n = static_cast<int>(hull.size());
  for (int i = 0; i < n; ++i) {
    vertices.push_back(points[hull[i].index]);
    ring[i] = {(i + 1) % n, (i + n - 1) % n};
  }
  return ConvexPolytope::from_adjacency(std::move(vertices), ring);
}

// Owns one Qhull run; frees it on every exit path.
class QhullRun {
 public:
  QhullRun() {
    qh_zero(&qh_, nullptr);
    err_ = open_memstream(&err_text_, &err_size_);
  }
  ~QhullRun() {
    int curlong = 0;
    int totlong = 0;
    qh_freeqhull(&qh_, !qh_ALL);
    qh_memfreeshort(&qh_, &curlong, &totlong);
    if (err_ != nullptr) std::fclose(err_);
    std::free(err_text_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;

  int run(std::vector<coordT>& coords) {
    char options[] = "qhull Qt";  // triangulated output: every facet is a triangle
    return qh_new_qhull(&qh_, 3, static_cast<int>(coords.size() / 3), coords.data(), False, options, nullptr, err_);
  }
  std::string error_text() {
    if (err_ != nullptr) std::fflush(err_);
    return err_text_ != nullptr ? std::string(err_text_, err_size_) : std::string();
  }
  qhT* qh() { return &qh_; }

 private:
  qhT qh_{};
  FILE* err_{nullptr};
  char* err_text_{nullptr};
  std::size_t err_size_{0};
};

}  // namespace

std::optional<ConvexPolytope> detail::try_solid_hull(std::span<const Eigen::Vector3d> points, double scale,
                                                     std::string* error) {
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  QhullRun run;
  if (const int code = run.run(coords); code != 0) {
    if (error != nullptr) {
      std::string text = run.error_text();
      text = text.substr(0, text.find('\n'));
      *error = "convex hull: Qhull failed (code " + std::to_string(code) + "): " + text;
    }
    return std::nullopt;
  }
  qhT* qh = run.qh();
  std::vector<int> compact(points.size(), -1);
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  facetT* facet = nullptr;
  FORALLfacets {
    std::array<int, 3> t{};
    int k = 0;
    vertexT* vertex = nullptr;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) {
      if (k == 3) break;
      const int id = qh_pointid(qh, vertex->point);
      if (compact[id] < 0) {
        compact[id] = static_cast<int>(vertices.size());
        vertices.push_back(scale * points[id]);
      }
      t[k++] = compact[id];
    }
    if (k != 3) continue;
    // Qhull's vertex order is not an orientation; orient by the facet's outward normal.
    const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
    const Eigen::Vector3d c = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    if (c.dot(n) < 0.0) std::swap(t[1], t[2]);
    triangles.push_back(t);
  }
  return ConvexPolytope(std::move(vertices), std::move(triangles));
}

ConvexPolytope detail::solid_hull(std::span<const Eigen::Vector3d> points, double scale) {
  std::string error;
  if (auto hull = try_solid_hull(points, scale, &error)) return std::move(*hull);
  throw InputError(error);
}

namespace {

// The hull of non-empty, finite points; nothing (Qhull's message in `error`, when given) when Qhull fails.
std::optional<ConvexPolytope> hull_of_finite(std::span<const Eigen::Vector3d> points, std::string* error) {
  const Spread s = principal_spread(points);
  // Flatness relative to the cloud's size (and absolute for a cloud of one point).
  const double scale = std::max(s.extents(0), 1e-300);
  const double flat = 1e-9 * scale;
  if (s.extents(0) <= 1e-12 * std::max(1.0, s.centre.cwiseAbs().maxCoeff())) return single_point(points[0]);
  if (s.extents(1) <= flat) return segment_hull(points, s);
  if (s.extents(2) <= flat) return planar_hull(points, s);
  return detail::try_solid_hull(points, 1.0, error);
}

}  // namespace

geometry::ConvexPolytope convex_hull(std::span<const Eigen::Vector3d> points) {
  if (points.empty()) throw InputError("convex hull: no points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw InputError("convex hull: point " + std::to_string(i) + " is not finite");
  }
  std::string error;
  if (auto hull = hull_of_finite(points, &error)) return std::move(*hull);
  throw InputError(error);
}

std::optional<geometry::ConvexPolytope> try_convex_hull(std::span<const Eigen::Vector3d> points) {
  if (points.empty()) return std::nullopt;
  for (const auto& p : points) {
    if (!p.allFinite()) return std::nullopt;
  }
  return hull_of_finite(points, nullptr);
}

}  // namespace veer::perception
