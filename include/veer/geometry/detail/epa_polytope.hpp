#pragma once
// The expanding polytope of EPA (penetration.hpp): a closed triangle mesh around the origin whose
// faces know their neighbours, so that an expansion visits only the faces the new point sees and
// the ring around them (the horizon), not every face. Part of the distance kernel, not API:
// installed only because the templated distance() includes it.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "veer/geometry/detail/minkowski_difference.hpp"

namespace veer::geometry::detail {

// A vertex of the expanding polytope: a SupportPoint without default values, so that a workspace
// of many of them is not zeroed on every call.
struct EpaVertex {
  Eigen::Vector3d w;  // a - b, A's frame
  Eigen::Vector3d a;  // A's core point, A's frame
  Eigen::Vector3d b;  // B's core point, B's frame
};

// No default values: the workspace holds hundreds of faces, written before they are read.
struct EpaFace {
  std::array<int, 3> v;    // vertex indices, counter-clockwise seen from outside
  std::array<int, 3> adj;  // adj[m]: the face across the edge v[m] -> v[(m + 1) % 3]
  Eigen::Vector3d n;       // unit, outwards
  double dist;             // signed distance of the face's plane from the origin
  int removed;             // the expansion that removed the face (0: in the mesh)
};

// Face through w[i], w[j], w[k] in that order (v, n, dist set); false when the three points are
// (nearly) collinear.
inline bool make_face(const EpaVertex* w, int i, int j, int k, EpaFace& f) {
  const Eigen::Vector3d e1 = w[j].w - w[i].w;
  const Eigen::Vector3d e2 = w[k].w - w[i].w;
  const Eigen::Vector3d n = e1.cross(e2);
  const double len_sq = n.squaredNorm();
  // Relative test: the sine of the angle between the edges below ~1e-12 means no usable plane
  // (compared squared: one square root per face, not three).
  if (!(len_sq > 1e-24 * e1.squaredNorm() * e2.squaredNorm())) return false;
  f.v = {i, j, k};
  f.n = n / std::sqrt(len_sq);
  f.dist = f.n.dot(w[i].w);
  f.removed = 0;
  return true;
}

/// The expanding polytope: at most kMaxVertices vertices (support points of A ⊖ B) and the faces of
/// a closed triangulation of them. Fixed-size storage (no allocation); removed faces' slots are
/// reused, and their distance reads +infinity so that the search for the closest face skips them.
template <int kMaxVertices>
class EpaPolytope {
 public:
  /// A closed triangulation of V vertices has 2V - 4 faces.
  static constexpr int kMaxFaces = 2 * kMaxVertices;

  /// The tetrahedron of `simplex` (four points around the origin), oriented outwards; false when
  /// it is flat.
  bool start(const std::array<SupportPoint, 4>& simplex) {
    for (int k = 0; k < 4; ++k) {
      w_[k] = {simplex[k].w, simplex[k].a, simplex[k].b};
      begins_[k].pass = 0;
      ends_[k].pass = 0;
    }
    nw_ = 4;
    const Eigen::Vector3d inside = 0.25 * (w_[0].w + w_[1].w + w_[2].w + w_[3].w);
    static constexpr int kTetra[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    for (int t = 0; t < 4; ++t) {
      EpaFace& f = face_[t];
      if (!make_face(w_.data(), kTetra[t][0], kTetra[t][1], kTetra[t][2], f)) return false;
      if (f.n.dot(inside - w_[f.v[0]].w) > 0.0) {  // orient outwards
        std::swap(f.v[1], f.v[2]);
        f.n = -f.n;
        f.dist = -f.dist;
      }
      dist_[t] = f.dist;
    }
    // Each edge a -> b of a face borders the face that runs it b -> a.
    for (int t = 0; t < 4; ++t) {
      for (int m = 0; m < 3; ++m) {
        const int a = face_[t].v[m];
        const int b = face_[t].v[(m + 1) % 3];
        for (int u = 0; u < 4; ++u) {
          const auto& g = face_[u].v;
          if ((g[0] == b && g[1] == a) || (g[1] == b && g[2] == a) || (g[2] == b && g[0] == a)) face_[t].adj[m] = u;
        }
      }
    }
    slots_ = 4;
    nfree_ = 0;
    pass_ = 0;
    return true;
  }

  /// Index of the face whose plane is closest to the origin. Branch-free: which face that is
  /// changes unpredictably from one expansion to the next.
  [[nodiscard]] int closest() const {
    int best = 0;
    double best_dist = dist_[0];
    for (int k = 1; k < slots_; ++k) {
      const bool closer = dist_[k] < best_dist;
      best_dist = closer ? dist_[k] : best_dist;
      best = closer ? k : best;
    }
    return best;
  }
  /// Face slots in use or freed: face(i) for i below it, in the mesh when its `removed` is 0.
  [[nodiscard]] int face_slots() const { return slots_; }
  [[nodiscard]] const EpaFace& face(int i) const { return face_[i]; }
  [[nodiscard]] const EpaVertex* vertices() const { return w_.data(); }

  /// Adds `p`, which face `seen` sees, as a vertex: the faces it sees (found from `seen` across
  /// edges, a connected region) are replaced by a fan from `p` over the region's rim. False (the
  /// mesh is then unusable) at capacity, or when a new face is degenerate or the rim is not one
  /// simple loop (rounding); the caller stops with the bounds proven before.
  bool expand(int seen, const SupportPoint& p) {
    if (nw_ == kMaxVertices) return false;
    ++pass_;
    struct Visit {
      int face;
      int from;  // the removed face it was reached from
    };
    struct Rim {
      int face;  // a face that stays
      int edge;  // its edge shared with a removed face
    };
    std::array<Visit, 3 * kMaxFaces> stack;
    std::array<Rim, kMaxFaces> rim;
    std::array<int, kMaxFaces> removed;
    int ns = 0;
    int nr = 0;
    int nh = 0;
    static constexpr std::array<int, 3> kNext = {1, 2, 0};
    auto remove = [&](int f) {
      face_[f].removed = pass_;
      removed[nr++] = f;
      for (int m = 0; m < 3; ++m) stack[ns++] = {face_[f].adj[m], f};
    };
    remove(seen);
    while (ns > 0) {
      const Visit visit = stack[--ns];
      const EpaFace& g = face_[visit.face];
      if (g.removed == pass_) continue;
      if (g.n.dot(p.w) - g.dist > 0.0) {
        remove(visit.face);
        continue;
      }
      rim[nh++] = {visit.face, g.adj[0] == visit.from ? 0 : (g.adj[1] == visit.from ? 1 : 2)};
    }
    if (nh > nfree_ + nr + (kMaxFaces - slots_)) return false;
    for (int k = 0; k < nr; ++k) {
      dist_[removed[k]] = std::numeric_limits<double>::infinity();
      free_[nfree_++] = removed[k];
    }
    const int apex = nw_;
    w_[nw_++] = {p.w, p.a, p.b};
    begins_[apex].pass = 0;
    ends_[apex].pass = 0;
    // One new face per rim edge b -> a of a removed face: (b, a, apex) borders the kept face across
    // b -> a, and across a -> apex and apex -> b the new faces that begin and end at a and b.
    // On a simple rim loop each vertex begins one rim edge and ends one.
    std::array<int, kMaxFaces> slot;
    for (int k = 0; k < nh; ++k) {
      EpaFace& out = face_[rim[k].face];
      const int a = out.v[rim[k].edge];
      const int b = out.v[kNext[rim[k].edge]];
      if (begins_[b].pass == pass_ || ends_[a].pass == pass_) return false;
      slot[k] = nfree_ > 0 ? free_[--nfree_] : slots_++;
      EpaFace& f = face_[slot[k]];
      if (!make_face(w_.data(), b, a, apex, f)) return false;
      f.adj[0] = rim[k].face;
      out.adj[rim[k].edge] = slot[k];
      dist_[slot[k]] = f.dist;
      begins_[b] = {pass_, slot[k]};
      ends_[a] = {pass_, slot[k]};
    }
    for (int k = 0; k < nh; ++k) {
      EpaFace& f = face_[slot[k]];
      if (begins_[f.v[1]].pass != pass_ || ends_[f.v[0]].pass != pass_) return false;
      f.adj[1] = begins_[f.v[1]].face;
      f.adj[2] = ends_[f.v[0]].face;
    }
    return true;
  }

 private:
  std::array<EpaVertex, kMaxVertices> w_;
  std::array<EpaFace, kMaxFaces> face_;
  std::array<double, kMaxFaces> dist_;  // face_[k].dist, +infinity for a free slot
  std::array<int, kMaxFaces> free_;     // free slots below slots_
  // Per vertex, the new face whose rim edge begins (ends) there in expansion `pass`.
  struct RimMark {
    int pass;
    int face;
  };
  std::array<RimMark, kMaxVertices> begins_;
  std::array<RimMark, kMaxVertices> ends_;
  int nw_{0};
  int slots_{0};  // face slots in use or freed
  int nfree_{0};
  int pass_{0};
};

}  // namespace veer::geometry::detail
