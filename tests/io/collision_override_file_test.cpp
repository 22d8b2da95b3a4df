// YAML overrides of link shapes and padding.
#include "veer/io/collision_override_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/robot/baxter.hpp"

namespace veer::io {
using robot::baxter_arm;
using robot::BaxterArm;
using robot::ShapeSource;
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

TEST(CollisionOverride, ExampleFileSetsPaddingAndReplacesTheHand) {
  const auto robot = baxter_arm(BaxterArm::kLeft);
  const auto model = apply_collision_override(robot.chain, robot.collision,
                                              veer::test::source_file("data/robots/baxter_override.yaml"));
  const int wrist = robot.chain.link_index("left_wrist");
  const int hand = robot.chain.link_index("left_hand");
  ASSERT_EQ(model.shapes.size(), robot.collision.shapes.size() + 1);
  for (const auto& s : model.shapes) {
    EXPECT_DOUBLE_EQ(s.padding, s.link == wrist ? 0.03 : 0.02) << s.link;
  }
  EXPECT_EQ(model.count_on_link(hand), 2);
  const auto& capsule = model.shapes[model.shapes.size() - 2];
  ASSERT_TRUE(std::holds_alternative<geometry::Capsule>(capsule.shape));
  EXPECT_EQ(capsule.source, ShapeSource::kOverride);
  EXPECT_DOUBLE_EQ(std::get<geometry::Capsule>(capsule.shape).radius, 0.05);
  EXPECT_NEAR(std::get<geometry::Capsule>(capsule.shape).length, 0.18, 1e-15);
  EXPECT_NEAR((capsule.X_LS * Eigen::Vector3d(0, 0, 0.09) - Eigen::Vector3d(0, 0, 0.14)).norm(), 0.0, 1e-15);
  const auto& box = model.shapes.back();
  ASSERT_TRUE(std::holds_alternative<geometry::Box>(box.shape));
  EXPECT_NEAR((std::get<geometry::Box>(box.shape).half_extents - Eigen::Vector3d(0.015, 0.05, 0.02)).norm(), 0, 1e-15);
  EXPECT_NEAR(box.X_LS.translation().z(), 0.06, 1e-15);
}

TEST(CollisionOverride, ReplacesShapesInPlaceKeepingLinkOrder) {
  const auto robot = baxter_arm(BaxterArm::kRight);
  const auto model = apply_collision_override_text(robot.chain, robot.collision, R"(
links:
  right_upper_elbow:
    padding: 0.01
    shapes:
      - {type: sphere, radius: 0.1, xyz: [0, 0, 0.1]}
      - {type: cylinder, radius: 0.05, length: 0.2, rpy: [1.5707963267948966, 0, 0]}
  right_lower_forearm:
    shapes: []
)",
                                                   "inline");
  const int elbow = robot.chain.link_index("right_upper_elbow");
  EXPECT_EQ(model.count_on_link(elbow), 2);
  EXPECT_EQ(model.count_on_link(robot.chain.link_index("right_lower_forearm")), 0);
  for (std::size_t i = 1; i < model.shapes.size(); ++i) EXPECT_LE(model.shapes[i - 1].link, model.shapes[i].link);
  for (const auto& s : model.shapes) {
    if (s.link == elbow) {
      EXPECT_DOUBLE_EQ(s.padding, 0.01);
    }
  }
  const auto& cylinder = model.shapes[4];
  EXPECT_EQ(cylinder.link, elbow);
  EXPECT_NEAR((cylinder.X_LS.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 0.0, 1e-12);
}

std::string error_of(const std::string& yaml) {
  const auto robot = baxter_arm(BaxterArm::kLeft);
  try {
    (void)apply_collision_override_text(robot.chain, robot.collision, yaml, "o.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CollisionOverride, BadFilesGiveErrorsNamingTheField) {
  EXPECT_THAT(error_of("links: {left_elbow: {padding: 0.1}}"),
              AllOf(HasSubstr("o.yaml: links.left_elbow"), HasSubstr("no link 'left_elbow'")));
  EXPECT_THAT(error_of("links: {torso: {padding: 0.1}}"), HasSubstr("links.torso: link is fixed to the base"));
  EXPECT_THAT(error_of("paddin: 0.1"), HasSubstr("o.yaml: paddin: unknown field"));
  EXPECT_THAT(error_of("padding: -0.1"), HasSubstr("padding: must be >= 0"));
  EXPECT_THAT(error_of("padding: .nan"), HasSubstr("padding: must be finite"));
  EXPECT_THAT(error_of("padding: lots"), HasSubstr("padding: must be a number"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: sphere, radius: -1}]}}"),
              HasSubstr("links.left_hand.shapes[0].radius: must be positive"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: cone, radius: 1}]}}"),
              HasSubstr("links.left_hand.shapes[0].type: unknown shape type 'cone'"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: box, size: [1, 2]}]}}"),
              HasSubstr("links.left_hand.shapes[0].size: 2 values, need 3"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: cylinder, radius: 0.1}]}}"),
              HasSubstr("links.left_hand.shapes[0].length: missing for a cylinder"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: sphere, radius: 0.1, size: [1, 1, 1]}]}}"),
              HasSubstr("links.left_hand.shapes[0].size: does not apply to a sphere"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: cylinder, radius: 0.1, from: [0, 0, 0], to: [0, 0, 0]}]}}"),
              HasSubstr("'from' and 'to' coincide"));
  EXPECT_THAT(error_of("links: {left_hand: {shapes: [{type: sphere, radius: 0.1, colour: red}]}}"),
              HasSubstr("links.left_hand.shapes[0].colour: unknown field"));
  EXPECT_THAT(error_of("links: [1, 2"), HasSubstr("o.yaml: not valid YAML"));
  EXPECT_EQ(error_of(""), "no error");
}

TEST(CollisionOverride, MissingFileIsAnError) {
  const auto robot = baxter_arm(BaxterArm::kLeft);
  EXPECT_THROW((void)apply_collision_override(robot.chain, robot.collision, "/nonexistent/override.yaml"), InputError);
}

}  // namespace
}  // namespace veer::io
