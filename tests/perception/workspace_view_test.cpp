// The blind fraction of depth frames: against a brute-force ray-box reference, a box before the lens, a person in
// the cell (synthetic and real frames), and the pipeline's timestamp checks.
#include "veer/perception/workspace_view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "support/synthetic_scene.hpp"
#include "support/test_data.hpp"
#include "veer/error.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace veer::perception {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Eigen::AlignedBox3d kCellCrop(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));

// Depths [z_in, z_out] of the ray through pixel (u, v) inside `box`, by the slab method on the camera's geometry
// (depth = z in the camera frame, so the ray from the centre with direction R (a, b, 1) reaches depth z at z).
std::pair<double, double> slab(const CameraModel& c, const Eigen::Isometry3d& X_WC, const Eigen::AlignedBox3d& box,
                               int u, int v) {
  const Eigen::Vector3d o = X_WC.translation();
  const Eigen::Vector3d d = X_WC.linear() * c.back_project(u, v, 1.0);
  double z_in = c.min_depth;
  double z_out = c.max_depth;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < box.min()[k] || o[k] > box.max()[k]) return {kInf, -kInf};
      continue;
    }
    const double a = (box.min()[k] - o[k]) / d[k];
    const double b = (box.max()[k] - o[k]) / d[k];
    z_in = std::max(z_in, std::min(a, b));
    z_out = std::min(z_out, std::max(a, b));
  }
  return {z_in, z_out};
}

// The frame's blind pixels by brute force: every pixel against its slab interval, the pixels within `margin` of a
// decision (box edges, a return at the entry) counted apart.
struct Reference {
  long monitored{0};
  long unseen{0};
  long ambiguous{0};
};

Reference reference(const DepthImage& image, const CameraModel& c, const Eigen::Isometry3d& X_WC,
                    const Eigen::AlignedBox3d& box, const WorkspaceView& view) {
  constexpr double kMargin = 0.002;  // m: two depth units
  Reference r;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * c.width + u;
      const auto [z_in, z_out] = slab(c, X_WC, box, u, v);
      const double z = image.pixels[i] * image.metres_per_unit;
      if (std::abs(z_out - z_in) < kMargin || std::abs(z - z_in) < kMargin) {
        ++r.ambiguous;
        continue;
      }
      const bool monitored = z_in < z_out;
      EXPECT_EQ(view.entry_units()[i] != 0, monitored) << "pixel " << u << "," << v;
      if (!monitored) continue;
      EXPECT_NEAR(view.entry_units()[i] * image.metres_per_unit, z_in, kMargin) << "pixel " << u << "," << v;
      ++r.monitored;
      if (image.pixels[i] == 0 || z < c.min_depth || z > c.max_depth || z < z_in) ++r.unseen;
    }
  }
  return r;
}

TEST(WorkspaceView, BlindFractionMatchesBruteForceRayBoxIntersection) {
  const test::SyntheticScene scene = test::make_scene(test::Body::kUpperBody);
  const CameraModel camera = CameraModel::from_field_of_view(128, 106, 1.232, 1.047, 0.5, 4.5);
  const unsigned seed = 5;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> depth_mm(0, 5000);
  for (int pose = 0; pose < 3; ++pose) {
    const Eigen::Isometry3d X_WC =
        pose == 0 ? scene.X_WC : look_at({2.2 - 0.3 * pose, 0.4 * pose, 1.2 + 0.4 * pose}, {0.4, 0.1, 0.3});
    WorkspaceView view(kCellCrop);
    DepthImage image = test::render_depth(camera, X_WC, test::all_shapes(scene), seed, 0.05);
    view.build(image, camera, X_WC);
    ASSERT_TRUE(view.matches(image, camera, X_WC));
    for (int k = 0; k < 2; ++k) {
      if (k == 1) {  // returns anywhere, before, inside and behind the box, and missing
        for (auto& p : image.pixels) p = static_cast<std::uint16_t>(depth_mm(rng));
      }
      const Reference ref = reference(image, camera, X_WC, kCellCrop, view);
      const Blindness b = view.measure(image);
      EXPECT_LT(ref.ambiguous, camera.width * camera.height / 50) << "seed " << seed;
      EXPECT_GT(ref.monitored, camera.width * camera.height / 4) << "seed " << seed;
      EXPECT_GE(b.workspace_pixels, ref.monitored) << "seed " << seed << " pose " << pose;
      EXPECT_LE(b.workspace_pixels, ref.monitored + ref.ambiguous) << "seed " << seed << " pose " << pose;
      EXPECT_GE(b.unseen_pixels, ref.unseen) << "seed " << seed << " pose " << pose;
      EXPECT_LE(b.unseen_pixels, ref.unseen + ref.ambiguous) << "seed " << seed << " pose " << pose;
    }
  }
}

// A frame of the synthetic cell with `extra` shapes (camera frame, placed before the lens).
struct Cell {
  test::SyntheticScene scene = test::make_scene(test::Body::kUpperBody);
  CameraModel camera = CameraModel::kinect_v2();
  DepthImage empty = test::render_depth(camera, scene.X_WC, scene.static_shapes, 1);

  [[nodiscard]] DepthImage frame(const std::vector<geometry::PlacedShape>& before_lens_C, unsigned seed) const {
    std::vector<geometry::PlacedShape> shapes = test::all_shapes(scene);
    for (const auto& s : before_lens_C) shapes.push_back({s.shape, scene.X_WC * s.X_WS});
    return test::render_depth(camera, scene.X_WC, shapes, seed);
  }
};

geometry::PlacedShape before_lens(double width, double height, double depth_m) {
  Eigen::Isometry3d X_CS = Eigen::Isometry3d::Identity();
  X_CS.translation() = Eigen::Vector3d(0.0, 0.0, depth_m);
  return {geometry::Box{Eigen::Vector3d(0.5 * width, 0.5 * height, 0.01)}, X_CS};
}

TEST(ObstaclePipelineBlind, BoxBeforeTheLensIsBlindPersonInTheCellIsNot) {
  const Cell cell;
  PipelineParams params;
  params.crop_W = kCellCrop;
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(cell.empty, cell.camera, cell.scene.X_WC);
  ObstacleSet out;
  // A person (arms, torso, head) inside the cell, and the robot: seen, not blind.
  ASSERT_EQ(pipeline.process(cell.frame({}, 2), cell.camera, cell.scene.X_WC, cell.scene.robot, 0.0, out),
            FrameStatus::kOk);
  EXPECT_GT(out.counts.workspace_pixels, 100000);
  EXPECT_LT(out.blind_fraction, 0.05);
  std::printf("person in the cell: blind fraction %.3f of %ld pixels\n", out.blind_fraction,
              out.counts.workspace_pixels);
  // A hand (palm 9 x 18 cm) 0.3 m before the lens, inside the camera's minimum range: hidden, not blind.
  ASSERT_EQ(pipeline.process(cell.frame({before_lens(0.09, 0.18, 0.3)}, 3), cell.camera, cell.scene.X_WC,
                             cell.scene.robot, 1.0, out),
            FrameStatus::kOk);
  std::printf("hand at 0.3 m: blind fraction %.3f\n", out.blind_fraction);
  EXPECT_GT(out.blind_fraction, 0.05);
  // A box (34 x 28 cm) 0.3 m before the lens covers most of the view: blind, no obstacles.
  ASSERT_EQ(pipeline.process(cell.frame({before_lens(0.34, 0.28, 0.3)}, 4), cell.camera, cell.scene.X_WC,
                             cell.scene.robot, 2.0, out),
            FrameStatus::kBlind);
  std::printf("box at 0.3 m: blind fraction %.3f\n", out.blind_fraction);
  EXPECT_GT(out.blind_fraction, 0.5);
  EXPECT_TRUE(out.obstacles.empty());
  // The same box 1 m from the lens, between the camera and the workspace (in range, nearer than the entry).
  ASSERT_EQ(pipeline.process(cell.frame({before_lens(0.9, 0.8, 0.6)}, 5), cell.camera, cell.scene.X_WC,
                             cell.scene.robot, 3.0, out),
            FrameStatus::kBlind);
  std::printf("box 0.9 x 0.8 m at 0.6 m: blind fraction %.3f\n", out.blind_fraction);
  EXPECT_EQ(out.counts.unseen_pixels, static_cast<long>(std::lround(out.blind_fraction * out.counts.workspace_pixels)));
}

TEST(ObstaclePipelineBlind, WithoutTheEmptyCellEveryMissingReturnCounts) {
  const Cell cell;
  PipelineParams params;
  params.crop_W = kCellCrop;
  params.max_blind_fraction = 1.0;
  ObstaclePipeline learned(params);
  learned.learn_static(cell.empty, cell.camera, cell.scene.X_WC);
  ObstaclePipeline unlearned(params);
  const DepthImage image = cell.frame({}, 2);
  ObstacleSet a;
  ObstacleSet b;
  ASSERT_EQ(learned.process(image, cell.camera, cell.scene.X_WC, cell.scene.robot, 0.0, a), FrameStatus::kOk);
  ASSERT_EQ(unlearned.process(image, cell.camera, cell.scene.X_WC, cell.scene.robot, 0.0, b), FrameStatus::kOk);
  std::printf("person in the cell without the empty cell: blind fraction %.3f of %ld pixels\n", b.blind_fraction,
              b.counts.workspace_pixels);
  EXPECT_GT(b.counts.workspace_pixels, a.counts.workspace_pixels);
  EXPECT_GE(b.blind_fraction, a.blind_fraction);
}

// A Kinect (v1) cloud of 640 x 480 points as the depth image it came from: the sensor's nominal intrinsics, checked
// against the points themselves.
bool as_depth_image(const PointCloud& cloud, DepthImage& image, CameraModel& camera) {
  camera = CameraModel{640, 480, 525.0, 525.0, 319.5, 239.5, 0.5, 8.0};
  image = DepthImage{640, 480, std::vector<std::uint16_t>(640 * 480, 0), 0.001};
  long off = 0;
  long valid = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const Eigen::Vector3d p = cloud.points[static_cast<std::size_t>(v) * 640 + u].cast<double>();
      if (!p.allFinite() || p.z() <= 0.0) continue;
      ++valid;
      if ((camera.project(p) - Eigen::Vector2d(u, v)).norm() > 1.0) ++off;
      image.pixels[static_cast<std::size_t>(v) * 640 + u] = static_cast<std::uint16_t>(std::lround(1000.0 * p.z()));
    }
  }
  return valid > 0 && off < valid / 100;
}

TEST(ObstaclePipelineBlind, RealFramesOfPeople) {
  struct Case {
    const char* empty;  // nullptr: no empty-cell frame
    const char* frame;
  };
  for (const Case c : {Case{nullptr, "clouds/five_people.pcd"},
                       Case{"clouds/frame_20121214T142255.814212.pcd", "clouds/frame_20121214T142256.332395.pcd"}}) {
    const auto path = test::shared_data(c.frame);
    if (path.empty()) GTEST_SKIP();
    DepthImage image;
    CameraModel camera;
    ASSERT_TRUE(as_depth_image(io::read_pcd(path), image, camera)) << c.frame;
    PipelineParams params;
    params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 4.0));
    params.resolution_m = 0.05;
    ObstaclePipeline pipeline(params);
    if (c.empty != nullptr) {
      DepthImage empty;
      CameraModel same;
      ASSERT_TRUE(as_depth_image(io::read_pcd(test::shared_data(c.empty)), empty, same));
      pipeline.learn_static(empty, camera, Eigen::Isometry3d::Identity());
    }
    ObstacleSet out;
    const FrameStatus status = pipeline.process(image, camera, Eigen::Isometry3d::Identity(), {}, 0.0, out);
    std::printf("%s: blind fraction %.3f of %ld pixels (%s)\n", c.frame, out.blind_fraction,
                out.counts.workspace_pixels, frame_status_name(status));
    EXPECT_NE(status, FrameStatus::kBlind) << c.frame;
    EXPECT_GT(out.counts.workspace_pixels, 100000) << c.frame;
  }
}

TEST(ObstaclePipelineBlind, BackwardAndNonFiniteTimestampsAreRejected) {
  const Cell cell;
  PipelineParams params;
  params.crop_W = kCellCrop;
  ObstaclePipeline pipeline(params);
  pipeline.learn_static(cell.empty, cell.camera, cell.scene.X_WC);
  const DepthImage image = cell.frame({}, 2);
  const PointCloud cloud{{Eigen::Vector3f(0.5F, 0.2F, 0.3F)}, 1, 1};
  ObstacleSet out;
  auto depth = [&](double t) {
    return pipeline.process(image, cell.camera, cell.scene.X_WC, cell.scene.robot, t, out);
  };
  auto points = [&](double t) { return pipeline.process(cloud, Eigen::Isometry3d::Identity(), {}, t, out); };
  EXPECT_EQ(depth(1.0), FrameStatus::kOk);
  EXPECT_EQ(depth(1.0), FrameStatus::kOk);  // the same time again (a repeated frame) is not backward
  EXPECT_EQ(depth(0.999), FrameStatus::kRejectedTimestamp);
  EXPECT_TRUE(out.obstacles.empty());
  EXPECT_TRUE(std::isnan(out.blind_fraction));
  EXPECT_EQ(depth(std::numeric_limits<double>::quiet_NaN()), FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(depth(kInf), FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(depth(-kInf), FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(points(0.5), FrameStatus::kRejectedTimestamp);  // one clock for both kinds of frame
  EXPECT_EQ(points(std::numeric_limits<double>::quiet_NaN()), FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(points(1.5), FrameStatus::kOk);
  EXPECT_TRUE(std::isnan(out.blind_fraction));  // not computed for clouds
  EXPECT_EQ(depth(1.2), FrameStatus::kRejectedTimestamp);
  EXPECT_EQ(depth(2.0), FrameStatus::kOk);
  EXPECT_STREQ(frame_status_name(FrameStatus::kRejectedTimestamp), "rejected_timestamp");
  EXPECT_STREQ(frame_status_name(FrameStatus::kBlind), "blind");
}

TEST(PipelineParams, MaxBlindFractionMustBeAFraction) {
  for (const double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    PipelineParams p;
    p.max_blind_fraction = bad;
    EXPECT_THROW(p.validate(), InputError) << bad;
  }
}

}  // namespace
}  // namespace veer::perception
