#include "replay_recorder.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "support/test_data.hpp"
#include "veer/io/scenario_file.hpp"

namespace veer::sim {
namespace {

// The cube [-h, h]^3 moved by `offset` as an obstacle hull, every triangle wound outwards.
perception::Obstacle cube(double h, const Eigen::Vector3d& offset) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h);
  const std::array<std::array<int, 4>, 6> faces = {
      {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}}};
  std::vector<std::array<int, 3>> triangles;
  for (const auto& f : faces) {
    for (const std::array<int, 3> t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}}) {
      const Eigen::Vector3d n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
      triangles.push_back(n.dot(v[t[0]]) > 0.0 ? t : std::array<int, 3>{t[0], t[2], t[1]});
    }
  }
  for (auto& p : v) p += offset;
  const Eigen::AlignedBox3d box(offset - Eigen::Vector3d::Constant(h), offset + Eigen::Vector3d::Constant(h));
  return perception::Obstacle{geometry::ConvexPolytope(std::move(v), std::move(triangles)), offset, box};
}

geometry::PlacedShape ball_at(const Eigen::Vector3d& p, double radius) {
  return {geometry::Sphere{radius}, Eigen::Isometry3d(Eigen::Translation3d(p)), 0.0};
}

struct World {
  Scenario scenario{io::read_scenario_file(test::source_file("data/scenarios/crossing.yaml"))};
  std::vector<geometry::PlacedShape> arm;
  perception::ObstacleSet set;

  // One ball per link shape, spread along +x; the cube of half edge 0.5 at the origin, grown by 0.02.
  World() {
    for (std::size_t i = 0; i < scenario.robot.collision.shapes.size(); ++i) {
      arm.push_back(ball_at({1.0 + 0.5 * static_cast<double>(i), 0.0, 0.0}, 0.1));
    }
    set.hull_margin_m = 0.02;
    set.obstacles.push_back(cube(0.5, {0.0, 0.0, 50.0}));  // far above
    set.obstacles.push_back(cube(0.5, Eigen::Vector3d::Zero()));
  }
};

TEST(PerceivedClosest, IsTheNearestLinkShapeToTheGrownHulls) {
  const World w;
  const auto closest = perceived_closest(w.scenario.robot.collision, w.arm, w.set);
  ASSERT_TRUE(closest.has_value());
  // Ball 0 at x = 1 with radius 0.1 against the face x = 0.5 grown by 0.02: a gap of 1 - 0.1 - 0.52.
  EXPECT_NEAR(closest->distance, 0.38, 1e-9);
  EXPECT_EQ(closest->shape, 0);
  EXPECT_EQ(closest->link, w.scenario.robot.collision.shapes[0].link);
  EXPECT_EQ(closest->obstacle, 1);
  EXPECT_NEAR(closest->p_arm_W.x(), 0.9, 1e-9);
  EXPECT_NEAR(closest->p_obstacle_W.x(), 0.52, 1e-9);

  perception::ObstacleSet empty;
  EXPECT_FALSE(perceived_closest(w.scenario.robot.collision, w.arm, empty).has_value());
}

TEST(ReplayRecorder, KeepsTheTruthOfTheFrameAndThePolicysClosestPairWhenItHasOne) {
  const World w;
  ReplayRecorder replay(w.scenario.robot.collision);
  CapturedFrame frame;
  frame.t_s = 0.4;
  frame.arm_W = w.arm;
  frame.obstacles_W = {ball_at({0.0, 0.0, 2.0}, 0.2)};
  frame.clearance_true = 0.7;
  Decision follow;
  replay.record(frame, w.set, follow, 0.002);
  Decision stop;
  stop.action = Action::kStop;
  stop.closest = ClosestPair{};
  stop.closest->distance = 0.05;
  replay.record(frame, w.set, stop, 0.003);
  const std::vector<ReplayFrame> frames = replay.take();
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].t_s, 0.4);
  EXPECT_EQ(frames[0].links.size(), w.arm.size());
  EXPECT_EQ(frames[0].obstacles.size(), 1u);
  EXPECT_EQ(frames[0].hulls.size(), 2u);
  EXPECT_EQ(frames[0].clearance_true, 0.7);
  EXPECT_EQ(frames[0].decision, Action::kFollow);
  EXPECT_DOUBLE_EQ(frames[0].cycle_ms, 2.0);
  ASSERT_TRUE(frames[0].closest.has_value());  // measured for display
  EXPECT_NEAR(frames[0].closest->distance, 0.38, 1e-9);
  EXPECT_EQ(frames[1].decision, Action::kStop);
  ASSERT_TRUE(frames[1].closest.has_value());  // the policy's own
  EXPECT_EQ(frames[1].closest->distance, 0.05);
  EXPECT_TRUE(replay.take().empty());
}

TEST(ReplayRecorder, NamesActionsAsTheReplayFormatDoes) {
  EXPECT_STREQ(action_name(Action::kFollow), "follow");
  EXPECT_STREQ(action_name(Action::kNewPath), "replan");
  EXPECT_STREQ(action_name(Action::kScaleSpeed), "slow");
  EXPECT_STREQ(action_name(Action::kStop), "stop");
}

}  // namespace
}  // namespace veer::sim
