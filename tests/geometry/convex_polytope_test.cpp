#include "veer/geometry/convex_polytope.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include "reference.hpp"
#include "veer/error.hpp"

namespace veer::geometry {
namespace {

// A unit cube [0,1]^3 as 12 outward triangles.
ConvexPolytope unit_cube() {
  std::vector<Eigen::Vector3d> v;
  for (int k = 0; k < 8; ++k) v.emplace_back(k & 1, (k >> 1) & 1, (k >> 2) & 1);
  std::vector<std::array<int, 3>> t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return {v, t};
}

// The unit cube scaled to `size`, centred at `centre` and turned by `R`.
ConvexPolytope cuboid(const Eigen::Vector3d& size, const Eigen::Matrix3d& R, const Eigen::Vector3d& centre) {
  const ConvexPolytope cube = unit_cube();
  std::vector<Eigen::Vector3d> v;
  for (const auto& c : cube.vertices())
    v.push_back(centre + R * (c - Eigen::Vector3d::Constant(0.5)).cwiseProduct(size));
  return {v, {cube.triangles().begin(), cube.triangles().end()}};
}

TEST(ConvexPolytope, CubeHasVolumeOneAndEdgeAdjacency) {
  const ConvexPolytope cube = unit_cube();
  EXPECT_NEAR(cube.volume(), 1.0, 1e-15);
  // Every cube vertex has 3 edge neighbours plus the face diagonals of the triangulation.
  int total = 0;
  for (int i = 0; i < cube.vertex_count(); ++i) {
    EXPECT_GE(cube.neighbours(i).size(), 3u);
    for (int j : cube.neighbours(i)) EXPECT_NE(i, j);
    total += static_cast<int>(cube.neighbours(i).size());
  }
  EXPECT_EQ(total, 2 * 18);  // 12 edges + 6 diagonals, each counted from both ends
}

TEST(ConvexPolytope, SupportIsFarthestVertex) {
  const ConvexPolytope cube = unit_cube();
  EXPECT_TRUE(cube.support({1, 1, 1}).isApprox(Eigen::Vector3d(1, 1, 1)));
  EXPECT_TRUE(cube.support({-1, 2, -0.5}).isApprox(Eigen::Vector3d(0, 1, 0)));
}

TEST(ConvexPolytope, SpineRunsAlongTheLengthLessHalfTheWidth) {
  // A 1.0 x 0.2 x 0.1 m bar: principal axis along its length, half width 0.1 m, so the spine ends
  // 0.5 - 0.1 = 0.4 m either side of the centre (the axis of a capsule of radius 0.1 m spanning it).
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d centre(0.3, -0.2, 1.1);
  const ConvexPolytope bar = cuboid({1.0, 0.2, 0.1}, R, centre);
  const Spine s = bar.spine();
  const Eigen::Vector3d length = R.col(0);
  const double along_a = (s.a - centre).dot(length);
  const double along_b = (s.b - centre).dot(length);
  EXPECT_NEAR(std::min(along_a, along_b), -0.4, 1e-12);
  EXPECT_NEAR(std::max(along_a, along_b), 0.4, 1e-12);
  EXPECT_NEAR((s.a - centre).cross(length).norm(), 0.0, 1e-12);  // on the bar's axis
  EXPECT_NEAR((s.b - centre).cross(length).norm(), 0.0, 1e-12);
  // A cube has no length beyond its width: the spine shrinks to the centroid.
  const ConvexPolytope cube = cuboid({0.3, 0.3, 0.3}, R, centre);
  EXPECT_TRUE(cube.spine().a.isApprox(centre, 1e-12));
  EXPECT_TRUE(cube.spine().b.isApprox(centre, 1e-12));
  // Degenerate hulls: a segment is its own spine, a point is its spine's both ends.
  const auto seg = ConvexPolytope::from_adjacency({{0, 0, 0}, {0, 0, 1}}, {{1}, {0}});
  EXPECT_NEAR(std::min(seg.spine().a.z(), seg.spine().b.z()), 0.0, 1e-12);
  EXPECT_NEAR(std::max(seg.spine().a.z(), seg.spine().b.z()), 1.0, 1e-12);
  const auto point = ConvexPolytope::from_adjacency({{1, 2, 3}}, {{}});
  EXPECT_EQ(point.spine().a, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(point.spine().b, Eigen::Vector3d(1, 2, 3));
}

TEST(ConvexPolytope, NearestFeatureIsOnTheHullAndUsuallyTheNearest) {
  // Against brute force over every triangle: from the support vertex towards the point (what GJK
  // starts from) the local search must find the hull's nearest point on at least 90 % of the queries (93-97 % with this
  // seed), and from any start it must return a point of the hull no farther than the start vertex.
  const unsigned seed = 20261217;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> radius(0.26, 0.8);  // outside the largest semi-axis
  std::uniform_int_distribution<int> any(0, 1 << 20);
  for (int n : {32, 128, 512}) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, n, {0.05, 0.08, 0.25});
    const auto v = hull.vertices();
    int exact = 0;
    constexpr int kQueries = 400;
    for (int k = 0; k < kQueries; ++k) {
      const Eigen::Vector3d p = radius(rng) * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      double brute = std::numeric_limits<double>::infinity();
      for (const auto& t : hull.triangles())
        brute = std::min(brute, test::point_triangle_distance(p, v[t[0]], v[t[1]], v[t[2]]));
      const std::array<int, 2> starts{hull.support_index(p), any(rng) % hull.vertex_count()};
      for (std::size_t which = 0; which < starts.size(); ++which) {
        const int start = starts[which];
        const ConvexPolytope::Feature f = hull.nearest_feature(p, start);
        ASSERT_GE(f.count, 1);
        ASSERT_LE(f.count, 3);
        Eigen::Vector3d q = Eigen::Vector3d::Zero();
        double sum = 0.0;
        for (int j = 0; j < f.count; ++j) {
          EXPECT_GE(f.weight[j], 0.0) << "seed " << seed << " n " << n << " query " << k;
          q += f.weight[j] * v[f.vertex[j]];
          sum += f.weight[j];
        }
        EXPECT_NEAR(sum, 1.0, 1e-12) << "seed " << seed << " n " << n << " query " << k;
        const double found = (q - p).norm();
        EXPECT_GE(found, brute - 1e-12) << "seed " << seed << " n " << n << " query " << k;
        EXPECT_LE(found, (v[start] - p).norm() + 1e-12) << "seed " << seed << " n " << n << " query " << k;
        if (which == 0 && found <= brute + 1e-12) ++exact;
      }
    }
    EXPECT_GE(exact, kQueries * 9 / 10) << "seed " << seed << " n " << n;
  }
}

TEST(ConvexPolytope, FacePlanesSupportTheHull) {
  // Each triangle's plane: unit outward normal, its corners on it, every vertex behind it (a
  // supporting plane, which the face exit of a penetration relies on).
  constexpr unsigned kPlaneSeed = 41;
  std::mt19937 rng(kPlaneSeed);
  const ConvexPolytope p = test::random_polytope(rng, 40, 0.2);
  const auto planes = p.face_planes();
  ASSERT_EQ(planes.size(), p.triangles().size()) << "seed " << kPlaneSeed;
  const auto v = p.vertices();
  for (std::size_t f = 0; f < planes.size(); ++f) {
    const auto& t = p.triangles()[f];
    const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    EXPECT_NEAR(planes[f].normal.dot(n), 1.0, 1e-12) << "seed " << kPlaneSeed << " face " << f;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(planes[f].normal.dot(v[t[k]]), planes[f].offset, 1e-15);
    for (const auto& q : v) EXPECT_LE(planes[f].normal.dot(q), planes[f].offset + 1e-15) << "seed " << kPlaneSeed;
  }
}

TEST(ConvexPolytope, RejectsBadInput) {
  EXPECT_THROW(ConvexPolytope({}, {}), InputError);
  EXPECT_THROW(ConvexPolytope({{0, 0, std::numeric_limits<double>::quiet_NaN()}}, {}), InputError);
  EXPECT_THROW(ConvexPolytope({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}}), InputError);
  EXPECT_THROW(ConvexPolytope::from_adjacency({{0, 0, 0}}, {{1}}), InputError);
  EXPECT_THROW(ConvexPolytope::from_adjacency({{0, 0, 0}}, {}), InputError);
}

TEST(ConvexPolytope, DegenerateSegmentHasNoVolume) {
  const auto seg = ConvexPolytope::from_adjacency({{0, 0, 0}, {0, 0, 1}}, {{1}, {0}});
  EXPECT_EQ(seg.volume(), 0.0);
  EXPECT_TRUE(seg.support({0, 0, 1}).isApprox(Eigen::Vector3d(0, 0, 1)));
  ASSERT_EQ(seg.neighbours(0).size(), 1u);
  EXPECT_EQ(seg.neighbours(0)[0], 1);
}

TEST(ConvexPolytope, PlaneClearanceIsTheNearestPlaneAndStopsBelowTheFloor) {
  // Against a scan of every face plane, on hulls that fill a part of one block of planes, one block
  // and several; stopped early, the value falls below the floor exactly when the nearest plane does.
  constexpr unsigned kClearanceSeed = 52;
  std::mt19937 rng(kClearanceSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {5, 7, 60, 300}) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, n, {0.05, 0.08, 0.25});
    for (int k = 0; k < 40; ++k) {
      const Eigen::Vector3d q(0.07 * u(rng), 0.1 * u(rng), 0.3 * u(rng));
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& plane : hull.face_planes()) nearest = std::min(nearest, plane.offset - plane.normal.dot(q));
      EXPECT_NEAR(hull.plane_clearance(q, -std::numeric_limits<double>::infinity()), nearest, 1e-15)
          << "seed " << kClearanceSeed << " n " << n << " case " << k;
      const double floor = nearest + (k % 2 == 0 ? 1e-3 : -1e-3);
      const double stopped = hull.plane_clearance(q, floor);
      EXPECT_GE(stopped, nearest - 1e-15) << "seed " << kClearanceSeed << " n " << n << " case " << k;
      if (nearest < floor) {
        EXPECT_LT(stopped, floor) << "seed " << kClearanceSeed << " n " << n << " case " << k;
      } else {
        EXPECT_NEAR(stopped, nearest, 1e-15) << "seed " << kClearanceSeed << " n " << n << " case " << k;
      }
    }
    // Each vertex's triangles, against a scan of every triangle.
    for (int i = 0; i < hull.vertex_count(); ++i) {
      std::vector<int> expected;
      for (std::size_t j = 0; j < hull.triangles().size(); ++j) {
        const auto& t = hull.triangles()[j];
        if (t[0] == i || t[1] == i || t[2] == i) expected.push_back(static_cast<int>(j));
      }
      std::vector<int> got(hull.triangles_around(i).begin(), hull.triangles_around(i).end());
      std::sort(got.begin(), got.end());
      EXPECT_EQ(got, expected) << "seed " << kClearanceSeed << " n " << n << " vertex " << i;
    }
  }
  // A hull without triangles has no planes and no triangles around its vertices.
  const ConvexPolytope segment = ConvexPolytope::from_adjacency({{0, 0, 0}, {1, 0, 0}}, {{1}, {0}});
  EXPECT_EQ(segment.plane_clearance(Eigen::Vector3d::Zero(), 0.0), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(segment.triangles_around(0).empty());
}

}  // namespace
}  // namespace veer::geometry
