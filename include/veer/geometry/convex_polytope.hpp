#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "veer/geometry/detail/spine.hpp"

namespace veer::geometry {

/// A convex polytope given by its hull vertices (local frame) and the hull's vertex adjacency
/// (vertices joined by an edge), stored compactly so that a support search can hill-climb.
/// Immutable after construction. Degenerate hulls are allowed: a single point, a segment
/// (two vertices) or a flat polygon (a ring), in which case `triangles()` may be empty.
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "vertices are read as packed doubles");

class ConvexPolytope {
 public:
  /// Builds from hull vertices and the hull's triangles, each oriented counter-clockwise seen from
  /// outside. Adjacency is derived from the triangle edges. Throws veer::InputError on
  /// non-finite coordinates, out-of-range indices or no vertices.
  ConvexPolytope(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles);

  /// Builds from hull vertices and explicit neighbour lists (one per vertex), for degenerate hulls
  /// that have no triangles. Throws veer::InputError as above.
  static ConvexPolytope from_adjacency(std::vector<Eigen::Vector3d> vertices,
                                       const std::vector<std::vector<int>>& neighbours);

  [[nodiscard]] std::span<const Eigen::Vector3d> vertices() const { return vertices_; }
  [[nodiscard]] std::span<const std::array<int, 3>> triangles() const { return triangles_; }
  /// Indices of the vertices joined to vertex `i` by a hull edge.
  [[nodiscard]] std::span<const int> neighbours(int i) const {
    return {neighbours_.data() + offsets_[i], neighbours_.data() + offsets_[i + 1]};
  }
  [[nodiscard]] int vertex_count() const { return static_cast<int>(vertices_.size()); }

  /// The plane of a triangle: unit outward normal and offset (normal · its vertices), both local
  /// frame; a zero normal and offset for a degenerate triangle.
  struct FacePlane {
    Eigen::Vector3d normal;
    double offset;
  };
  /// One plane per triangle, in the order of `triangles()`.
  [[nodiscard]] std::span<const FacePlane> face_planes() const { return planes_; }
  /// Indices (into `triangles()`) of the triangles that have vertex `i` as a corner.
  [[nodiscard]] std::span<const int> triangles_around(int i) const {
    if (fan_offsets_.empty()) return {};
    return {fans_.data() + fan_offsets_[i], fans_.data() + fan_offsets_[i + 1]};
  }
  /// The smallest of offset - normal · q over every face plane (local frame, metres): for q inside
  /// the polytope, its distance from the boundary (negative outside). Stops early, returning a value
  /// below `floor`, once some plane is nearer than `floor`; +infinity when there are no triangles.
  [[nodiscard]] double plane_clearance(const Eigen::Vector3d& q, double floor) const;

  /// Farthest vertex (local frame) in direction `d`, by a full scan.
  [[nodiscard]] Eigen::Vector3d support(const Eigen::Vector3d& d) const;
  /// Index of the farthest vertex in direction `d`, by a full scan (ties: lowest index).
  [[nodiscard]] int support_index(const Eigen::Vector3d& d) const;

  /// Index of a farthest vertex in direction `d`, by steepest-ascent hill climbing over the vertex
  /// adjacency from the better of vertex `start` (a vertex index, e.g. the previous answer; out of
  /// range: ignored) and `start_vertex(d)`. On a convex hull's edge graph a vertex no neighbour of which reaches
  /// further is a global maximum, so the answer equals `support_index(d)` up to ties. Touches only
  /// the vertices on the walk: no per-vertex state, no allocation.
  [[nodiscard]] int climb_support_index(const Eigen::Vector3d& d, int start) const {
    // Start from the better of the caller's vertex and the direction table's: within one GJK query
    // the directions swing widely at first, across queries they barely move.
    int best = start_vertex(d);
    if (start >= 0 && start < vertex_count() && start != best) {
      const Eigen::Vector3d& a = vertices_[start];
      const Eigen::Vector3d& b = vertices_[best];
      if (a.x() * d.x() + a.y() * d.y() + a.z() * d.z() > b.x() * d.x() + b.y() * d.y() + b.z() * d.z()) best = start;
    }
    return climb_from(d, best);
  }

  /// As climb_support_index(), but climbs from `start` alone when it is a vertex index (no table
  /// look-up): for a direction close to the one `start` answered (a warm start). Same answer.
  [[nodiscard]] int climb_support_index_near(const Eigen::Vector3d& d, int start) const {
    if (start >= 0 && start < vertex_count()) return climb_from(d, start);
    return climb_support_index(d, start);
  }

  /// A vertex near the support in direction `d`, from a table of the supports at the centres of the
  /// cells of a grid on the direction cube (finer for larger polytopes, up to 16 x 16 cells per
  /// face); a start for hill climbing. O(1).
  [[nodiscard]] int start_vertex(const Eigen::Vector3d& d) const {
    const double ax = std::abs(d.x());
    const double ay = std::abs(d.y());
    const double az = std::abs(d.z());
    // The dominant axis picks the cube face; the other two components (in cyclic order) the cell.
    double m, u, v;
    int face;
    if (ax >= ay && ax >= az) {
      m = ax, u = d.y(), v = d.z(), face = d.x() < 0.0 ? 1 : 0;
    } else if (ay >= az) {
      m = ay, u = d.z(), v = d.x(), face = d.y() < 0.0 ? 3 : 2;
    } else {
      m = az, u = d.x(), v = d.y(), face = d.z() < 0.0 ? 5 : 4;
    }
    if (!(m > 0.0)) return start_table_[0];  // zero or NaN direction
    const int cells = start_cells_;
    const double inv = 0.5 * cells / m;
    auto cell = [inv, cells](double c) { return std::min(static_cast<int>(c * inv + 0.5 * cells), cells - 1); };
    return start_table_[(face * cells + cell(u)) * cells + cell(v)];
  }

  /// Vertices extreme along 14 fixed directions (the 6 axes and 8 cube diagonals, local frame),
  /// without repeats: starting points for a hill climb that has no previous answer.
  [[nodiscard]] std::span<const int> seed_vertices() const { return seeds_; }
  /// Mean of the vertices (local frame, metres): a point of the polytope.
  [[nodiscard]] const Eigen::Vector3d& centroid() const { return centroid_; }
  /// The axis of the capsule that roughly fits the polytope (local frame): through the centroid along
  /// the vertices' principal axis, spanning their extent along it less, at each end, half their extent
  /// along the second principal axis (the centroid alone for round or flat-and-wide hulls). GJK's
  /// first search direction (see Spine); not guaranteed to lie inside the hull.
  [[nodiscard]] const Spine& spine() const { return spine_; }

  /// A vertex, edge or triangle of the hull and the point of it nearest to some query point, as
  /// weights of its vertices (each in [0, 1], summing to 1).
  struct Feature {
    int count{1};
    std::array<int, 3> vertex{};
    std::array<double, 3> weight{1.0, 0.0, 0.0};
  };
  /// A feature of the hull near `p` (local frame) and its nearest point to `p`, found locally from
  /// vertex `start` (a valid index): a descent over the vertex adjacency to a vertex no neighbour of
  /// which is nearer to `p`, then the incident triangle that `p` lies farthest in front of, solved
  /// exactly. Usually the hull's nearest feature; an estimate otherwise, for a caller that verifies
  /// (GJK does). The vertex alone when `p` is in front of none of its triangles or the hull has
  /// none. Touches only the vertices and triangles around the walk.
  [[nodiscard]] Feature nearest_feature(const Eigen::Vector3d& p, int start) const;

  /// Enclosed volume (m^3) from the triangles; 0 for degenerate hulls.
  [[nodiscard]] double volume() const;

 private:
  ConvexPolytope() = default;
  void build_adjacency(const std::vector<std::vector<int>>& neighbours);
  void build_spine();
  void build_triangle_fans();
  void build_plane_arrays();

  // One neighbour of a vertex with its coordinates copied in: the climb reads a vertex's
  // neighbours as one contiguous run, without a second indirection to the vertex array.
  struct WalkEntry {
    double x, y, z;
    int index;
  };

  // Steepest-ascent climb from vertex `best` (valid index) over the vertex adjacency.
  [[nodiscard]] int climb_from(const Eigen::Vector3d& d, int best) const {
    // Plain scalar code over raw arrays: this is the innermost loop of every GJK query.
    const double dx = d.x();
    const double dy = d.y();
    const double dz = d.z();
    const Eigen::Vector3d& b = vertices_[best];
    double best_dot = b.x() * dx + b.y() * dy + b.z() * dz;
    const int* offsets = offsets_.data();
    const WalkEntry* walk = walk_.data();
    // Each step strictly increases the dot product, so no vertex is visited twice: at most n steps.
    for (int step = 0, n = vertex_count(); step < n; ++step) {
      const int from = best;
      for (const WalkEntry *e = walk + offsets[from], *end = walk + offsets[from + 1]; e != end; ++e) {
        const double s = e->x * dx + e->y * dy + e->z * dz;
        if (s > best_dot) {
          best_dot = s;
          best = e->index;
        }
      }
      if (best == from) break;
    }
    return best;
  }

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> offsets_;  // CSR: neighbours of i are neighbours_[offsets_[i] .. offsets_[i+1])
  std::vector<int> neighbours_;
  std::vector<WalkEntry> walk_;   // neighbours_ with their coordinates, same CSR offsets
  int start_cells_{1};            // per cube-face side, see start_vertex()
  std::vector<int> fan_offsets_;  // CSR: triangles around vertex i are fans_[fan_offsets_[i] .. fan_offsets_[i+1])
  std::vector<int> fans_;
  std::vector<FacePlane> planes_;  // one per triangle, see face_planes()
  // The planes again, one array per coordinate (padded to a multiple of kClearanceBlock with planes
  // that never bind): plane_clearance() then runs as vector code.
  static constexpr int kClearanceBlock = 8;
  std::vector<double> plane_x_, plane_y_, plane_z_, plane_offset_;
  std::vector<int> seeds_;
  std::vector<int> start_table_;
  Eigen::Vector3d centroid_{Eigen::Vector3d::Zero()};
  Spine spine_;
};

}  // namespace veer::geometry
