// GJK/EPA distance checked against closed forms and brute force.
#include "veer/geometry/distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "reference.hpp"
#include "veer/error.hpp"

namespace veer::geometry {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

Isometry3d at(const Vector3d& p) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = p;
  return X;
}

Isometry3d at(const Vector3d& p, const Eigen::AngleAxisd& r) {
  Isometry3d X = at(p);
  X.linear() = r.toRotationMatrix();
  return X;
}

DistanceResult query(const Shape& a, const Isometry3d& X_WA, const Shape& b, const Isometry3d& X_WB,
                     const DistanceOptions& options = {}) {
  DistanceCache cache;
  return distance(PlacedShape{a, X_WA}, PlacedShape{b, X_WB}, options, cache);
}

// Witness points must realise the reported distance along the normal.
void expect_consistent(const DistanceResult& r, double tol = 1e-9) {
  EXPECT_NEAR(r.normal_W.norm(), 1.0, 1e-9);
  EXPECT_NEAR((r.p_WB - r.p_WA).dot(r.normal_W), r.distance, tol);
  EXPECT_NEAR((r.p_WB - r.p_WA).norm(), std::abs(r.distance), tol);
  EXPECT_LE(r.lower_bound, r.distance + 1e-15);
  EXPECT_GE(r.upper_bound, r.distance - 1e-15);
}

TEST(Distance, SphereSphereClosedForm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> radius(0.01, 0.5);
  for (int k = 0; k < 200; ++k) {
    const Vector3d ca(u(rng), u(rng), u(rng));
    const Vector3d cb(u(rng), u(rng), u(rng));
    const double ra = radius(rng);
    const double rb = radius(rng);
    const DistanceResult r = query(Sphere{ra}, at(ca), Sphere{rb}, at(cb));
    const double expected = (cb - ca).norm() - ra - rb;
    EXPECT_NEAR(r.distance, expected, 1e-12) << "seed 11 case " << k;
    EXPECT_EQ(r.status, expected > 0 ? DistanceStatus::kSeparated : DistanceStatus::kPenetrating) << k;
    EXPECT_NEAR((r.p_WA - ca).norm(), ra, 1e-12);
    EXPECT_NEAR((r.p_WB - cb).norm(), rb, 1e-12);
    expect_consistent(r);
  }
}

TEST(Distance, ConcentricSpheresPenetrateByBothRadii) {
  const DistanceResult r = query(Sphere{0.2}, at({1, 2, 3}), Sphere{0.3}, at({1, 2, 3}));
  EXPECT_EQ(r.status, DistanceStatus::kPenetrating);
  EXPECT_NEAR(r.distance, -0.5, 1e-12);
  expect_consistent(r);
}

TEST(Distance, SphereCapsuleIsPointSegmentDistance) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int k = 0; k < 200; ++k) {
    const Isometry3d X_WC = test::random_pose(rng, 0.3);
    const Capsule capsule{0.05, 0.4};
    const Vector3d c(u(rng), u(rng), u(rng));
    const double expected =
        test::point_segment_distance(c, X_WC * Vector3d(0, 0, -0.2), X_WC * Vector3d(0, 0, 0.2)) - 0.05 - 0.1;
    const DistanceResult r = query(Sphere{0.1}, at(c), capsule, X_WC);
    EXPECT_NEAR(r.distance, expected, 1e-10) << "seed 12 case " << k;
    expect_consistent(r);
  }
}

TEST(Distance, CapsuleCapsuleIsSegmentSegmentDistance) {
  std::mt19937 rng(13);
  for (int k = 0; k < 200; ++k) {
    const Isometry3d X_WA = test::random_pose(rng, 0.3);
    const Isometry3d X_WB = test::random_pose(rng, 0.3);
    const double expected = test::segment_segment_distance(X_WA * Vector3d(0, 0, -0.15), X_WA * Vector3d(0, 0, 0.15),
                                                           X_WB * Vector3d(0, 0, -0.25), X_WB * Vector3d(0, 0, 0.25)) -
                            0.03 - 0.04;
    const DistanceResult r = query(Capsule{0.03, 0.3}, X_WA, Capsule{0.04, 0.5}, X_WB);
    EXPECT_NEAR(r.distance, expected, 1e-9) << "seed 13 case " << k;
    expect_consistent(r);
  }
}

TEST(Distance, CrossingCapsuleCoresPenetrateByTheRadii) {
  // Segment cores that intersect: the core difference is flat, depth comes from the radii only.
  const DistanceResult r = query(Capsule{0.05, 1.0}, at({0, 0, 0}), Capsule{0.02, 1.0},
                                 at({0, 0, 0}, Eigen::AngleAxisd(1.0, Vector3d::UnitX())));
  EXPECT_EQ(r.status, DistanceStatus::kPenetrating);
  EXPECT_NEAR(r.distance, -0.07, 1e-9);
  expect_consistent(r);
}

// Distance from a point to an axis-aligned box, outside (positive) or inside (minus the depth).
double point_box_signed_distance(const Vector3d& p, const Vector3d& half) {
  const Vector3d q = p.cwiseAbs() - half;
  if ((q.array() <= 0.0).all()) return q.maxCoeff();
  return q.cwiseMax(0.0).norm();
}

TEST(Distance, SphereBoxClosedForm) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  const Vector3d half(0.2, 0.3, 0.4);
  for (int k = 0; k < 300; ++k) {
    const Vector3d c(u(rng), u(rng), u(rng));
    const double expected = point_box_signed_distance(c, half) - 0.05;
    const DistanceResult r = query(Sphere{0.05}, at(c), Box{half}, Isometry3d::Identity());
    EXPECT_NEAR(r.distance, expected, 1e-9) << "seed 14 case " << k << " centre " << c.transpose();
    expect_consistent(r);
  }
}

TEST(Distance, AxisAlignedBoxesClosedForm) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  std::uniform_real_distribution<double> size(0.05, 0.5);
  int overlapping = 0;
  for (int k = 0; k < 300; ++k) {
    const Vector3d ha(size(rng), size(rng), size(rng));
    const Vector3d hb(size(rng), size(rng), size(rng));
    const Vector3d c(u(rng), u(rng), u(rng));
    const Vector3d gap = c.cwiseAbs() - ha - hb;  // per-axis gap (negative: overlap on that axis)
    const bool overlap = (gap.array() < 0.0).all();
    const double expected = overlap ? gap.maxCoeff() : gap.cwiseMax(0.0).norm();
    overlapping += overlap ? 1 : 0;
    const DistanceResult r = query(Box{ha}, Isometry3d::Identity(), Box{hb}, at(c));
    EXPECT_NEAR(r.distance, expected, 1e-9) << "seed 15 case " << k;
    expect_consistent(r);
  }
  EXPECT_GT(overlapping, 20);  // the random set exercises EPA
  EXPECT_LT(overlapping, 280);
}

TEST(Distance, ParallelCylinders) {
  const Cylinder c{0.06, 0.35};
  for (double gap : {0.3, 0.05, 1e-3, 1e-6}) {
    const DistanceResult r = query(c, Isometry3d::Identity(), c, at({0.12 + gap, 0.0, 0.1}));
    EXPECT_NEAR(r.distance, gap, 1e-9) << gap;
    expect_consistent(r);
  }
  // Overlapping side by side: the shallowest way out is sideways.
  const DistanceResult r = query(c, Isometry3d::Identity(), c, at({0.1, 0.0, 0.0}));
  EXPECT_NEAR(r.distance, -0.02, 1e-8);
  EXPECT_EQ(r.status, DistanceStatus::kPenetrating);
}

TEST(Distance, CrossedCylinders) {
  const Cylinder a{0.06, 0.35};
  const Cylinder b{0.04, 0.5};
  const Eigen::AngleAxisd cross(std::numbers::pi / 2, Vector3d::UnitX());
  for (double gap : {0.2, 0.01, 1e-4}) {
    const DistanceResult r = query(a, Isometry3d::Identity(), b, at({0.1 + gap, 0.0, 0.05}, cross));
    EXPECT_NEAR(r.distance, gap, 1e-9) << gap;
    expect_consistent(r);
  }
  // Crossed at an angle, one end disc facing the other's side: closed form is the disc-to-plane gap.
  const DistanceResult end = query(a, Isometry3d::Identity(), b, at({0.0, 0.0, 0.175 + 0.04 + 0.02}, cross));
  EXPECT_NEAR(end.distance, 0.02, 1e-9);
}

TEST(Distance, HullsBeyondACylinderEndMeetItsRim) {
  // Each hull lies above the top end disc and outside the radius, so the cylinder's closest point
  // is on the top rim: the reference is a search over the rim angle of the distance to the hull's
  // triangles (independent of GJK and of the cylinder step).
  constexpr unsigned kSeed = 23;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> radial(0.12, 0.2);
  std::uniform_real_distribution<double> height(0.22, 0.3);
  const Cylinder arm{0.06, 0.35};
  for (int k = 0; k < 40; ++k) {
    const ConvexPolytope hull = test::random_polytope(rng, 10, 0.03);
    const double phi = angle(rng);
    const double rho = radial(rng);
    const Isometry3d X_WH = at({rho * std::cos(phi), rho * std::sin(phi), height(rng)});
    const std::vector<Vector3d> v = test::world_vertices(hull, X_WH);
    auto to_hull = [&](double t) {
      const Vector3d p(0.06 * std::cos(t), 0.06 * std::sin(t), 0.175);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& tri : hull.triangles())
        d = std::min(d, test::point_triangle_distance(p, v[tri[0]], v[tri[1]], v[tri[2]]));
      return d;
    };
    // Coarse scan, then a ternary search around the best sample.
    double best_t = 0.0;
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 720; ++i) {
      const double t = 2.0 * std::numbers::pi * i / 720.0;
      const double d = to_hull(t);
      if (d < best) best = d, best_t = t;
    }
    double lo = best_t - 2.0 * std::numbers::pi / 720.0;
    double hi = best_t + 2.0 * std::numbers::pi / 720.0;
    for (int i = 0; i < 200; ++i) {
      const double m1 = lo + (hi - lo) / 3.0;
      const double m2 = hi - (hi - lo) / 3.0;
      if (to_hull(m1) < to_hull(m2)) {
        hi = m2;
      } else {
        lo = m1;
      }
    }
    const double expected = std::min(best, to_hull(0.5 * (lo + hi)));
    for (bool cylinder_first : {true, false}) {
      const DistanceResult r = cylinder_first ? query(arm, Isometry3d::Identity(), hull, X_WH)
                                              : query(hull, X_WH, arm, Isometry3d::Identity());
      EXPECT_EQ(r.status, DistanceStatus::kSeparated) << "seed " << kSeed << " case " << k;
      EXPECT_NEAR(r.distance, expected, 1e-9) << "seed " << kSeed << " case " << k;
      expect_consistent(r);
    }
  }
}

TEST(Distance, CylinderStepMovesAClampedLateralPointAlongTheRim) {
  // A simplex whose cylinder points lie on the lateral surface, against an edge above the top end:
  // the lateral answer's height is clamped to the end, so the closest point is on the top rim, and
  // the step must return the rim's closest pair (brute force over the angle), not the clamped point.
  const CylinderSupport arm = support_map(Cylinder{0.06, 0.35});
  const ConvexPolytope edge = ConvexPolytope::from_adjacency({{0.11, -0.05, 0.21}, {0.09, 0.07, 0.26}}, {{1}, {0}});
  const PolytopeSupport b = support_map(edge);
  const detail::MinkowskiDifference<CylinderSupport, PolytopeSupport> md(arm, b, Isometry3d::Identity(),
                                                                         Isometry3d::Identity());
  detail::GjkSimplex s;
  const Vector3d lateral(0.06, 0.0, 0.1);
  s.push(md.rebuild(lateral, edge.vertices()[0]));
  s.push(md.rebuild(lateral, edge.vertices()[1]));
  detail::SimplexSolution sol = s.solve(false);
  detail::CylinderStepMemo memo;
  ASSERT_TRUE(detail::try_cylinder_step(arm, b, md, s, sol, memo));
  double expected = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 2000000; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 2000000.0;
    const Vector3d p(0.06 * std::cos(t), 0.06 * std::sin(t), 0.175);
    expected = std::min(expected, test::point_segment_distance(p, edge.vertices()[0], edge.vertices()[1]));
  }
  EXPECT_NEAR(sol.v.norm(), expected, 1e-11);  // the sampling's own error is below 1e-12
  for (int k = 0; k < s.n; ++k) EXPECT_EQ(s.a[k].z(), 0.175);
}

TEST(Distance, PolytopesAgainstMinkowskiDifferenceReference) {
  constexpr unsigned kSeed = 16;
  std::mt19937 rng(kSeed);
  int penetrating = 0;
  for (int k = 0; k < 60; ++k) {
    const ConvexPolytope pa = test::random_polytope(rng, 12, 0.15);
    const ConvexPolytope pb = test::random_polytope(rng, 10, 0.1);
    const Isometry3d X_WA = test::random_pose(rng, 0.1);
    const Isometry3d X_WB = test::random_pose(rng, 0.2);
    const double expected =
        test::polytope_signed_distance(test::world_vertices(pa, X_WA), test::world_vertices(pb, X_WB));
    const DistanceResult r = query(pa, X_WA, pb, X_WB);
    EXPECT_NEAR(r.distance, expected, 1e-9) << "seed " << kSeed << " case " << k;
    expect_consistent(r);
    penetrating += expected < 0 ? 1 : 0;
  }
  EXPECT_GT(penetrating, 5);
  EXPECT_LT(penetrating, 55);
}

TEST(Distance, PenetrationDepthMatchesSeparatingAxisSearch) {
  constexpr unsigned kSeed = 17;
  std::mt19937 rng(kSeed);
  int checked = 0;
  for (int k = 0; k < 80; ++k) {
    const ConvexPolytope pa = test::random_polytope(rng, 10, 0.15);
    const ConvexPolytope pb = test::random_polytope(rng, 8, 0.12);
    const Isometry3d X_WA = test::random_pose(rng, 0.05);
    const Isometry3d X_WB = test::random_pose(rng, 0.1);
    const auto va = test::world_vertices(pa, X_WA);
    const auto vb = test::world_vertices(pb, X_WB);
    const double depth = test::sat_penetration_depth(va, pa, vb, pb);
    if (depth <= 0.0) continue;  // separated
    ++checked;
    const DistanceResult r = query(pa, X_WA, pb, X_WB);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.distance, -depth, 1e-6) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.distance, -depth, 1e-9) << "seed " << kSeed << " case " << k;
    // Translating B by the reported depth along the normal leaves the shapes touching.
    Isometry3d moved = X_WB;
    moved.translation() += -r.distance * r.normal_W;
    EXPECT_NEAR(query(pa, X_WA, pb, moved).distance, 0.0, 1e-8) << "seed " << kSeed << " case " << k;
    expect_consistent(r);
  }
  EXPECT_GT(checked, 20);
}

TEST(Distance, IsSymmetricAndInvariantUnderCommonMotion) {
  constexpr unsigned kSeed = 18;
  std::mt19937 rng(kSeed);
  const ConvexPolytope hull = test::ellipsoid_polytope(rng, 200, {0.05, 0.08, 0.25});
  const std::vector<Shape> shapes = {Sphere{0.07}, Capsule{0.04, 0.2}, Cylinder{0.06, 0.35}, Box{{0.05, 0.1, 0.2}},
                                     hull};
  for (int k = 0; k < 100; ++k) {
    const Shape& a = shapes[k % shapes.size()];
    const Shape& b = shapes[(k / shapes.size()) % shapes.size()];
    const Isometry3d X_WA = test::random_pose(rng, 0.3);
    const Isometry3d X_WB = test::random_pose(rng, 0.3);
    const Isometry3d motion = test::random_pose(rng, 2.0);
    const DistanceResult ab = query(a, X_WA, b, X_WB);
    const DistanceResult ba = query(b, X_WB, a, X_WA);
    const DistanceResult moved = query(a, motion * X_WA, b, motion * X_WB);
    EXPECT_NEAR(ab.distance, ba.distance, 2e-9) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(ab.distance, moved.distance, 2e-9) << "seed " << kSeed << " case " << k;
    expect_consistent(ab);
  }
}

TEST(Distance, CylinderPairsConvergeToTheTolerance) {
  // Two curved shapes: GJK's chords stop decreasing |v| before the gap closes, and the query must
  // not give up there (the cylinder step takes over) but prove its answer to the tolerance.
  constexpr unsigned kSeed = 77;
  std::mt19937 rng(kSeed);
  int separated = 0;
  for (int k = 0; k < 2000; ++k) {
    const Isometry3d X_WA = test::random_pose(rng, 0.3);
    const Isometry3d X_WB = test::random_pose(rng, 0.3);
    const DistanceResult r = query(Cylinder{0.06, 0.35}, X_WA, Cylinder{0.05, 0.2}, X_WB);
    if (r.distance <= 0.0) continue;
    ++separated;
    EXPECT_EQ(r.status, DistanceStatus::kSeparated) << "seed " << kSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kSeed << " case " << k;
    expect_consistent(r);
  }
  EXPECT_GT(separated, 1500);
}

TEST(Distance, SphereInsideACylinderLeavesSideways) {
  // A sphere whose centre lies inside a cylinder, nearer its lateral surface than its end discs:
  // the depth is the radii's sum minus the centre's distance from the axis (closed form), with the
  // sphere as a point core plus a margin and the cylinder padded or not.
  constexpr unsigned kSeed = 25;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  for (int k = 0; k < 40; ++k) {
    const double rho = 0.03 + 0.025 * u(rng);
    const double phi = 3.0 * u(rng);
    const Vector3d centre(rho * std::cos(phi), rho * std::sin(phi), 0.1 * u(rng));
    const double radius = 0.02 + 0.01 * u(rng);
    for (double padding : {0.0, 0.01}) {
      DistanceCache cache;
      const DistanceResult r = distance(PlacedShape{arm, at({0.1, 0.2, 0.3}), padding},
                                        PlacedShape{Sphere{radius}, at(Vector3d(0.1, 0.2, 0.3) + centre)}, {}, cache);
      EXPECT_NEAR(r.distance, rho - arm.radius - radius - padding, 1e-12) << "seed " << kSeed << " case " << k;
      EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kSeed << " case " << k;
      expect_consistent(r);
    }
  }
}

// A square pyramid (apex at its origin, base 0.1 m along +x, half-width 0.03 m): placed with its
// apex a depth `delta` inside a convex shape's face and pointing into it, it leaves by `delta`
// straight back (its other points recede faster than the apex).
ConvexPolytope spike() {
  std::vector<Vector3d> v = {Vector3d::Zero()};
  for (double y : {-0.03, 0.03}) {
    for (double z : {-0.03, 0.03}) v.emplace_back(0.1, y, z);
  }
  return perception::convex_hull(v);
}

TEST(Distance, HullVertexInsideACylinderSideLeavesSidewaysBeforeGjkIterates) {
  // The apex inside the lateral surface: the depth is the apex's distance to that surface (closed
  // form). A vertex of the hull inside the cylinder proves the overlap at once, so most of these
  // queries end in the lateral exit with no GJK iteration.
  constexpr unsigned kSeed = 31;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  const ConvexPolytope hull = spike();
  int early = 0;
  for (int k = 0; k < 40; ++k) {
    const Isometry3d X_WC = test::random_pose(rng, 0.3);
    const double delta = 1e-3 + 0.019 * u(rng);
    const double phi = 2.0 * std::numbers::pi * u(rng);
    const Vector3d radial(std::cos(phi), std::sin(phi), 0.0);
    // Spike frame in the cylinder's: apex at radius r - delta, +x (towards the base) outwards,
    // rolled at random about that axis.
    Isometry3d X_CS = Isometry3d::Identity();
    X_CS.linear() = (Eigen::AngleAxisd(phi, Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(2.0 * std::numbers::pi * u(rng), Vector3d::UnitX()))
                        .toRotationMatrix();
    X_CS.translation() = (arm.radius - delta) * radial + Vector3d(0.0, 0.0, 0.2 * u(rng) - 0.1);
    const DistanceResult r = query(arm, X_WC, hull, X_WC * X_CS);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.distance, -delta, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.normal_W.dot(X_WC.linear() * radial), 1.0, 1e-9) << "seed " << kSeed << " case " << k;
    expect_consistent(r);
    early += r.iterations == 0 ? 1 : 0;
  }
  EXPECT_GE(early, 20) << "seed " << kSeed;
}

TEST(Distance, HullVertexInsideACylinderEndLeavesThroughTheEndDisc) {
  // The apex inside an end disc, near the axis: the depth is its distance to the disc (closed form).
  // The vertex inside proves the overlap before GJK iterates, the lateral exit does not apply, and
  // GJK and EPA take over.
  constexpr unsigned kSeed = 32;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  const ConvexPolytope hull = spike();
  for (int k = 0; k < 30; ++k) {
    const Isometry3d X_WC = test::random_pose(rng, 0.3);
    const double delta = 1e-3 + 0.019 * u(rng);
    const double side = k % 2 == 0 ? 1.0 : -1.0;  // which end
    // Apex within 0.02 m of the axis (so leaving sideways takes at least 0.04 m), +x along ±z.
    Isometry3d X_CS = Isometry3d::Identity();
    X_CS.linear() = (Eigen::AngleAxisd(-side * 0.5 * std::numbers::pi, Vector3d::UnitY()) *
                     Eigen::AngleAxisd(2.0 * std::numbers::pi * u(rng), Vector3d::UnitX()))
                        .toRotationMatrix();
    X_CS.translation() = Vector3d(0.04 * u(rng) - 0.02, 0.04 * u(rng) - 0.02, side * (0.5 * arm.length - delta));
    const DistanceResult r = query(arm, X_WC, hull, X_WC * X_CS);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.distance, -delta, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.normal_W.dot(X_WC.linear() * Vector3d(0.0, 0.0, side)), 1.0, 1e-9)
        << "seed " << kSeed << " case " << k;
    expect_consistent(r);
  }
}

TEST(Distance, CylinderRimInAHullFaceLeavesThroughTheFace) {
  // A tilted cylinder whose lowest rim point dips `delta` below the top face of a wide slab, far
  // from the slab's edges: locally the slab is a half-space, so the depth is delta (closed form)
  // along the face normal. The face exit proves it with one support call (no EPA).
  constexpr unsigned kSeed = 33;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  std::vector<Vector3d> corners;
  for (int k = 0; k < 8; ++k) corners.emplace_back(k & 1 ? 0.4 : -0.4, k & 2 ? 0.4 : -0.4, k & 4 ? 0.0 : -0.1);
  const ConvexPolytope slab = perception::convex_hull(corners);
  int by_face = 0;
  for (int k = 0; k < 40; ++k) {
    const Isometry3d X_W = test::random_pose(rng, 0.3);  // a common motion of both shapes
    const double delta = 1e-4 + 0.005 * u(rng);
    const double tilt = 0.35 + 0.9 * u(rng);  // 20-72 degrees from the slab normal
    const double heading = 2.0 * std::numbers::pi * u(rng);
    Isometry3d X_SC = Isometry3d::Identity();  // the cylinder in the slab's frame
    X_SC.linear() =
        (Eigen::AngleAxisd(heading, Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt, Vector3d::UnitX())).toRotationMatrix();
    // Lowest point of the lower rim: the centre less half the length along the axis and the radius
    // along the rim's steepest descent, i.e. cos(tilt) * h + sin(tilt) * r below the centre.
    const double drop = 0.5 * arm.length * std::cos(tilt) + arm.radius * std::sin(tilt);
    X_SC.translation() = Vector3d(0.1 * u(rng) - 0.05, 0.1 * u(rng) - 0.05, drop - delta);
    const DistanceResult r = query(arm, X_W * X_SC, slab, X_W);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(r.distance, -delta, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kSeed << " case " << k;
    // The slab leaves downwards (B moves along the normal), away from the arm.
    EXPECT_NEAR(r.normal_W.dot(X_W.linear() * -Vector3d::UnitZ()), 1.0, 1e-9) << "seed " << kSeed << " case " << k;
    expect_consistent(r);
    by_face += r.penetration_iterations == 1 ? 1 : 0;
  }
  EXPECT_GE(by_face, 30) << "seed " << kSeed;
}

TEST(Distance, CylinderHullPenetrationMatchesDirectionSearch) {
  // Penetrating a cylinder and a hull of random points on the forearm ellipsoid: the depth against
  // a search over the directions where the touching features put it (test::cylinder_polytope_depth),
  // exits through the lateral surface (no EPA) and through a rim or an end disc (EPA) both covered.
  constexpr unsigned kSeed = 24;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> offset(-0.12, 0.12);
  const Cylinder arm{0.06, 0.35};
  int lateral = 0;
  int other = 0;
  for (int k = 0; k < 300 && lateral + other < 60; ++k) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, 24, {0.05, 0.08, 0.25});
    Isometry3d X_WC = test::random_pose(rng, 0.0);
    X_WC.translation() = Vector3d(offset(rng), offset(rng), 2.5 * offset(rng));
    const DistanceResult r = query(arm, X_WC, hull, Isometry3d::Identity());
    if (!(r.distance < -1e-3 && r.distance > -0.03)) continue;
    const Vector3d n_C = X_WC.linear().transpose() * r.normal_W;
    (std::abs(n_C.z()) < 1e-12 ? lateral : other) += 1;
    const std::vector<Vector3d> v = test::world_vertices(hull, Isometry3d::Identity());
    const double depth = test::cylinder_polytope_depth(arm.radius, 0.5 * arm.length, X_WC, v, hull);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(-r.distance, depth, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kSeed << " case " << k;
    // The reported normal separates by the reported depth: the translation along it (closed-form
    // support of the cylinder, every vertex of the hull) is the depth.
    const Vector3d u = -r.normal_W;  // the arm (A) leaves along -normal
    const Vector3d u_C = X_WC.linear().transpose() * r.normal_W;
    double back = -std::numeric_limits<double>::infinity();
    for (const auto& p : v) back = std::max(back, p.dot(u));
    const double along = X_WC.translation().dot(r.normal_W) + arm.radius * std::hypot(u_C.x(), u_C.y()) +
                         0.5 * arm.length * std::abs(u_C.z()) + back;
    EXPECT_NEAR(along, -r.distance, 1e-9) << "seed " << kSeed << " case " << k;
    expect_consistent(r);
  }
  EXPECT_GE(lateral, 15);
  EXPECT_GE(other, 5);
}

// Hulls of `points` random points on a forearm ellipsoid, each with a cylinder tilted 20-70 degrees from a random
// face's normal whose deepest point across that face dips `min_depth` to `min_depth + depth_span` below the face's
// centroid: every depth against the direction search of test::cylinder_polytope_depth, and the queries the face exit
// answered (one support call, no EPA) report minus a hull face normal, for at least half of the cases.
void expect_face_exit_matches_direction_search(unsigned seed, int points, int cases, double min_depth,
                                               double depth_span) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  const CylinderSupport cylinder = support_map(arm);
  int by_face = 0;
  for (int k = 0; k < cases; ++k) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, points, {0.05, 0.08, 0.25});
    const auto& t = hull.triangles()[static_cast<std::size_t>(u(rng) * hull.triangles().size())];
    const auto v = hull.vertices();
    const Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).normalized();
    const Vector3d centroid = (v[t[0]] + v[t[1]] + v[t[2]]) / 3.0;
    const Eigen::AngleAxisd spin(2.0 * std::numbers::pi * u(rng), n);
    const double tilt = 0.35 + 0.87 * u(rng);
    const Vector3d axis = spin * (std::cos(tilt) * n + std::sin(tilt) * n.unitOrthogonal());
    Isometry3d X_WC = Isometry3d::Identity();
    X_WC.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
    int hint = -1;
    const Vector3d deepest = X_WC.linear() * cylinder.support(X_WC.linear().transpose() * -n, hint);
    const double delta = min_depth + depth_span * u(rng);
    X_WC.translation() = centroid - delta * n - deepest;
    const DistanceResult r = query(arm, X_WC, hull, Isometry3d::Identity());
    const std::vector<Vector3d> w = test::world_vertices(hull, Isometry3d::Identity());
    const double depth = test::cylinder_polytope_depth(arm.radius, 0.5 * arm.length, X_WC, w, hull);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << seed << " case " << k;
    EXPECT_NEAR(-r.distance, depth, 1e-9) << "seed " << seed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << seed << " case " << k;
    expect_consistent(r);
    const Vector3d n_C = X_WC.linear().transpose() * r.normal_W;
    if (r.penetration_iterations != 1 || std::abs(n_C.z()) < 1e-12) continue;  // EPA or the lateral exit
    double best = 0.0;
    for (const auto& plane : hull.face_planes()) best = std::max(best, -plane.normal.dot(r.normal_W));
    if (best < 1.0 - 1e-12) continue;  // the rim or end exit
    ++by_face;
  }
  EXPECT_GE(by_face, cases / 2) << "seed " << seed;
}

TEST(Distance, CylinderHullFaceExitMatchesDirectionSearch) {
  // Hulls of 32 points, 20 cases, 1-5 mm deep.
  expect_face_exit_matches_direction_search(34, 32, 20, 1e-3, 4e-3);
}

TEST(Distance, CylinderHullFaceExitOnLargerHullsMatchesDirectionSearch) {
  // Hulls of 70 points (136 triangles, more than the face exit once scanned: it now descends over the faces and
  // checks every plane on any hull size), 4 cases, 0.5-2.5 mm deep.
  expect_face_exit_matches_direction_search(54, 70, 4, 5e-4, 2e-3);
}

// The penetration depth of a cylinder and a segment, min over unit u of h_C(u) + max(-u·v1, -u·v2), by
// direction search: 4000 directions spread over the sphere, each of the best five refined by shrinking
// coordinate steps. Every value is the function at some direction: an upper bound of the minimum.
double segment_depth_by_search(double radius, double half_length, const Vector3d& v1, const Vector3d& v2) {
  auto value = [&](Vector3d u) {
    u.normalize();
    return radius * std::hypot(u.x(), u.y()) + half_length * std::abs(u.z()) + std::max(-u.dot(v1), -u.dot(v2));
  };
  constexpr int kDirections = 4000;
  std::vector<std::pair<double, Vector3d>> samples;
  for (int i = 0; i < kDirections; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / kDirections;
    const double phi = i * std::numbers::pi * (3.0 - std::sqrt(5.0));
    const double rho = std::sqrt(1.0 - z * z);
    const Vector3d u(rho * std::cos(phi), rho * std::sin(phi), z);
    samples.emplace_back(value(u), u);
  }
  std::partial_sort(samples.begin(), samples.begin() + 5, samples.end(),
                    [](const auto& x, const auto& y) { return x.first < y.first; });
  double best = samples[0].first;
  for (int s = 0; s < 5; ++s) {
    Vector3d u = samples[s].second;
    double f = samples[s].first;
    for (double step = 0.05; step > 1e-12; step *= 0.5) {
      for (bool moved = true; moved;) {
        moved = false;
        for (int axis = 0; axis < 3; ++axis) {
          for (double sign : {1.0, -1.0}) {
            const Vector3d trial = (u + sign * step * Vector3d::Unit(axis)).normalized();
            const double g = value(trial);
            if (g < f) f = g, u = trial, moved = true;
          }
        }
      }
    }
    best = std::min(best, f);
  }
  // The great circle across the segment, where the two terms of the maximum meet (a ridge the steps
  // above cannot follow): a dense sample, then golden-section refinement of the best three.
  return std::min(best, test::great_circle_minimum(value, (v2 - v1).normalized(), 720, 80));
}

TEST(Distance, SegmentDepthIsAProvenLowerBoundMetAtItsDirection) {
  // Segments from above an end disc to beyond the lateral surface (through a rim) and random chords:
  // every bound the closed form gives lies below the direction search's minimum (an upper bound of the
  // true one), and where the segment crosses a rim the bound is met within 1e-9 m at its own direction.
  constexpr unsigned kSegmentSeed = 61;
  std::mt19937 rng(kSegmentSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double radius = 0.06;
  const double half_length = 0.175;
  auto value = [&](const Vector3d& d, const Vector3d& v1, const Vector3d& v2) {
    return radius * std::hypot(d.x(), d.y()) + half_length * std::abs(d.z()) + std::max(-d.dot(v1), -d.dot(v2));
  };
  int tight = 0;
  int valid = 0;
  for (int k = 0; k < 60; ++k) {
    // A point near the top rim, 0-15 mm inside, and a direction through it.
    const double angle = std::numbers::pi * u(rng);
    const double inset = 0.0075 * (1.0 + u(rng));
    const Vector3d rim_point((radius - inset) * std::cos(angle), (radius - inset) * std::sin(angle),
                             half_length - inset * (1.0 + u(rng)) * 0.5);
    const Vector3d radial(std::cos(angle), std::sin(angle), 0.0);
    const Vector3d along = (radial - Vector3d::UnitZ() + 0.8 * Vector3d(u(rng), u(rng), u(rng))).normalized();
    const bool chord = k % 4 == 3;  // a random chord instead
    const Vector3d v1 = chord ? Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng)) : Vector3d(rim_point - 0.1 * along);
    const Vector3d v2 = chord ? Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.3 * u(rng)) : Vector3d(rim_point + 0.1 * along);
    const detail::SegmentDepth depth = detail::cylinder_segment_depth(radius, half_length, v1, v2);
    if (!depth.valid) continue;
    ++valid;
    const double search = segment_depth_by_search(radius, half_length, v1, v2);
    EXPECT_LE(depth.lower, search + 1e-12) << "seed " << kSegmentSeed << " case " << k;
    EXPECT_NEAR(depth.direction.norm(), 1.0, 1e-12) << "seed " << kSegmentSeed << " case " << k;
    const double at_direction = value(depth.direction, v1, v2);
    EXPECT_GE(at_direction, depth.lower - 1e-12) << "seed " << kSegmentSeed << " case " << k;
    if (at_direction - depth.lower <= 1e-9) {
      ++tight;
      EXPECT_NEAR(depth.lower, search, 1e-9) << "seed " << kSegmentSeed << " case " << k;
    }
  }
  EXPECT_GE(valid, 30) << "seed " << kSegmentSeed;
  EXPECT_GE(tight, 20) << "seed " << kSegmentSeed;
}

TEST(Distance, CylinderHullRimExitMatchesDirectionSearch) {
  // Hulls of 32 points on the forearm ellipsoid, each with a cylinder whose top rim dips 1-10 mm across a
  // random hull edge, the rim's outward corner direction (20-70 degrees up from radial) against the edge's
  // outward normal: the queries answered by one support call with a normal that is neither across the axis
  // nor minus a hull face normal (the rim exit) report the depth of test::cylinder_polytope_depth's
  // direction search within 1e-9 m and a bracket of at most 1e-9 m.
  constexpr unsigned kRimSeed = 62;
  std::mt19937 rng(kRimSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  int by_rim = 0;
  for (int k = 0; k < 30; ++k) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, 32, {0.05, 0.08, 0.25});
    const auto& t = hull.triangles()[static_cast<std::size_t>(u(rng) * hull.triangles().size())];
    const auto v = hull.vertices();
    const Vector3d m = 0.5 * (v[t[0]] + v[t[1]]);
    // The edge's outward normal: the mean of its two faces' normals.
    Vector3d n = Vector3d::Zero();
    for (const auto& plane : hull.face_planes()) {
      const auto& f = hull.triangles()[&plane - hull.face_planes().data()];
      const bool has0 = f[0] == t[0] || f[1] == t[0] || f[2] == t[0];
      const bool has1 = f[0] == t[1] || f[1] == t[1] || f[2] == t[1];
      if (has0 && has1) n += plane.normal;
    }
    n.normalize();
    const double phi = 2.0 * std::numbers::pi * u(rng);
    const double alpha = 0.35 + 0.87 * u(rng);
    const Vector3d corner(std::cos(alpha) * std::cos(phi), std::cos(alpha) * std::sin(phi), std::sin(alpha));
    const Eigen::Quaterniond onto = Eigen::Quaterniond::FromTwoVectors(corner, -n);
    const Eigen::AngleAxisd spin(2.0 * std::numbers::pi * u(rng), -n);
    Isometry3d X_WC = Isometry3d::Identity();
    X_WC.linear() = (spin * onto).toRotationMatrix();
    const Vector3d rim_point(arm.radius * std::cos(phi), arm.radius * std::sin(phi), 0.5 * arm.length);
    const double delta = 1e-3 + 9e-3 * u(rng);
    X_WC.translation() = m - delta * n - X_WC.linear() * rim_point;
    const DistanceResult r = query(arm, X_WC, hull, Isometry3d::Identity());
    if (r.penetration_iterations != 1) continue;
    const Vector3d n_C = X_WC.linear().transpose() * r.normal_W;
    if (std::abs(n_C.z()) < 1e-12) continue;  // the lateral exit
    double face = 0.0;
    for (const auto& plane : hull.face_planes()) face = std::max(face, -plane.normal.dot(r.normal_W));
    if (face > 1.0 - 1e-12) continue;  // the face exit
    ++by_rim;
    const std::vector<Vector3d> w = test::world_vertices(hull, Isometry3d::Identity());
    const double depth = test::cylinder_polytope_depth(arm.radius, 0.5 * arm.length, X_WC, w, hull);
    EXPECT_EQ(r.status, DistanceStatus::kPenetrating) << "seed " << kRimSeed << " case " << k;
    EXPECT_NEAR(-r.distance, depth, 1e-9) << "seed " << kRimSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kRimSeed << " case " << k;
    expect_consistent(r);
  }
  EXPECT_GE(by_rim, 15) << "seed " << kRimSeed;
}

TEST(Distance, CylinderHullEndExitMatchesDirectionSearch) {
  // A hull of 32 points resting its lowest vertex 1-10 mm deep in the top disc of an upright cylinder, at most
  // 20 mm off the axis: the depth is that vertex's, proven by one support call along the axis (the end exit),
  // and matches the direction search of test::cylinder_polytope_depth within 1e-9 m.
  constexpr unsigned kEndSeed = 63;
  std::mt19937 rng(kEndSeed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Cylinder arm{0.06, 0.35};
  int by_end = 0;
  for (int k = 0; k < 10; ++k) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, 32, {0.05, 0.08, 0.25});
    const Isometry3d X_WH = test::random_pose(rng, 0.0);
    std::vector<Vector3d> placed = test::world_vertices(hull, X_WH);
    const Vector3d lowest = *std::min_element(placed.begin(), placed.end(),
                                              [](const Vector3d& a, const Vector3d& b) { return a.z() < b.z(); });
    const double delta = 5.5e-3 + 4.5e-3 * u(rng);
    const Isometry3d X_WC(Eigen::Translation3d(lowest - Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.175 - delta)));
    const DistanceResult r = query(arm, X_WC, hull, X_WH);
    const double depth = test::cylinder_polytope_depth(arm.radius, 0.5 * arm.length, X_WC, placed, hull);
    EXPECT_NEAR(-r.distance, depth, 1e-9) << "seed " << kEndSeed << " case " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9) << "seed " << kEndSeed << " case " << k;
    expect_consistent(r);
    if (r.penetration_iterations == 1 && std::abs(std::abs(r.normal_W.z()) - 1.0) < 1e-12) ++by_end;
  }
  EXPECT_GE(by_end, 5) << "seed " << kEndSeed << " " << by_end;
}

TEST(Distance, LateralExitFindsTheHullPointNearestTheAxisLine) {
  // The shadow GJK of the lateral exit (detail::nearest_to_axis) against a scan of every hull vertex
  // and edge projected across the axis; where GJK on a 10 m segment along the axis (a 3-D query)
  // finds that the axis line meets the hull, the shadow search must say so.
  constexpr unsigned kSeed = 55;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> offset(-0.15, 0.15);
  const CylinderSupport cylinder{0.06, 0.175};
  int found = 0;
  int meets = 0;
  for (int k = 0; k < 60; ++k) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, 20 + 10 * (k % 5), {0.05, 0.08, 0.25});
    const PolytopeSupport polytope = support_map(hull);
    Isometry3d X_WC = test::random_pose(rng, 0.0);
    X_WC.translation() = Vector3d(offset(rng), offset(rng), 2.0 * offset(rng));
    const detail::MinkowskiDifference md(cylinder, polytope, X_WC, Isometry3d::Identity());
    DistanceCache line_cache;
    const DistanceResult line =
        distance(SegmentSupport{5.0}, X_WC, polytope, Isometry3d::Identity(), DistanceOptions{}, line_cache);
    int hint = -1;
    int calls = 0;
    Vector3d p;
    const bool ok = detail::nearest_to_axis(polytope, md, hull.vertices()[0], 1e-12, hint, p, calls);
    if (line.distance <= 1e-9) {
      ++meets;
      EXPECT_FALSE(ok && std::hypot(p.x(), p.y()) > 1e-9) << "seed " << kSeed << " case " << k;
      continue;
    }
    ASSERT_TRUE(ok) << "seed " << kSeed << " case " << k;
    ++found;
    // Brute force: the shadow's point nearest the axis lies on a projected vertex or edge.
    const Isometry3d X_CW = X_WC.inverse();
    auto flat = [&](const Vector3d& v_W) { return Eigen::Vector2d((X_CW * v_W).head<2>()); };
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < hull.vertex_count(); ++i) {
      const Eigen::Vector2d a = flat(hull.vertices()[i]);
      nearest = std::min(nearest, a.norm());
      for (int j : hull.neighbours(i)) {
        const Eigen::Vector2d e = flat(hull.vertices()[j]) - a;
        const double t = std::clamp(-a.dot(e) / e.squaredNorm(), 0.0, 1.0);
        nearest = std::min(nearest, (a + t * e).norm());
      }
    }
    EXPECT_NEAR(std::hypot(p.x(), p.y()), nearest, 1e-9) << "seed " << kSeed << " case " << k;
    EXPECT_NEAR(line.distance, nearest, 1e-9) << "seed " << kSeed << " case " << k;
    // The point is a point of the hull (within rounding of every face plane).
    for (const auto& plane : hull.face_planes()) {
      EXPECT_LE(plane.normal.dot(X_WC * p) - plane.offset, 1e-12) << "seed " << kSeed << " case " << k;
    }
  }
  EXPECT_GE(found, 20) << "seed " << kSeed;
  EXPECT_GE(meets, 5) << "seed " << kSeed;
}

TEST(Distance, WarmStartGivesTheColdAnswer) {
  constexpr unsigned kSeed = 19;
  std::mt19937 rng(kSeed);
  const ConvexPolytope hull = test::ellipsoid_polytope(rng, 300, {0.05, 0.08, 0.25});
  const Cylinder arm{0.06, 0.35};
  std::normal_distribution<double> step(0.0, 0.001);
  Isometry3d X_WB = at({0.15, 0.05, 0.0}, Eigen::AngleAxisd(0.3, Vector3d::UnitY()));
  DistanceCache warm;
  int penetrating = 0;
  for (int k = 0; k < 400; ++k) {
    X_WB.translation() += Vector3d(step(rng) - 0.0004, step(rng), step(rng));  // drifts through contact
    X_WB.linear() = X_WB.linear() * Eigen::AngleAxisd(0.002, Vector3d::UnitZ()).toRotationMatrix();
    const DistanceResult w = distance(PlacedShape{hull, Isometry3d::Identity()}, PlacedShape{arm, X_WB}, {}, warm);
    const DistanceResult c = query(hull, Isometry3d::Identity(), arm, X_WB);
    EXPECT_NEAR(w.distance, c.distance, 2e-9) << "seed " << kSeed << " step " << k;
    EXPECT_EQ(w.status, c.status) << "seed " << kSeed << " step " << k;
    penetrating += c.distance < 0 ? 1 : 0;
  }
  EXPECT_GT(penetrating, 10);   // the walk crosses into contact...
  EXPECT_LT(penetrating, 390);  // ...and is not all in it
}

TEST(Distance, CutoffStopsWithAProvenLowerBound) {
  std::mt19937 rng(20);
  const ConvexPolytope hull = test::ellipsoid_polytope(rng, 500, {0.05, 0.08, 0.25});
  DistanceOptions options;
  options.cutoff = 0.1;
  for (double x : {0.4, 0.8, 2.0}) {
    const Isometry3d X_WB = at({x, 0.0, 0.0});
    DistanceCache cache;
    const DistanceResult r =
        distance(PlacedShape{hull, Isometry3d::Identity()}, PlacedShape{Cylinder{0.06, 0.35}, X_WB}, options, cache);
    const DistanceResult exact = query(hull, Isometry3d::Identity(), Cylinder{0.06, 0.35}, X_WB);
    EXPECT_EQ(r.status, DistanceStatus::kAboveCutoff);
    EXPECT_GT(r.lower_bound, options.cutoff);
    EXPECT_LE(r.lower_bound, exact.distance + 1e-12);
    EXPECT_GE(r.upper_bound, exact.distance - 1e-12);
    EXPECT_LE(r.iterations, exact.iterations);
  }
  // Below the cutoff the query is exact.
  const DistanceResult near = query(hull, Isometry3d::Identity(), Cylinder{0.06, 0.35}, at({0.15, 0, 0}), options);
  EXPECT_EQ(near.status, DistanceStatus::kSeparated);
  EXPECT_EQ(near.distance, query(hull, Isometry3d::Identity(), Cylinder{0.06, 0.35}, at({0.15, 0, 0})).distance);
}

TEST(Distance, InflatedCylinderIsCylinderPlusPadding) {
  std::mt19937 rng(21);
  const ConvexPolytope hull = test::ellipsoid_polytope(rng, 128, {0.05, 0.08, 0.25});
  for (int k = 0; k < 50; ++k) {
    const Isometry3d X_WB = test::random_pose(rng, 0.4);
    const DistanceResult bare = query(hull, Isometry3d::Identity(), Cylinder{0.06, 0.35}, X_WB);
    DistanceCache cache;
    const DistanceResult padded =
        distance(PlacedShape{hull, Isometry3d::Identity()}, PlacedShape{Cylinder{0.06, 0.35}, X_WB, 0.02}, {}, cache);
    // Separated or not, growing one shape by r lowers the signed distance by exactly r.
    EXPECT_NEAR(padded.distance, bare.distance - 0.02, 1e-8) << "seed 21 case " << k;
    // The templated kernel with the composable wrapper gives the same.
    DistanceCache c2;
    const DistanceResult t = distance(support_map(hull), Isometry3d::Identity(),
                                      inflate(support_map(Cylinder{0.06, 0.35}), 0.02), X_WB, {}, c2);
    EXPECT_EQ(t.distance, padded.distance);
  }
}

TEST(Distance, DegenerateHulls) {
  // A single point, a segment and a flat square, against a sphere: closed forms.
  const ConvexPolytope point = perception::convex_hull(std::vector<Vector3d>{{0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}});
  const ConvexPolytope segment = perception::convex_hull(std::vector<Vector3d>{{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}});
  const ConvexPolytope square = perception::convex_hull(
      std::vector<Vector3d>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}, {1, 1, 0}});
  const Sphere s{0.1};
  EXPECT_NEAR(query(point, Isometry3d::Identity(), s, at({0.1, 0.2, 1.3})).distance, 0.9, 1e-12);
  EXPECT_NEAR(query(segment, Isometry3d::Identity(), s, at({0.3, 0.5, 0})).distance, 0.4, 1e-12);
  EXPECT_NEAR(query(segment, Isometry3d::Identity(), s, at({1.3, 0.4, 0})).distance, 0.4, 1e-12);
  EXPECT_NEAR(query(square, Isometry3d::Identity(), s, at({0.3, 0.6, 0.5})).distance, 0.4, 1e-12);
  EXPECT_NEAR(query(square, Isometry3d::Identity(), s, at({1.3, 1.4, 0})).distance, 0.4, 1e-12);
  // Flat hull through a box: penetration is the box's half-thickness plus nothing of the square.
  const DistanceResult through = query(square, Isometry3d::Identity(), Box{{0.1, 0.1, 0.05}}, at({0.5, 0.5, 0.01}));
  EXPECT_EQ(through.status, DistanceStatus::kPenetrating);
  EXPECT_NEAR(through.distance, -0.04, 1e-9);  // box spans z in [-0.04, 0.06]: moving it up by 0.04 is shortest
  // Duplicate vertices given directly (no hull step) change nothing.
  const ConvexPolytope dup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
                           {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {4, 2, 3}});
  EXPECT_NEAR(query(dup, Isometry3d::Identity(), s, at({1, 1, 1})).distance,
              (Vector3d(1, 1, 1) - Vector3d(1, 1, 1) / 3.0).norm() - 0.1, 1e-12);
}

TEST(Distance, ExactlyTouchingShapes) {
  const Box box = Box::from_size({0.2, 0.2, 0.2});
  const DistanceResult faces = query(box, Isometry3d::Identity(), box, at({0.2, 0.05, 0.0}));
  EXPECT_EQ(faces.status, DistanceStatus::kTouching);
  EXPECT_NEAR(faces.distance, 0.0, 1e-9);
  const DistanceResult spheres = query(Sphere{0.25}, Isometry3d::Identity(), Sphere{0.5}, at({0.0, 0.75, 0.0}));
  EXPECT_EQ(spheres.status, DistanceStatus::kTouching);
  EXPECT_NEAR(spheres.distance, 0.0, 1e-12);
  const DistanceResult corner = query(box, Isometry3d::Identity(), box, at({0.2, 0.2, 0.2}));
  EXPECT_EQ(corner.status, DistanceStatus::kTouching);
  const Cylinder c{0.06, 0.35};
  const DistanceResult sides = query(c, Isometry3d::Identity(), c, at({0.12, 0.0, 0.0}));
  EXPECT_NEAR(sides.distance, 0.0, 1e-9);
  EXPECT_NE(sides.status, DistanceStatus::kSeparated);
}

TEST(Distance, HugeAndTinyScales) {
  for (double scale : {1e-4, 1e-2, 1.0, 1e2, 1e3}) {
    const Box box = Box::from_size(Vector3d(1, 2, 3) * scale);
    const Vector3d c = Vector3d(1.5, 0.3, 0.2) * scale;  // x gap 1.5 - 0.5 - 0.25 = 0.75 scale
    const DistanceResult r = query(box, Isometry3d::Identity(), Sphere{0.25 * scale}, at(c));
    EXPECT_NEAR(r.distance, 0.75 * scale, 1e-9 + 1e-12 * scale) << scale;
    const DistanceResult cyl =
        query(Cylinder{0.06 * scale, 0.35 * scale}, Isometry3d::Identity(), Cylinder{0.06 * scale, 0.35 * scale},
              at(Vector3d(0.13, 0.0, 0.05) * scale, Eigen::AngleAxisd(1.0, Vector3d::UnitZ())));
    EXPECT_NEAR(cyl.distance, 0.01 * scale, 1e-9 + 1e-11 * scale) << scale;
    const DistanceResult pen = query(box, Isometry3d::Identity(), box, at(Vector3d(0.9, 0.1, 0.1) * scale));
    EXPECT_NEAR(pen.distance, -0.1 * scale, 1e-9 + 1e-11 * scale) << scale;
  }
}

TEST(Distance, NearlyParallelFacesAndEdges) {
  const Box box = Box::from_size({0.4, 0.4, 0.4});
  for (double angle : {1e-9, 1e-7, 1e-5}) {
    // Faces almost parallel, gap 1 mm: the nearest point is the tilted box's lowest edge.
    const Isometry3d X_WB = at({0.0, 0.0, 0.401}, Eigen::AngleAxisd(angle, Vector3d::UnitX()));
    const double expected = 0.401 - 0.2 - 0.2 * (std::cos(angle) + std::sin(angle));
    EXPECT_NEAR(query(box, Isometry3d::Identity(), box, X_WB).distance, expected, 1e-9) << angle;
    // Edges almost parallel: a box turned about z then lifted so edges face each other.
    const Isometry3d X_edge =
        at({0.0, 0.4 * std::sqrt(2.0) + 1e-3, 0.0}, Eigen::AngleAxisd(std::numbers::pi / 4 + angle, Vector3d::UnitX()));
    const Isometry3d X_ref = at({0.0, 0.0, 0.0}, Eigen::AngleAxisd(std::numbers::pi / 4, Vector3d::UnitX()));
    const DistanceResult r = query(box, X_ref, box, X_edge);
    EXPECT_NEAR(r.distance, 1e-3, 2e-6) << angle;  // edge tilt changes the gap by ~angle * 0.2 m
    expect_consistent(r);
  }
}

TEST(Distance, NonFinitePoseIsReportedNotPropagated) {
  Isometry3d bad = Isometry3d::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  const DistanceResult r = query(Sphere{0.1}, Isometry3d::Identity(), Box{{0.1, 0.1, 0.1}}, bad);
  EXPECT_EQ(r.status, DistanceStatus::kInvalidInput);
  EXPECT_EQ(r.distance, -std::numeric_limits<double>::infinity());  // fails safe: reads as deep contact
  EXPECT_TRUE(r.p_WA.allFinite());
  bad.translation().x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(query(Sphere{0.1}, bad, Sphere{0.1}, Isometry3d::Identity()).status, DistanceStatus::kInvalidInput);
  // Any one non-finite entry of either pose's rotation or translation, of a turned pose (so no
  // entry is multiplied only by zeros), is caught.
  const Isometry3d turned = at({0.3, -0.2, 0.5}, Eigen::AngleAxisd(0.4, Vector3d(1, 2, 3).normalized()));
  for (const double value : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()}) {
    for (int entry = 0; entry < 12; ++entry) {
      for (const bool on_a : {true, false}) {
        Isometry3d X = turned;
        X.matrix()(entry % 3, entry / 3) = value;
        const DistanceResult one = on_a ? query(Cylinder{0.06, 0.35}, X, Box{{0.1, 0.2, 0.3}}, Isometry3d::Identity())
                                        : query(Cylinder{0.06, 0.35}, Isometry3d::Identity(), Box{{0.1, 0.2, 0.3}}, X);
        EXPECT_EQ(one.status, DistanceStatus::kInvalidInput)
            << "entry " << entry << " value " << value << " on A " << on_a;
      }
    }
  }
}

TEST(Validate, RejectsUnusableShapes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(validate(Sphere{0.0}, "a.json"), InputError);
  EXPECT_THROW(validate(Sphere{nan}, "a.json"), InputError);
  EXPECT_THROW(validate(Capsule{0.1, -1.0}, "a.json"), InputError);
  EXPECT_THROW(validate(Cylinder{0.1, inf}, "a.json"), InputError);
  EXPECT_THROW(validate(Box{{0.1, 0.0, 0.1}}, "a.json"), InputError);
  EXPECT_NO_THROW(validate(Capsule{0.1, 0.0}, "a.json"));
  EXPECT_NO_THROW(validate(Cylinder{0.06, 0.35}, "a.json"));
  try {
    validate(Cylinder{-0.06, 0.35}, "link 3");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("link 3: cylinder radius"), std::string::npos) << e.what();
  }
  PlacedShape p{Sphere{0.1}};
  p.X_WS.linear() *= 2.0;
  EXPECT_THROW(validate(p, "b"), InputError);
  p.X_WS.setIdentity();
  p.margin = -0.01;
  EXPECT_THROW(validate(p, "b"), InputError);
  p.margin = 0.01;
  EXPECT_NO_THROW(validate(p, "b"));
  p.X_WS.translation().y() = nan;
  EXPECT_THROW(validate(p, "b"), InputError);
}

TEST(PolytopeSupport, HillClimbFindsTheScanMaximum) {
  std::mt19937 rng(22);
  std::normal_distribution<double> g;
  for (int n : {16, 128, 2048}) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, n, {0.05, 0.08, 0.25});
    int hint = -1;
    for (int k = 0; k < 500; ++k) {
      const Vector3d d(g(rng), g(rng), g(rng));
      const int climbed = hull.climb_support_index(d, hint);
      const int scanned = hull.support_index(d);
      EXPECT_NEAR(hull.vertices()[climbed].dot(d), hull.vertices()[scanned].dot(d), 1e-15) << "seed 22 n " << n;
      hint = k % 3 == 0 ? -1 : climbed;  // mix cold and warm starts
    }
  }
}

// The warm-start climb (from the hint alone, no table) must reach the scan's maximum from any start:
// nearby directions, far ones (a pose that jumped), invalid hints, and through PolytopeSupport and
// an inflated polytope.
TEST(PolytopeSupport, NearClimbFromAnyStartFindsTheScanMaximum) {
  const unsigned seed = 24;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  for (int n : {10, 128, 2048}) {
    const ConvexPolytope hull = test::ellipsoid_polytope(rng, n, {0.05, 0.08, 0.25});
    const auto map = inflate(support_map(hull), 0.01);
    int hint = -1;
    Vector3d d(g(rng), g(rng), g(rng));
    for (int k = 0; k < 600; ++k) {
      // Small turns mostly, a jump to a random direction now and then, an invalid hint sometimes.
      d = k % 7 == 0 ? Vector3d(g(rng), g(rng), g(rng)) : Vector3d(d + 0.02 * Vector3d(g(rng), g(rng), g(rng)));
      if (k % 11 == 0) hint = k % 2 == 0 ? -1 : hull.vertex_count();
      const double best = hull.vertices()[hull.support_index(d)].dot(d);
      const int start = hint;
      EXPECT_NEAR(hull.vertices()[hull.climb_support_index_near(d, start)].dot(d), best, 1e-15)
          << "seed " << seed << " n " << n << " k " << k;
      EXPECT_NEAR(near_support(map, d, hint).dot(d), best, 1e-15) << "seed " << seed << " n " << n << " k " << k;
      ASSERT_TRUE(hint >= 0 && hint < hull.vertex_count()) << "seed " << seed << " n " << n << " k " << k;
    }
  }
}

// The direction table grows with the vertex count (1 x 1 up to 16 x 16 cells per cube face) and
// is filled by climbing from cell to cell: on every table size its start vertex and the climb from
// it must reach the scan's maximum, also for a flat polygon given by ring adjacency.
TEST(PolytopeSupport, DirectionTableStartsLeadToTheScanMaximum) {
  const unsigned seed = 23;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<ConvexPolytope> hulls;
  for (int n : {5, 9, 40, 300, 1000, 3000}) hulls.push_back(test::ellipsoid_polytope(rng, n, {0.3, 0.1, 0.02}));
  std::vector<Eigen::Vector3d> ring;
  std::vector<std::vector<int>> ring_neighbours;
  for (int k = 0; k < 60; ++k) {
    ring.emplace_back(std::cos(0.1 * M_PI * k / 3.0), 0.5 * std::sin(0.1 * M_PI * k / 3.0), 0.0);
    ring_neighbours.push_back({(k + 59) % 60, (k + 1) % 60});
  }
  hulls.push_back(ConvexPolytope::from_adjacency(ring, ring_neighbours));
  for (std::size_t h = 0; h < hulls.size(); ++h) {
    const ConvexPolytope& hull = hulls[h];
    for (int k = 0; k < 400; ++k) {
      const Vector3d d(g(rng), g(rng), g(rng));
      const int start = hull.start_vertex(d);
      ASSERT_GE(start, 0) << "seed " << seed << " hull " << h;
      ASSERT_LT(start, hull.vertex_count()) << "seed " << seed << " hull " << h;
      const double best = hull.vertices()[hull.support_index(d)].dot(d);
      EXPECT_NEAR(hull.vertices()[hull.climb_support_index(d, -1)].dot(d), best, 1e-15)
          << "seed " << seed << " hull " << h << " k " << k;
    }
    // Zero and non-finite directions still give a valid start.
    for (const Vector3d& d : {Vector3d::Zero().eval(), Vector3d::Constant(std::nan("")).eval()}) {
      const int start = hull.start_vertex(d);
      EXPECT_TRUE(start >= 0 && start < hull.vertex_count()) << "hull " << h;
    }
  }
}

}  // namespace
}  // namespace veer::geometry
