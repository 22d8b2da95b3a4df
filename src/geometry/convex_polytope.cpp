#include "veer/geometry/convex_polytope.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "triangle_closest_point.hpp"
#include "veer/error.hpp"

namespace veer::geometry {
namespace {

void check_vertices(const std::vector<Eigen::Vector3d>& vertices) {
  if (vertices.empty()) throw InputError("convex polytope: no vertices");
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw InputError("convex polytope: vertex " + std::to_string(i) + " is not finite");
    }
  }
}

void check_index(int index, std::size_t count, const char* what) {
  if (index < 0 || static_cast<std::size_t>(index) >= count) {
    throw InputError(std::string("convex polytope: ") + what + " refers to vertex " + std::to_string(index) + " of " +
                     std::to_string(count));
  }
}

}  // namespace

ConvexPolytope::ConvexPolytope(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  check_vertices(vertices_);
  std::vector<std::vector<int>> neighbours(vertices_.size());
  for (const auto& t : triangles_) {
    for (int k = 0; k < 3; ++k) {
      check_index(t[k], vertices_.size(), "a triangle");
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  build_adjacency(neighbours);
  build_triangle_fans();
}

ConvexPolytope ConvexPolytope::from_adjacency(std::vector<Eigen::Vector3d> vertices,
                                              const std::vector<std::vector<int>>& neighbours) {
  ConvexPolytope p;
  p.vertices_ = std::move(vertices);
  check_vertices(p.vertices_);
  if (neighbours.size() != p.vertices_.size()) {
    throw InputError("convex polytope: " + std::to_string(neighbours.size()) + " neighbour lists for " +
                     std::to_string(p.vertices_.size()) + " vertices");
  }
  for (const auto& list : neighbours) {
    for (int j : list) check_index(j, p.vertices_.size(), "a neighbour list");
  }
  p.build_adjacency(neighbours);
  return p;
}

void ConvexPolytope::build_adjacency(const std::vector<std::vector<int>>& neighbours) {
  offsets_.assign(1, 0);
  neighbours_.clear();
  for (std::size_t i = 0; i < neighbours.size(); ++i) {
    std::vector<int> list = neighbours[i];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    for (int j : list) {
      if (j != static_cast<int>(i)) neighbours_.push_back(j);
    }
    offsets_.push_back(static_cast<int>(neighbours_.size()));
  }
  // Seeds for a cold hill climb: a walk from the best of these few is short on any hull size.
  seeds_.clear();
  for (int k = 0; k < 14; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    if (k < 6) {
      d[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
    } else {
      const int c = k - 6;
      d = Eigen::Vector3d(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0);
    }
    const int i = support_index(d);
    if (std::find(seeds_.begin(), seeds_.end(), i) == seeds_.end()) seeds_.push_back(i);
  }
  walk_.clear();
  for (int j : neighbours_) walk_.push_back({vertices_[j].x(), vertices_[j].y(), vertices_[j].z(), j});
  // Direction table of start_vertex(): the support at each cell centre. About one cell per six
  // vertices keeps the table's answer within a step or two of the true support on any hull size.
  start_cells_ = std::clamp(static_cast<int>(std::lround(std::sqrt(vertices_.size() / 6.0))), 1, 16);
  start_table_.clear();
  int previous = support_index(Eigen::Vector3d::UnitX());
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    for (int i = 0; i < start_cells_; ++i) {
      for (int j = 0; j < start_cells_; ++j) {
        Eigen::Vector3d d;
        d[axis] = face % 2 == 0 ? 1.0 : -1.0;
        d[(axis + 1) % 3] = -1.0 + (2.0 * i + 1.0) / start_cells_;
        d[(axis + 2) % 3] = -1.0 + (2.0 * j + 1.0) / start_cells_;
        // Neighbouring cells have nearby supports: climbing from the previous cell's answer is
        // exact (see climb_support_index) and far cheaper than a scan on large hulls.
        previous = climb_from(d, previous);
        start_table_.push_back(previous);
      }
    }
  }
  centroid_ = Eigen::Vector3d::Zero();
  for (const auto& v : vertices_) centroid_ += v;
  centroid_ /= static_cast<double>(vertices_.size());
  build_spine();
}

void ConvexPolytope::build_spine() {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& v : vertices_) scatter += (v - centroid_) * (v - centroid_).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
  eigen.computeDirect(scatter);  // eigenvalues ascending: column 2 is the principal axis
  const Eigen::Vector3d length_axis = eigen.eigenvectors().col(2);
  const Eigen::Vector3d width_axis = eigen.eigenvectors().col(1);
  double lo = 0.0, hi = 0.0, width_lo = 0.0, width_hi = 0.0;
  for (const auto& v : vertices_) {
    const double t = (v - centroid_).dot(length_axis);
    const double u = (v - centroid_).dot(width_axis);
    lo = std::min(lo, t), hi = std::max(hi, t);
    width_lo = std::min(width_lo, u), width_hi = std::max(width_hi, u);
  }
  const double half_width = 0.5 * (width_hi - width_lo);
  spine_ = {centroid_ + std::min(0.0, lo + half_width) * length_axis,
            centroid_ + std::max(0.0, hi - half_width) * length_axis};
  if (!spine_.a.allFinite() || !spine_.b.allFinite()) spine_ = {centroid_, centroid_};  // eigen solver failed
}

int ConvexPolytope::support_index(const Eigen::Vector3d& d) const {
  int best = 0;
  double best_dot = vertices_[0].dot(d);
  for (int i = 1; i < vertex_count(); ++i) {
    const double dot = vertices_[i].dot(d);
    if (dot > best_dot) {
      best_dot = dot;
      best = i;
    }
  }
  return best;
}

Eigen::Vector3d ConvexPolytope::support(const Eigen::Vector3d& d) const { return vertices_[support_index(d)]; }

double ConvexPolytope::volume() const {
  // Divergence theorem: sum of signed tetrahedra from the origin to each outward triangle.
  double six_v = 0.0;
  for (const auto& t : triangles_) {
    six_v += vertices_[t[0]].dot(vertices_[t[1]].cross(vertices_[t[2]]));
  }
  return six_v / 6.0;
}

void ConvexPolytope::build_triangle_fans() {
  fan_offsets_.assign(vertices_.size() + 1, 0);
  for (const auto& t : triangles_) {
    for (int k = 0; k < 3; ++k) ++fan_offsets_[t[k] + 1];
  }
  for (std::size_t i = 0; i < vertices_.size(); ++i) fan_offsets_[i + 1] += fan_offsets_[i];
  fans_.resize(fan_offsets_.back());
  std::vector<int> fill(fan_offsets_.begin(), fan_offsets_.end() - 1);
  planes_.clear();
  planes_.reserve(triangles_.size());
  for (std::size_t j = 0; j < triangles_.size(); ++j) {
    const auto& t = triangles_[j];
    for (int k = 0; k < 3; ++k) fans_[fill[t[k]]++] = static_cast<int>(j);
    const Eigen::Vector3d n = (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]);
    const double length = n.norm();
    const Eigen::Vector3d unit = length > 0.0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
    planes_.push_back({unit, unit.dot(vertices_[t[0]])});
  }
  build_plane_arrays();
}

void ConvexPolytope::build_plane_arrays() {
  const std::size_t padded = (planes_.size() + kClearanceBlock - 1) / kClearanceBlock * kClearanceBlock;
  plane_x_.assign(padded, 0.0);
  plane_y_.assign(padded, 0.0);
  plane_z_.assign(padded, 0.0);
  plane_offset_.assign(padded, std::numeric_limits<double>::infinity());
  for (std::size_t j = 0; j < planes_.size(); ++j) {
    const FacePlane& plane = planes_[j];
    plane_x_[j] = plane.normal.x();
    plane_y_[j] = plane.normal.y();
    plane_z_[j] = plane.normal.z();
    // A degenerate triangle's zero plane says nothing about the boundary: it never binds.
    plane_offset_[j] = plane.normal.squaredNorm() > 0.0 ? plane.offset : std::numeric_limits<double>::infinity();
  }
}

// The scan is the face exit's whole cost on large hulls. With GCC it runs on pairs of doubles (SSE2;
// GCC also builds an AVX2 version, picked at load time where the processor has it).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
namespace {
using Lanes = double __attribute__((vector_size(16)));
inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
}  // namespace

__attribute__((target_clones("avx2", "default"))) double ConvexPolytope::plane_clearance(const Eigen::Vector3d& q,
                                                                                         double floor) const {
  static_assert(kClearanceBlock == 8);
  const Lanes qx = {q.x(), q.x()};
  const Lanes qy = {q.y(), q.y()};
  const Lanes qz = {q.z(), q.z()};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<Lanes, 4> low;
  low.fill(Lanes{kInf, kInf});
  double nearest = kInf;
  for (std::size_t j = 0; j < plane_offset_.size(); j += kClearanceBlock) {
    for (std::size_t k = 0; k < 4; ++k) {
      const std::size_t i = j + 2 * k;
      const Lanes d =
          load(&plane_offset_[i]) - (load(&plane_x_[i]) * qx + load(&plane_y_[i]) * qy + load(&plane_z_[i]) * qz);
      low[k] = d < low[k] ? d : low[k];
    }
    // The early stop, folded from the lanes once per four blocks.
    if ((j / kClearanceBlock) % 4 == 3 || j + kClearanceBlock == plane_offset_.size()) {
      const Lanes a = low[0] < low[1] ? low[0] : low[1];
      const Lanes b = low[2] < low[3] ? low[2] : low[3];
      const Lanes m = a < b ? a : b;
      nearest = std::min(m[0], m[1]);
      if (nearest < floor) break;
    }
  }
  return nearest;
}
#else
double ConvexPolytope::plane_clearance(const Eigen::Vector3d& q, double floor) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < plane_offset_.size(); ++i) {
    nearest = std::min(nearest, plane_offset_[i] - (plane_x_[i] * q.x() + plane_y_[i] * q.y() + plane_z_[i] * q.z()));
    if (nearest < floor) break;
  }
  return nearest;
}
#endif

ConvexPolytope::Feature ConvexPolytope::nearest_feature(const Eigen::Vector3d& p, int start) const {
  // Descent to a vertex no neighbour of which is nearer: each move is strictly nearer, so it ends;
  // the cap only bounds the work on long walks from a poor start (the caller verifies).
  constexpr int kMaxSteps = 16;
  int current = start;
  double current_d2 = (vertices_[current] - p).squaredNorm();
  const WalkEntry* walk = walk_.data();
  for (int step = 0; step < kMaxSteps; ++step) {
    int next = current;
    for (const WalkEntry *e = walk + offsets_[current], *end = walk + offsets_[current + 1]; e != end; ++e) {
      const double dx = e->x - p.x(), dy = e->y - p.y(), dz = e->z - p.z();
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < current_d2) current_d2 = d2, next = e->index;
    }
    if (next == current) break;
    current = next;
  }
  Feature feature;
  feature.vertex = {current, current, current};
  if (fan_offsets_.empty()) return feature;
  // Only triangles that p lies in front of can hold the nearest point; the farthest in front is
  // the likeliest.
  const Eigen::Vector3d offset = p - vertices_[current];
  int face = -1;
  double in_front = 0.0;
  for (int f = fan_offsets_[current]; f < fan_offsets_[current + 1]; ++f) {
    const double s = offset.dot(planes_[fans_[f]].normal);
    if (s > in_front) in_front = s, face = fans_[f];
  }
  if (face < 0) return feature;
  const auto& t = triangles_[face];
  const detail::TriangleClosestPoint nearest =
      detail::closest_point_of_triangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
  feature.count = nearest.count;
  for (int k = 0; k < nearest.count; ++k) {
    feature.vertex[k] = t[nearest.corner[k]];
    feature.weight[k] = nearest.weight[k];
  }
  return feature;
}

}  // namespace veer::geometry
