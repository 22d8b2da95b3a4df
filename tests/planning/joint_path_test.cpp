// JointPath against closed forms (3-4-5 triangles) and brute force (dense sampling for the
// closest point, re-evaluation for splicing).
#include "veer/planning/joint_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>

#include "veer/error.hpp"

namespace veer::planning {
namespace {

constexpr unsigned kSeed = 11;

Eigen::VectorXd v2(double a, double b) { return Eigen::Vector2d(a, b); }

// (0,0) -> (3,4) -> (3,4) -> (6,8): lengths 5, 0, 5.
JointPath zigzag() { return JointPath({v2(0, 0), v2(3, 4), v2(3, 4), v2(6, 0)}); }

JointPath random_path(std::mt19937& rng, int dimension, int waypoints) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Eigen::VectorXd> w;
  for (int i = 0; i < waypoints; ++i) {
    Eigen::VectorXd q(dimension);
    for (int j = 0; j < dimension; ++j) q(j) = u(rng);
    w.push_back(q);
  }
  return JointPath(w);
}

TEST(JointPath, EveryConstructedPathHasItsOwnIdAndACopyKeepsIt) {
  const JointPath a({v2(0, 0), v2(1, 0)});
  const JointPath b({v2(0, 0), v2(1, 0)});  // the same waypoints, another path
  const JointPath copy = a;
  EXPECT_NE(a.id(), b.id());
  EXPECT_EQ(copy.id(), a.id());
  EXPECT_NE(a.sub_path(a.position_at(0.5)).id(), a.id());
}

TEST(JointPath, RejectsEmptyMismatchedAndNonFiniteWaypoints) {
  EXPECT_THROW(JointPath({}), InputError);
  EXPECT_THROW(JointPath({Eigen::VectorXd()}), InputError);
  EXPECT_THROW(JointPath({v2(0, 0), Eigen::Vector3d(0, 0, 0)}), InputError);
  EXPECT_THROW(JointPath({v2(0, 0), v2(std::nan(""), 0)}), InputError);
  EXPECT_THROW(JointPath({v2(0, std::numeric_limits<double>::infinity())}), InputError);
  const JointPath p = zigzag();
  EXPECT_THROW((void)p.at(std::nan("")), InputError);
  EXPECT_THROW((void)p.at(PathPosition{3, 0.5}), InputError);
  EXPECT_THROW((void)p.at(PathPosition{0, 1.5}), InputError);
  EXPECT_THROW((void)p.waypoint(4), InputError);
  EXPECT_THROW((void)p.closest_position(Eigen::Vector3d::Zero()), InputError);
}

TEST(JointPath, ArcLengthMatchesClosedForm) {
  const JointPath p = zigzag();
  EXPECT_EQ(p.dimension(), 2);
  EXPECT_EQ(p.segment_count(), 3);
  EXPECT_DOUBLE_EQ(p.length(), 10.0);
  EXPECT_DOUBLE_EQ(p.segment_length(1), 0.0);
  EXPECT_TRUE(p.at(2.5).isApprox(v2(1.5, 2.0)));
  EXPECT_TRUE(p.at(7.5).isApprox(v2(4.5, 2.0)));
  // Waypoints come back bit for bit; s is clamped.
  EXPECT_EQ(p.at(5.0), v2(3, 4));
  EXPECT_EQ(p.at(-1.0), v2(0, 0));
  EXPECT_EQ(p.at(11.0), v2(6, 0));
  // A waypoint between segments maps to the later non-zero segment's start.
  const PathPosition mid = p.position_at(5.0);
  EXPECT_EQ(mid.segment, 2);
  EXPECT_EQ(mid.t, 0.0);
  const PathPosition end = p.position_at(10.0);
  EXPECT_EQ(end.segment, 2);
  EXPECT_EQ(end.t, 1.0);
  EXPECT_DOUBLE_EQ(p.arc_length(PathPosition{2, 0.25}), 6.25);
}

TEST(JointPath, PositionAndArcLengthAreInverse) {
  std::mt19937 rng(kSeed);
  const JointPath p = random_path(rng, 7, 12);
  std::uniform_real_distribution<double> u(0.0, p.length());
  for (int i = 0; i < 500; ++i) {
    const double s = u(rng);
    const PathPosition pos = p.position_at(s);
    ASSERT_NEAR(p.arc_length(pos), s, 1e-12 * p.length()) << "seed " << kSeed;
    ASSERT_TRUE(p.at(pos).isApprox(p.at(s))) << "seed " << kSeed;
  }
}

TEST(JointPath, ClosestPositionMatchesDenseSampling) {
  std::mt19937 rng(kSeed);
  const JointPath p = random_path(rng, 3, 6);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double d = (p.at(p.closest_position(q)) - q).norm();
    double brute = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k) brute = std::min(brute, (p.at(p.length() * k / 20000.0) - q).norm());
    ASSERT_LE(d, brute + 1e-12) << "seed " << kSeed;
    ASSERT_GE(d, brute - 1e-3) << "seed " << kSeed;
  }
}

TEST(JointPath, StatusQueriesAnswerLikeTheThrowingOnesAndReportBadInputAsNone) {
  std::mt19937 rng(kSeed);
  const JointPath p = random_path(rng, 3, 6);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const std::optional<PathPosition> found = p.find_closest_position(q);
    ASSERT_TRUE(found.has_value());
    const PathPosition thrown = p.closest_position(q);
    EXPECT_EQ(found->segment, thrown.segment);
    EXPECT_EQ(found->t, thrown.t);
    const double s = u(rng) + 2.5;
    const std::optional<PathPosition> at_s = p.find_position_at(s);
    ASSERT_TRUE(at_s.has_value());
    EXPECT_EQ(at_s->segment, p.position_at(s).segment);
    EXPECT_EQ(at_s->t, p.position_at(s).t);
    EXPECT_TRUE(p.contains(*at_s));
  }
  EXPECT_FALSE(p.find_position_at(std::nan("")).has_value());
  EXPECT_FALSE(p.find_closest_position(Eigen::Vector2d(0.0, 0.0)).has_value());
  EXPECT_FALSE(p.find_closest_position(Eigen::Vector3d(0.0, std::nan(""), 0.0)).has_value());
  EXPECT_FALSE(p.contains(PathPosition{-1, 0.0}));
  EXPECT_FALSE(p.contains(PathPosition{p.segment_count(), 0.0}));
  EXPECT_FALSE(p.contains(PathPosition{0, 1.5}));
  EXPECT_FALSE(p.contains(PathPosition{0, std::nan("")}));
  EXPECT_TRUE(p.contains(PathPosition{p.segment_count() - 1, 1.0}));
  const JointPath single({Eigen::Vector3d(1.0, 2.0, 3.0)});
  EXPECT_TRUE(single.contains(PathPosition{0, 0.0}));
  EXPECT_FALSE(single.contains(PathPosition{1, 0.0}));
}

TEST(JointPath, SubPathStartsAtPositionAndKeepsTheRest) {
  const JointPath p = zigzag();
  const JointPath a = p.sub_path(PathPosition{0, 0.5});
  EXPECT_EQ(a.front(), v2(1.5, 2.0));
  EXPECT_EQ(a.back(), p.back());
  EXPECT_DOUBLE_EQ(a.length(), 7.5);
  const JointPath b = p.sub_path(PathPosition{0, 1.0});
  EXPECT_EQ(b.waypoint_count(), 3);  // (3,4) once, the zero-length segment, (6,0)
  EXPECT_EQ(b.front(), v2(3, 4));
  const JointPath c = p.sub_path(p.position_at(p.length()));
  EXPECT_EQ(c.waypoint_count(), 1);
  EXPECT_EQ(c.front(), p.back());
}

TEST(JointPath, SpliceReplacesTheMiddleAndRejoinsExactly) {
  const JointPath p({v2(0, 0), v2(4, 0), v2(8, 0), v2(8, 4)});
  const PathPosition from{0, 0.5};  // (2, 0)
  const PathPosition to{1, 0.5};    // (6, 0)
  const JointPath detour({v2(2, 1e-12), v2(3, 2), v2(5, 2), v2(6, 0)});
  const JointPath out = p.splice(from, to, detour);
  ASSERT_EQ(out.waypoint_count(), 7);
  EXPECT_EQ(out.waypoint(0), v2(0, 0));
  EXPECT_EQ(out.waypoint(1), v2(2, 0));  // exact junction, not the detour's 1e-12 offset
  EXPECT_EQ(out.waypoint(2), v2(3, 2));
  EXPECT_EQ(out.waypoint(4), v2(6, 0));
  EXPECT_EQ(out.waypoint(5), v2(8, 0));
  EXPECT_EQ(out.back(), p.back());
  // The part after `to` is the original path: same configurations at the same remaining length.
  const double tail = p.length() - p.arc_length(to);
  for (int k = 0; k <= 10; ++k) {
    const double r = tail * k / 10.0;
    EXPECT_TRUE(out.at(out.length() - r).isApprox(p.at(p.length() - r), 1e-12));
  }
  // Positions on waypoints (t = 0 and t = 1) splice without duplicates.
  const JointPath w = p.splice(PathPosition{1, 0.0}, PathPosition{1, 1.0}, JointPath({v2(4, 0), v2(6, 1), v2(8, 0)}));
  ASSERT_EQ(w.waypoint_count(), 5);
  EXPECT_EQ(w.waypoint(1), v2(4, 0));
  EXPECT_EQ(w.waypoint(3), v2(8, 0));
  EXPECT_EQ(w.waypoint(4), v2(8, 4));
}

TEST(JointPath, SpliceRejectsGapsOrderAndDimension) {
  const JointPath p({v2(0, 0), v2(4, 0), v2(8, 0)});
  EXPECT_THROW((void)p.splice({0, 0.5}, {1, 0.5}, JointPath({v2(2, 0.1), v2(6, 0)})), InputError);
  EXPECT_THROW((void)p.splice({0, 0.5}, {1, 0.5}, JointPath({v2(2, 0), v2(6.1, 0)})), InputError);
  EXPECT_THROW((void)p.splice({1, 0.5}, {0, 0.5}, JointPath({v2(6, 0), v2(2, 0)})), InputError);
  EXPECT_THROW((void)p.splice({0, 0.5}, {1, 0.5}, JointPath({Eigen::Vector3d::Zero()})), InputError);
}

}  // namespace
}  // namespace veer::planning
