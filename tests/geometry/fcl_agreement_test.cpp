// veer against FCL 0.7 (test-only dependency) on the benchmark's forearm scene (tests/support): where the two
// disagree, veer's certified interval (witness gap above, separating plane below; checked without
// GJK) shows which side is right.
#include <gtest/gtest.h>

#include <fcl/fcl.h>

#include <random>

#include "support/fcl_convex.hpp"
#include "support/forearm_scene.hpp"

namespace veer::geometry {
namespace {

struct FclScene {
  explicit FclScene(int n) : hull(test::forearm_hull(n, 1000 + n)), convex(test::to_fcl_convex(hull)) {}
  double fcl_distance(const Eigen::Isometry3d& X_WC, fcl::GJKSolverType solver, double tolerance) const {
    fcl::DistanceRequestd request(true, false, 0.0, 0.0, tolerance, solver);
    fcl::DistanceResultd result;
    fcl::distance(&arm, X_WC, convex.get(), Eigen::Isometry3d::Identity(), request, result);
    return result.min_distance;
  }
  DistanceResult veer_distance(const Eigen::Isometry3d& X_WC) const {
    DistanceCache cache;
    return distance(support_map(test::kArm), X_WC, support_map(hull), Eigen::Isometry3d::Identity(), {}, cache);
  }
  ConvexPolytope hull;
  std::shared_ptr<fcl::Convexd> convex;
  fcl::Cylinderd arm{test::kArm.radius, test::kArm.length};
};

TEST(FclAgreement, SeparatedPosesAgreeWhenFclConvergesTightly) {
  for (int n : {32, 512}) {
    const FclScene s(n);
    const auto poses = test::poses(s.hull, test::Case::kSeparated, 100, 7);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const DistanceResult r = s.veer_distance(poses[k]);
      ASSERT_EQ(r.status, DistanceStatus::kSeparated);
      const test::Certificate cert = test::certify(s.hull, poses[k], r);
      EXPECT_LE(cert.upper - cert.lower, 1e-8) << "seed 7 n " << n << " pose " << k;
      EXPECT_NEAR(s.fcl_distance(poses[k], fcl::GST_INDEP, 1e-9), r.distance, 1e-7) << "seed 7 n " << n << " " << k;
      EXPECT_NEAR(s.fcl_distance(poses[k], fcl::GST_LIBCCD, 1e-9), r.distance, 1e-6) << "seed 7 n " << n << " " << k;
    }
  }
}

TEST(FclAgreement, EveryDisagreementWithFclDefaultsIsFclsError) {
  // FCL's default distance_tolerance (1e-6) is a stopping threshold, not an error bound: its answers
  // can be off by tens of micrometres. Each disagreement beyond 1e-6 m must fall outside veer's
  // certified interval, i.e. be provably FCL's error.
  const FclScene s(128);
  const auto poses = test::poses(s.hull, test::Case::kSeparated, 200, 8);
  int disagreements = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const DistanceResult r = s.veer_distance(poses[k]);
    const test::Certificate cert = test::certify(s.hull, poses[k], r);
    for (auto solver : {fcl::GST_LIBCCD, fcl::GST_INDEP}) {
      const double d = s.fcl_distance(poses[k], solver, 1e-6);
      if (std::abs(d - r.distance) <= 1e-6) continue;
      ++disagreements;
      EXPECT_TRUE(d < cert.lower || d > cert.upper)
          << "seed 8 pose " << k << " fcl " << d << " veer [" << cert.lower << ", " << cert.upper << "]";
    }
  }
  EXPECT_GT(disagreements, 0);  // the comparison does see FCL's imprecision on this scene
}

TEST(FclAgreement, CylinderHullPenetrationDepthSeparatesExactly) {
  const FclScene s(128);
  const auto poses = test::poses(s.hull, test::Case::kPenetrating, 50, 9);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const DistanceResult r = s.veer_distance(poses[k]);
    ASSERT_EQ(r.status, DistanceStatus::kPenetrating) << "seed 9 pose " << k;
    EXPECT_LE(r.upper_bound - r.lower_bound, 1e-9);
    // Moving the hull (B) by the depth along the normal, i.e. the arm by the opposite, separates...
    const double depth = -r.distance;
    Eigen::Isometry3d moved = poses[k];
    moved.translation() -= depth * r.normal_W;
    EXPECT_NEAR(s.veer_distance(moved).distance, 0.0, 1e-8) << "seed 9 pose " << k;
    // ...and any other direction of that length leaves them still overlapping (sampled check).
    for (int axis = 0; axis < 3; ++axis) {
      for (double sign : {-1.0, 1.0}) {
        Eigen::Isometry3d other = poses[k];
        other.translation() += sign * depth * Eigen::Vector3d::Unit(axis);
        EXPECT_LE(s.veer_distance(other).distance, 1e-8) << "seed 9 pose " << k;
      }
    }
  }
}

TEST(ForearmScene, NearTouchingAnswersAreCertifiedInEitherOrder) {
  // Near contact GJK's cylinder step does most of the work (the closest points lie on the rim or the
  // lateral surface): its answers must stay within the independent certificate, with the cylinder
  // as either shape of the query.
  for (int n : {128, 2048}) {
    const FclScene s(n);
    const auto poses = test::poses(s.hull, test::Case::kNearTouching, 60, 10);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const DistanceResult r = s.veer_distance(poses[k]);
      ASSERT_TRUE(r.status == DistanceStatus::kSeparated || r.status == DistanceStatus::kTouching)
          << "seed 10 n " << n << " pose " << k;
      const test::Certificate cert = test::certify(s.hull, poses[k], r);
      EXPECT_LE(cert.upper - cert.lower, 1e-8) << "seed 10 n " << n << " pose " << k;
      EXPECT_GE(r.distance, cert.lower - 1e-12) << "seed 10 n " << n << " pose " << k;
      DistanceCache cache;
      const DistanceResult swapped =
          distance(support_map(s.hull), Eigen::Isometry3d::Identity(), support_map(test::kArm), poses[k], {}, cache);
      EXPECT_NEAR(swapped.distance, r.distance, 2e-9) << "seed 10 n " << n << " pose " << k;
      // FCL agrees, or its answer is provably wrong (outside the certified interval).
      const double fcl = s.fcl_distance(poses[k], fcl::GST_INDEP, 1e-9);
      EXPECT_TRUE(std::abs(fcl - r.distance) <= 1e-7 || fcl < cert.lower || fcl > cert.upper)
          << "seed 10 n " << n << " pose " << k << " fcl " << fcl << " veer [" << cert.lower << ", " << cert.upper
          << "]";
    }
  }
}

TEST(ForearmScene, WarmSequenceGivesTheColdAnswer) {
  // The benchmark's warm-started loop (1 mm per query, cylinder as A): warm queries start with the
  // cylinder step on the cached simplex; they must give the cold answer and stay certified.
  const FclScene s(128);
  const auto sequence = test::warm_sequence(s.hull, 150, 11);
  ASSERT_GT(sequence.size(), 200u);
  DistanceCache warm;
  int one_step = 0;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    const DistanceResult w =
        distance(support_map(test::kArm), sequence[k], support_map(s.hull), Eigen::Isometry3d::Identity(), {}, warm);
    const DistanceResult c = s.veer_distance(sequence[k]);
    EXPECT_EQ(w.status, c.status) << "seed 11 step " << k;
    EXPECT_NEAR(w.distance, c.distance, 2e-9) << "seed 11 step " << k;
    // The certificate (closed-form cylinder support, every hull vertex; no GJK) holds the warm answer.
    const test::Certificate cert = test::certify(s.hull, sequence[k], w);
    EXPECT_LE(cert.upper - cert.lower, 1e-8) << "seed 11 step " << k;
    EXPECT_GE(w.distance, cert.lower - 1e-12) << "seed 11 step " << k;
    EXPECT_LE(w.distance, cert.upper + 1e-12) << "seed 11 step " << k;
    one_step += w.iterations == 1 ? 1 : 0;
  }
  // Most warm queries are proven by their first support call (detail::warm_rim_query).
  EXPECT_GE(one_step, static_cast<int>(0.8 * static_cast<double>(sequence.size()))) << "seed 11";
}

TEST(ForearmScene, WarmQueriesThroughContactGiveTheColdAnswer) {
  // A warm-started cylinder (A) drifting into the hull, through penetration and out again: the
  // one-step warm query must hand contact and overlap to the general query, and every separated
  // answer must stay certified.
  constexpr unsigned kDriftSeed = 12;
  const FclScene s(32);
  std::mt19937 rng(kDriftSeed);
  std::normal_distribution<double> jitter(0.0, 2e-4);
  Eigen::Isometry3d X = test::pose_at_distance(s.hull, rng, 0.01);
  const Eigen::Vector3d towards = -X.translation().normalized();
  DistanceCache warm;
  int separated = 0;
  int penetrating = 0;
  for (int k = 0; k < 240; ++k) {
    const double speed = k < 120 ? 2.5e-4 : -2.5e-4;  // 30 mm in, then back out
    X.translation() += speed * towards + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
    const DistanceResult w =
        distance(support_map(test::kArm), X, support_map(s.hull), Eigen::Isometry3d::Identity(), {}, warm);
    const DistanceResult c = s.veer_distance(X);
    EXPECT_EQ(w.status, c.status) << "seed " << kDriftSeed << " step " << k;
    EXPECT_NEAR(w.distance, c.distance, 2e-9) << "seed " << kDriftSeed << " step " << k;
    if (w.status == DistanceStatus::kSeparated) {
      ++separated;
      const test::Certificate cert = test::certify(s.hull, X, w);
      EXPECT_GE(w.distance, cert.lower - 1e-12) << "seed " << kDriftSeed << " step " << k;
      EXPECT_LE(w.distance, cert.upper + 1e-12) << "seed " << kDriftSeed << " step " << k;
    } else if (w.status == DistanceStatus::kPenetrating) {
      ++penetrating;
    }
  }
  EXPECT_GE(separated, 40) << "seed " << kDriftSeed;
  EXPECT_GE(penetrating, 40) << "seed " << kDriftSeed;
}

}  // namespace
}  // namespace veer::geometry
