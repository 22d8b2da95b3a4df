#include "lattice_hull.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace veer::perception::detail {
namespace {

// Components differ by at most 2^17, so a face normal (cross product of two differences) has
// components below 2^35, and with components of at most 2^16 a product n . p stays below 2^53
// and a signed distance n . p - n . v0 below 2^54: exact in 64 bits.
// Products of two normals (the extreme-point test) need 128 bits.
__extension__ typedef __int128 Wide;

struct Vec {
  std::int64_t x, y, z;
};

Vec operator-(const Vec& a, const Vec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec cross(const Vec& a, const Vec& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
std::int64_t dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct WideVec {
  Wide x, y, z;
};
WideVec wide_cross(const Vec& a, const Vec& b) {
  return {Wide(a.y) * b.z - Wide(a.z) * b.y, Wide(a.z) * b.x - Wide(a.x) * b.z, Wide(a.x) * b.y - Wide(a.y) * b.x};
}
bool is_zero(const WideVec& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

struct Face {
  int v[3];             // counter-clockwise seen from outside
  int nb[3];            // nb[i]: the face across edge v[i] -> v[(i + 1) % 3]
  Vec n;                // outward normal (v1 - v0) x (v2 - v0), exact
  std::int64_t offset;  // n . v0: the height of p above the face is n . p - offset
  int outside;          // head of the list of points strictly above the face (next_ links them), -1: none
  int farthest;         // the point of that list farthest above the face
  std::int64_t farthest_height;
  int visible_stamp;
  bool alive;
};

// One QuickHull run (Barber, Dobkin and Huhdanpaa 1996) with exact predicates: a point is above a
// face only if its signed distance is strictly positive, so points on a face's plane are never
// added, and no rounding can make the hull non-convex.
class Builder {
 public:
  explicit Builder(std::span<const std::array<int, 3>> points) {
    p_.reserve(points.size());
    for (const auto& q : points) p_.push_back({q[0], q[1], q[2]});
    next_.assign(p_.size(), -1);
    // A run creates a few faces per point (2 n - 4 remain); reserved so that they are not copied.
    faces_.reserve(8 * p_.size() + 16);
  }

  // False when the points do not span 3-D or the construction became inconsistent.
  bool run() {
    if (!initial_simplex()) return false;
    // Every iteration makes one more point a vertex, so there are fewer than n of them.
    for (std::size_t iteration = 0; !pending_.empty(); ++iteration) {
      if (iteration > p_.size()) return false;
      const int f = pending_.back();
      pending_.pop_back();
      if (!faces_[f].alive || faces_[f].outside < 0) continue;
      if (!add_point(f)) return false;
    }
    return true;
  }

  // Indices of the vertices of the alive faces that are extreme points; `all` tells whether every
  // vertex is (the others lie inside a face or an edge of the hull, where coplanar triangles meet).
  [[nodiscard]] std::vector<int> extreme_vertices(bool& all) const {
    struct Cone {
      Vec n1;
      Vec n2;
      int count{0};  // independent normals seen: 0, 1, 2, or 3 (extreme)
    };
    std::vector<Cone> cone(p_.size());
    for (const Face& f : faces_) {
      if (!f.alive) continue;
      for (int v : f.v) {
        Cone& c = cone[v];
        if (c.count == 0) {
          c.n1 = f.n;
          c.count = 1;
        } else if (c.count == 1) {
          if (!is_zero(wide_cross(c.n1, f.n))) {
            c.n2 = f.n;
            c.count = 2;
          }
        } else if (c.count == 2) {
          const WideVec a = wide_cross(c.n1, c.n2);
          if (a.x * f.n.x + a.y * f.n.y + a.z * f.n.z != 0) c.count = 3;
        }
      }
    }
    // A vertex is extreme iff the normals of its faces span 3-D (its normal cone is solid): with
    // one direction it lies inside a flat face, with two inside an edge.
    std::vector<int> out;
    all = true;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (cone[i].count == 3) out.push_back(static_cast<int>(i));
      if (cone[i].count == 1 || cone[i].count == 2) all = false;
    }
    return out;
  }

  [[nodiscard]] geometry::ConvexPolytope polytope(double scale) const {
    std::vector<int> compact(p_.size(), -1);
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> triangles;
    for (const Face& f : faces_) {
      if (!f.alive) continue;
      std::array<int, 3> t{};
      for (int k = 0; k < 3; ++k) {
        const int id = f.v[k];
        if (compact[id] < 0) {
          compact[id] = static_cast<int>(vertices.size());
          const Vec& q = p_[id];
          vertices.push_back(
              scale * Eigen::Vector3d(static_cast<double>(q.x), static_cast<double>(q.y), static_cast<double>(q.z)));
        }
        t[k] = compact[id];
      }
      triangles.push_back(t);
    }
    return geometry::ConvexPolytope(std::move(vertices), std::move(triangles));
  }

 private:
  // The plane's offset stored with the face saves the look-up of its first vertex in the
  // innermost loop (assign); the same exact value as n . (p - v0).
  [[nodiscard]] std::int64_t height(const Face& f, int point) const { return dot(f.n, p_[point]) - f.offset; }

  int make_face(int a, int b, int c) {
    // Filled in place: a face built on the stack and copied in costs a store-forwarding stall
    // per face (its fields written one by one, then read as wide words).
    Face& f = faces_.emplace_back();
    f.v[0] = a;
    f.v[1] = b;
    f.v[2] = c;
    f.nb[0] = f.nb[1] = f.nb[2] = -1;
    f.n = cross(p_[b] - p_[a], p_[c] - p_[a]);
    f.offset = dot(f.n, p_[a]);
    f.outside = -1;
    f.farthest = -1;
    f.farthest_height = 0;
    f.visible_stamp = 0;
    f.alive = true;
    return static_cast<int>(faces_.size()) - 1;
  }

  // Puts `point` on the outside list of the first face of `candidates` it is strictly above;
  // a point above none is inside the hull (or on its boundary, then not an extreme point).
  void assign(int point, std::span<const int> candidates) {
    for (int fi : candidates) {
      Face& f = faces_[fi];
      const std::int64_t h = height(f, point);
      if (h <= 0) continue;
      next_[point] = f.outside;
      f.outside = point;
      if (h > f.farthest_height) {
        f.farthest_height = h;
        f.farthest = point;
      }
      return;
    }
  }

  bool initial_simplex() {
    const int n = static_cast<int>(p_.size());
    if (n < 4) return false;
    int a = 0;
    for (int i = 1; i < n; ++i) {
      if (p_[i].x < p_[a].x) a = i;
    }
    int b = -1;
    std::int64_t best = 0;
    for (int i = 0; i < n; ++i) {
      const Vec d = p_[i] - p_[a];
      if (dot(d, d) > best) best = dot(d, d), b = i;
    }
    if (b < 0) return false;
    int c = -1;
    Wide best_area = 0;
    for (int i = 0; i < n; ++i) {
      const WideVec w = wide_cross(p_[b] - p_[a], p_[i] - p_[a]);
      const Wide area = w.x * w.x + w.y * w.y + w.z * w.z;
      if (area > best_area) best_area = area, c = i;
    }
    if (c < 0) return false;
    const Vec normal = cross(p_[b] - p_[a], p_[c] - p_[a]);
    int d = -1;
    std::int64_t best_volume = 0;
    for (int i = 0; i < n; ++i) {
      const std::int64_t v = dot(normal, p_[i] - p_[a]);
      if ((v < 0 ? -v : v) > best_volume) best_volume = v < 0 ? -v : v, d = i;
    }
    if (d < 0) return false;
    if (dot(normal, p_[d] - p_[a]) > 0) std::swap(b, c);  // d below the face (a, b, c)
    const int f0 = make_face(a, b, c);
    const int f1 = make_face(a, d, b);
    const int f2 = make_face(b, d, c);
    const int f3 = make_face(c, d, a);
    // Edges: f0 (a b)(b c)(c a); f1 (a d)(d b)(b a); f2 (b d)(d c)(c b); f3 (c d)(d a)(a c).
    const int links[4][3] = {{f1, f2, f3}, {f3, f2, f0}, {f1, f3, f0}, {f2, f1, f0}};
    for (int f = 0; f < 4; ++f) {
      for (int k = 0; k < 3; ++k) faces_[f].nb[k] = links[f][k];
    }
    const int simplex[4] = {f0, f1, f2, f3};
    for (int i = 0; i < n; ++i) {
      if (i != a && i != b && i != c && i != d) assign(i, simplex);
    }
    for (int f : simplex) {
      if (faces_[f].outside >= 0) pending_.push_back(f);
    }
    return true;
  }

  // Adds the farthest point above face `start`: removes the faces it sees, joins it to the
  // horizon, and hands the removed faces' outside points to the new faces.
  bool add_point(int start) {
    const int p = faces_[start].farthest;
    ++stamp_;
    visible_.clear();
    horizon_.clear();
    faces_[start].visible_stamp = stamp_;
    visible_.push_back(start);
    for (std::size_t i = 0; i < visible_.size(); ++i) {
      const int f = visible_[i];
      for (int k = 0; k < 3; ++k) {
        const int g = faces_[f].nb[k];
        if (faces_[g].visible_stamp == stamp_) continue;
        if (height(faces_[g], p) > 0) {
          faces_[g].visible_stamp = stamp_;
          visible_.push_back(g);
        } else {
          horizon_.push_back({f, k});
        }
      }
    }
    // The visible faces form a disk whose boundary, the horizon, is one cycle through distinct
    // vertices: a cone face per horizon edge, linked by the vertex the edge starts at.
    if (cone_of_.size() < p_.size()) cone_of_.assign(p_.size(), {-1, 0});
    new_faces_.clear();
    for (const auto& [f, k] : horizon_) {
      const int u = faces_[f].v[k];
      const int w = faces_[f].v[(k + 1) % 3];
      const int g = faces_[f].nb[k];
      if (cone_of_[u].second == stamp_) return false;
      const int t = make_face(u, w, p);
      faces_[t].nb[0] = g;
      Face& outer = faces_[g];
      for (int j = 0; j < 3; ++j) {
        if (outer.nb[j] == f && outer.v[j] == w) outer.nb[j] = t;
      }
      cone_of_[u] = {t, stamp_};
      new_faces_.push_back(t);
    }
    for (int t : new_faces_) {
      const int w = faces_[t].v[1];
      if (cone_of_[w].second != stamp_) return false;
      const int next = cone_of_[w].first;
      faces_[t].nb[1] = next;
      faces_[next].nb[2] = t;
    }
    for (int f : visible_) {
      faces_[f].alive = false;
      for (int q = faces_[f].outside; q >= 0;) {
        const int after = next_[q];
        if (q != p) assign(q, new_faces_);
        q = after;
      }
    }
    for (int t : new_faces_) {
      if (faces_[t].outside >= 0) pending_.push_back(t);
    }
    return true;
  }

  std::vector<Vec> p_;
  std::vector<int> next_;
  std::vector<Face> faces_;
  std::vector<int> pending_;
  std::vector<int> visible_;
  std::vector<std::pair<int, int>> horizon_;
  std::vector<std::pair<int, int>> cone_of_;  // per point: the cone face whose horizon edge starts there, stamp
  std::vector<int> new_faces_;
  int stamp_{0};
};

}  // namespace

std::optional<geometry::ConvexPolytope> lattice_hull(std::span<const std::array<int, 3>> points, double scale) {
  Builder first(points);
  if (!first.run()) return std::nullopt;
  bool all = false;
  const std::vector<int> extreme = first.extreme_vertices(all);
  if (all) return first.polytope(scale);
  // Points inside the faces or edges of the hull became vertices where coplanar triangles meet.
  // Every extreme point is a vertex (no hull of other points contains it), so the hull of the
  // extreme vertices is the same solid, and each of its points is a vertex of every
  // triangulation of it: a second run leaves no other vertex.
  std::vector<std::array<int, 3>> subset;
  subset.reserve(extreme.size());
  for (int i : extreme) subset.push_back(points[i]);
  Builder second(subset);
  if (!second.run()) return std::nullopt;
  (void)second.extreme_vertices(all);
  if (!all) return std::nullopt;
  return second.polytope(scale);
}

}  // namespace veer::perception::detail
