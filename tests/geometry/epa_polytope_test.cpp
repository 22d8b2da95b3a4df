// EPA's expanding polytope: its mesh stays a closed, convex triangulation with mutual face
// neighbours while it grows, checked against Euler's formula and every vertex against every face.
#include "veer/geometry/detail/epa_polytope.hpp"

#include <gtest/gtest.h>

#include <random>

namespace veer::geometry::detail {
namespace {

using Eigen::Vector3d;

SupportPoint point(const Vector3d& w) { return {w, w, Vector3d::Zero()}; }

// Checks the mesh: mutual neighbours across each edge, V - E + F = 2, every vertex behind every
// face's plane (convex, outward normals). Returns the number of faces in the mesh.
template <int kMax>
int check_mesh(const EpaPolytope<kMax>& poly, int vertex_count, const std::string& where) {
  int faces = 0;
  for (int i = 0; i < poly.face_slots(); ++i) {
    const EpaFace& f = poly.face(i);
    if (f.removed != 0) continue;
    ++faces;
    for (int m = 0; m < 3; ++m) {
      const EpaFace& g = poly.face(f.adj[m]);
      EXPECT_EQ(g.removed, 0) << where << " face " << i;
      const int a = f.v[m];
      const int b = f.v[(m + 1) % 3];
      bool reverse = false;
      for (int e = 0; e < 3; ++e) reverse = reverse || (g.v[e] == b && g.v[(e + 1) % 3] == a && g.adj[e] == i);
      EXPECT_TRUE(reverse) << where << " face " << i << " edge " << m;
    }
    for (int j = 0; j < vertex_count; ++j) {
      EXPECT_LE(f.n.dot(poly.vertices()[j].w) - f.dist, 1e-12) << where << " face " << i << " vertex " << j;
    }
  }
  EXPECT_EQ(vertex_count - 3 * faces / 2 + faces, 2) << where;
  return faces;
}

TEST(EpaPolytope, GrowsAClosedConvexMeshTowardsTheSphere) {
  // Expanding towards the unit sphere around the origin (each new point the sphere's support along
  // the closest face's normal) as EPA does: the closest face's distance is a lower bound of the
  // sphere's (1) and approaches it.
  constexpr unsigned kSeed = 41;
  std::mt19937 rng(kSeed);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 5; ++trial) {
    std::array<SupportPoint, 4> tetra;
    for (auto& p : tetra) p = point(Vector3d(g(rng), g(rng), g(rng)).normalized());
    tetra[3] = point(-(tetra[0].w + tetra[1].w + tetra[2].w).normalized());  // around the origin
    EpaPolytope<64> poly;
    ASSERT_TRUE(poly.start(tetra)) << "seed " << kSeed << " trial " << trial;
    const std::string where = "seed " + std::to_string(kSeed) + " trial " + std::to_string(trial);
    check_mesh(poly, 4, where);
    double last = -1.0;
    for (int v = 4; v < 64; ++v) {
      const EpaFace f = poly.face(poly.closest());
      EXPECT_LE(f.dist, 1.0 + 1e-12) << where;
      EXPECT_GE(f.dist, last - 1e-12) << where;  // the closest face only recedes
      last = f.dist;
      ASSERT_TRUE(poly.expand(poly.closest(), point(f.n))) << where << " vertex " << v;
      EXPECT_EQ(check_mesh(poly, v + 1, where + " vertex " + std::to_string(v)), 2 * (v + 1) - 4);
    }
    EXPECT_GT(poly.face(poly.closest()).dist, 0.9) << where;
    EXPECT_FALSE(poly.expand(poly.closest(), point(2.0 * poly.face(poly.closest()).n))) << where << ": capacity";
  }
}

}  // namespace
}  // namespace veer::geometry::detail
