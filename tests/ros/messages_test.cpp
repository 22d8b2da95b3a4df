// The checks of veer_node's message readers (ros/src/messages.hpp) on hand-built messages: every value read back
// against the bytes written, and each malformed message named by its problem.
#include "messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "veer/io/builtin_robot.hpp"

namespace veer::rosnode {
namespace {

template <typename T>
plain::Image image_of(const std::vector<T>& values, int width, int height, const char* encoding) {
  plain::Image im;
  im.width = static_cast<std::uint32_t>(width);
  im.height = static_cast<std::uint32_t>(height);
  im.encoding = encoding;
  im.step = static_cast<std::uint32_t>(width * sizeof(T));
  im.data.resize(values.size() * sizeof(T));
  std::memcpy(im.data.data(), values.data(), im.data.size());
  return im;
}

TEST(RosMessages, DepthImageIn16UC1IsCopiedAsMillimetres) {
  const std::vector<std::uint16_t> mm = {0, 500, 1234, 4500, 65535, 7};
  perception::DepthImage out;
  ASSERT_EQ(read_depth_image(image_of(mm, 3, 2, "16UC1"), out), "");
  EXPECT_EQ(out.width, 3);
  EXPECT_EQ(out.height, 2);
  EXPECT_EQ(out.pixels, mm);
}

TEST(RosMessages, DepthImageIn32FC1IsRoundedToMillimetresWithInvalidPixelsZero) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const std::vector<float> m = {1.2344f, 0.0f, nan, inf, -1.0f, 2.0006f};
  perception::DepthImage out;
  ASSERT_EQ(read_depth_image(image_of(m, 6, 1, "32FC1"), out), "");
  EXPECT_EQ(out.pixels, (std::vector<std::uint16_t>{1234, 0, 0, 0, 0, 2001}));
}

TEST(RosMessages, DepthImageProblemsAreNamed) {
  perception::DepthImage out;
  EXPECT_NE(read_depth_image(image_of(std::vector<std::uint8_t>(12), 4, 1, "rgb8"), out).find("encoding 'rgb8'"),
            std::string::npos);
  plain::Image short_data = image_of(std::vector<std::uint16_t>(6), 3, 2, "16UC1");
  short_data.data.pop_back();
  EXPECT_NE(read_depth_image(short_data, out).find("data holds 11 instead of 12 bytes"), std::string::npos);
  plain::Image narrow = image_of(std::vector<std::uint16_t>(6), 3, 2, "16UC1");
  narrow.step = 4;
  EXPECT_NE(read_depth_image(narrow, out).find("step 4"), std::string::npos);
}

TEST(RosMessages, JointStateIsMatchedByNameInAnyOrderAndExtraJointsAreIgnored) {
  const auto robot = io::builtin_robot("baxter_left");
  ASSERT_TRUE(robot);
  const std::vector<std::string> names = robot->chain.dof_names();
  plain::JointState js;
  js.name = {"head_pan"};
  js.position = {9.0};
  js.velocity = {9.0};
  for (int i = static_cast<int>(names.size()) - 1; i >= 0; --i) {  // reversed
    js.name.push_back(names[static_cast<std::size_t>(i)]);
    js.position.push_back(0.1 * i);
    js.velocity.push_back(-0.01 * i);
  }
  Eigen::VectorXd q, qdot;
  ASSERT_EQ(read_joint_state(js, robot->chain, q, qdot), "");
  for (int i = 0; i < robot->chain.dof(); ++i) {
    EXPECT_DOUBLE_EQ(q[i], 0.1 * i);
    EXPECT_DOUBLE_EQ(qdot[i], -0.01 * i);
  }
  js.position[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(read_joint_state(js, robot->chain, q, qdot).find("is not finite"), std::string::npos);
  js.position[3] = 0.0;
  js.name[1] = "left_s9";  // the last chain joint renamed: missing, and the unknown name listed
  const std::string problem = read_joint_state(js, robot->chain, q, qdot);
  EXPECT_NE(problem.find("no position for chain joint '" + names.back() + "'"), std::string::npos) << problem;
  EXPECT_NE(problem.find("'left_s9'"), std::string::npos) << problem;
  js.velocity.pop_back();
  EXPECT_NE(read_joint_state(js, robot->chain, q, qdot).find("velocity has"), std::string::npos);
}

TEST(RosMessages, PointCloudReadsFloatAndDoubleFieldsAtTheirOffsets) {
  plain::PointCloud2 pc;
  pc.width = 2;
  pc.height = 1;
  pc.fields = {{"z", 16, 8, 1}, {"x", 0, 7, 1}, {"y", 4, 7, 1}};
  pc.point_step = 24;
  pc.row_step = 48;
  pc.data.resize(48);
  const auto put = [&](int point, float x, float y, double z) {
    std::memcpy(pc.data.data() + point * 24, &x, 4);
    std::memcpy(pc.data.data() + point * 24 + 4, &y, 4);
    std::memcpy(pc.data.data() + point * 24 + 16, &z, 8);
  };
  put(0, 1.0f, 2.0f, 3.0);
  put(1, -1.5f, 0.25f, 4.5);
  perception::PointCloud out;
  ASSERT_EQ(read_point_cloud(pc, out), "");
  ASSERT_EQ(out.points.size(), 2u);
  EXPECT_EQ(out.points[0], Eigen::Vector3f(1.0f, 2.0f, 3.0f));
  EXPECT_EQ(out.points[1], Eigen::Vector3f(-1.5f, 0.25f, 4.5f));
  EXPECT_FALSE(out.organised());
  pc.fields.pop_back();
  EXPECT_NE(read_point_cloud(pc, out).find("no field 'y'"), std::string::npos);
}

TEST(RosMessages, TransformNeedsAUnitQuaternion) {
  plain::Transform t;
  t.translation[0] = 1.0;
  t.rotation[0] = std::sqrt(0.5);  // 90 degrees about x
  t.rotation[3] = std::sqrt(0.5);
  Eigen::Isometry3d X;
  ASSERT_EQ(read_transform(t, X), "");
  EXPECT_TRUE((X * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d(1.0, 0.0, 1.0), 1e-12));
  t.rotation[3] = 1.0;
  EXPECT_NE(read_transform(t, X).find("norm"), std::string::npos);
}

}  // namespace
}  // namespace veer::rosnode
