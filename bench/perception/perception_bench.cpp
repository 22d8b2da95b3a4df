// Obstacle perception benchmarks: veer's pipeline against the paper's pipeline (OctoMap endpoint
// insertion + multimap deletion + Qhull), OctoMap's ray-cast insertPointCloud and PCL's VoxelGrid +
// ConvexHull (with -DVEER_WITH_PCL=ON), all in this binary on the same frames.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "support/synthetic_scene.hpp"
#include "veer/io/point_cloud_file.hpp"
#include "veer/perception/convex_hull.hpp"
#include "veer/perception/inner_voxel_deletion.hpp"
#include "veer/perception/obstacle_pipeline.hpp"
#include "veer/perception/voxel_octree.hpp"

#ifdef VEER_WITH_PCL
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/surface/convex_hull.h>
#endif

namespace {

using namespace veer;
using perception::InnerDeletion;
using perception::ObstaclePipeline;
using perception::ObstacleSet;
using perception::PipelineParams;
using perception::VoxelKey;

// ---------------------------------------------------------------------------------------------
// Inputs: synthetic Kinect V2 frames (fixed seeds) and the real clouds.

struct Input {
  std::string name;
  double resolution{0.01};
  // Depth frames (synthetic) or a cloud (real).
  bool synthetic{true};
  test::SyntheticScene scene;
  perception::CameraModel camera = perception::CameraModel::kinect_v2();
  perception::DepthImage empty;
  perception::DepthImage frame;
  perception::PointCloud cloud;
  PipelineParams params;
  // What veer's filters leave (world frame): the common input of every baseline.
  std::vector<Eigen::Vector3f> obstacle_points;
  std::vector<std::vector<VoxelKey>> cluster_voxels;
};

std::filesystem::path shared_data(const std::string& relative) {
  const char* env = std::getenv("VEER_SHARED_DATA");
  return std::filesystem::path(env != nullptr ? env : VEER_SHARED_DATA_DIR) / relative;
}

ObstaclePipeline make_pipeline(const Input& in, InnerDeletion method) {
  PipelineParams p = in.params;
  p.inner_deletion = method;
  ObstaclePipeline pipeline(p);
  if (in.synthetic) pipeline.learn_static(in.empty, in.camera, in.scene.X_WC);
  return pipeline;
}

perception::FrameStatus run_veer(ObstaclePipeline& pipeline, const Input& in, ObstacleSet& out) {
  if (in.synthetic) return pipeline.process(in.frame, in.camera, in.scene.X_WC, in.scene.robot, 0.0, out);
  return pipeline.process(in.cloud, Eigen::Isometry3d::Identity(), {}, 0.0, out);
}

const Input& input(const std::string& name, double resolution) {
  static std::map<std::pair<std::string, double>, std::unique_ptr<Input>> cache;
  auto& slot = cache[{name, resolution}];
  if (slot) return *slot;
  slot = std::make_unique<Input>();
  Input& in = *slot;
  in.name = name;
  in.resolution = resolution;
  in.params.resolution_m = resolution;
  if (name == "one_arm" || name == "two_arms" || name == "upper_body") {
    const test::Body body = name == "one_arm"    ? test::Body::kOneArm
                            : name == "two_arms" ? test::Body::kTwoArms
                                                 : test::Body::kUpperBody;
    in.scene = test::make_scene(body);
    in.empty = test::render_depth(in.camera, in.scene.X_WC, in.scene.static_shapes, 100);
    in.frame = test::render_depth(in.camera, in.scene.X_WC, test::all_shapes(in.scene), 101);
    in.params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -1.0, -0.05), Eigen::Vector3d(1.5, 1.0, 1.5));
  } else {
    in.synthetic = false;
    in.cloud = io::read_pcd(shared_data("clouds/" + name + ".pcd"));
    // Camera frame (z forward): everything from 0.5 to 4 m ahead is obstacle, nothing is learned.
    in.params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 4.0));
    in.params.min_cluster_voxels = 20;
  }
  ObstaclePipeline pipeline = make_pipeline(in, InnerDeletion::kFast);
  ObstacleSet out;
  run_veer(pipeline, in, out);
  in.obstacle_points.assign(pipeline.obstacle_points().begin(), pipeline.obstacle_points().end());
  for (const auto& o : out.obstacles) {
    in.cluster_voxels.emplace_back(out.voxels_of(o).begin(), out.voxels_of(o).end());
  }
  return in;
}

std::string res_name(double r) { return "res=" + std::to_string(static_cast<int>(r * 100 + 0.5)) + "cm"; }

// ---------------------------------------------------------------------------------------------
// The paper's pipeline on the filtered points: endpoint insertion into an OcTree (lazy), the
// occupied leaves, multimap deletion, Qhull of the remaining centres (one hull, no clustering).

std::vector<VoxelKey> octree_leaf_keys(const octomap::OcTree& tree) {
  std::vector<VoxelKey> keys;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (tree.isNodeOccupied(*it)) keys.push_back({it.getKey()[0], it.getKey()[1], it.getKey()[2]});
  }
  return keys;
}

std::size_t hull_of_keys(const std::vector<VoxelKey>& keys, double res) {
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(keys.size());
  for (const auto& k : keys) centres.push_back(perception::voxel_centre(k, res));
  return centres.empty() ? 0 : static_cast<std::size_t>(perception::convex_hull(centres).vertex_count());
}

void paper_pipeline(const Input& in, bool raycast) {
  octomap::OcTree tree(in.resolution);
  if (raycast) {
    octomap::Pointcloud cloud;
    for (const auto& p : in.obstacle_points) cloud.push_back(p.x(), p.y(), p.z());
    const Eigen::Vector3d o = in.synthetic ? Eigen::Vector3d(in.scene.X_WC.translation()) : Eigen::Vector3d::Zero();
    tree.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()));
  } else {
    for (const auto& p : in.obstacle_points) tree.updateNode(octomap::point3d(p.x(), p.y(), p.z()), true, true);
    tree.updateInnerOccupancy();
  }
  std::vector<VoxelKey> reduced;
  perception::delete_inner_voxels_multimap(octree_leaf_keys(tree), reduced);
  benchmark::DoNotOptimize(hull_of_keys(reduced, in.resolution));
}

// ---------------------------------------------------------------------------------------------
// Benchmarks

// Per-stage wall-clock times summed over the iterations (their means become the columns) and the
// counts of the last frame.
struct StageSums {
  double filter_s{0.0};
  double voxelize_s{0.0};
  double cluster_s{0.0};
  double deletion_s{0.0};
  double hull_s{0.0};
  long frames{0};
  void add(const ObstacleSet& out) {
    filter_s += out.timings.filter_s;
    voxelize_s += out.timings.voxelize_s;
    cluster_s += out.timings.cluster_s;
    deletion_s += out.timings.inner_deletion_s;
    hull_s += out.timings.hull_s;
    ++frames;
  }
};

void set_stage_counters(benchmark::State& state, const StageSums& sums, const ObstacleSet& out) {
  const double per_frame_ms = sums.frames > 0 ? 1e3 / static_cast<double>(sums.frames) : 0.0;
  state.counters["filter_ms"] = per_frame_ms * sums.filter_s;
  state.counters["voxelize_ms"] = per_frame_ms * sums.voxelize_s;
  state.counters["cluster_ms"] = per_frame_ms * sums.cluster_s;
  state.counters["deletion_ms"] = per_frame_ms * sums.deletion_s;
  state.counters["hull_ms"] = per_frame_ms * sums.hull_s;
  state.counters["obstacle_points"] = static_cast<double>(out.counts.obstacle_points);
  state.counters["voxels"] = static_cast<double>(out.counts.voxels);
  state.counters["clusters"] = static_cast<double>(out.obstacles.size());
  state.counters["hull_points"] = static_cast<double>(out.counts.voxels_after_deletion);
}

// Depth image (or cloud) to hulls, every stage, veer only (the baselines start from filtered points).
void frame_veer(benchmark::State& state, std::string name, double res) {
  const Input& in = input(name, res);
  ObstaclePipeline pipeline = make_pipeline(in, InnerDeletion::kFast);
  ObstacleSet out;
  StageSums sums;
  for (auto _ : state) {
    benchmark::DoNotOptimize(run_veer(pipeline, in, out));
    sums.add(out);
  }
  set_stage_counters(state, sums, out);
}

// Filtered obstacle points to hulls: veer vs the paper's pipeline vs ray casting vs PCL.
void points_veer(benchmark::State& state, std::string name, double res) {
  const Input& in = input(name, res);
  PipelineParams p = in.params;
  p.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-50.0), Eigen::Vector3d::Constant(50.0));
  ObstaclePipeline pipeline(p);
  const perception::PointCloud cloud{in.obstacle_points, static_cast<int>(in.obstacle_points.size()), 1};
  ObstacleSet out;
  StageSums sums;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pipeline.process(cloud, Eigen::Isometry3d::Identity(), {}, 0.0, out));
    sums.add(out);
  }
  set_stage_counters(state, sums, out);
}

void points_paper(benchmark::State& state, std::string name, double res) {
  const Input& in = input(name, res);
  for (auto _ : state) paper_pipeline(in, false);
}

void points_raycast(benchmark::State& state, std::string name, double res) {
  const Input& in = input(name, res);
  for (auto _ : state) paper_pipeline(in, true);
}

#ifdef VEER_WITH_PCL
void points_pcl(benchmark::State& state, std::string name, double res) {
  const Input& in = input(name, res);
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : in.obstacle_points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  for (auto _ : state) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr voxels(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(static_cast<float>(res), static_cast<float>(res), static_cast<float>(res));
    grid.filter(*voxels);
    pcl::ConvexHull<pcl::PointXYZ> hull;
    hull.setInputCloud(voxels);
    hull.setDimension(3);
    pcl::PointCloud<pcl::PointXYZ> vertices;
    std::vector<pcl::Vertices> polygons;
    hull.reconstruct(vertices, polygons);
    benchmark::DoNotOptimize(vertices.size());
  }
}
#endif

// Inner-voxel deletion alone on the clusters' voxels.
void deletion(benchmark::State& state, std::string name, double res, bool paper) {
  const Input& in = input(name, res);
  perception::InnerVoxelDeletion fast;
  std::vector<VoxelKey> out;
  long voxels = 0;
  long kept = 0;
  for (auto _ : state) {
    voxels = 0;
    kept = 0;
    for (const auto& c : in.cluster_voxels) {
      if (paper) {
        perception::delete_inner_voxels_multimap(c, out);
      } else {
        fast.run(c, out);
      }
      voxels += static_cast<long>(c.size());
      kept += static_cast<long>(out.size());
    }
  }
  state.counters["voxels"] = static_cast<double>(voxels);
  state.counters["kept"] = static_cast<double>(kept);
  state.counters["ns_per_voxel"] = benchmark::Counter(
      static_cast<double>(voxels) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Figure 3 of the paper: QuickHull of the voxel centres with and without inner-voxel deletion.
void quickhull(benchmark::State& state, std::string name, double res, bool with_deletion) {
  const Input& in = input(name, res);
  perception::InnerVoxelDeletion fast;
  std::vector<std::vector<VoxelKey>> inputs;
  long all = 0;
  long given = 0;
  for (const auto& c : in.cluster_voxels) {
    std::vector<VoxelKey> r;
    fast.run(c, r);
    all += static_cast<long>(c.size());
    given += static_cast<long>(with_deletion ? r.size() : c.size());
    inputs.push_back(with_deletion ? r : c);
  }
  for (auto _ : state) {
    for (const auto& k : inputs) benchmark::DoNotOptimize(hull_of_keys(k, res));
  }
  state.counters["points_to_quickhull"] = static_cast<double>(given);
  state.counters["reduction_pct"] = 100.0 * (1.0 - static_cast<double>(given) / static_cast<double>(all));
}

// Octree construction: veer's on-demand build from voxel keys vs OctoMap endpoint insertion of the
// points vs OctoMap's ray-cast insertPointCloud (which also marks free space).
void octree(benchmark::State& state, std::string name, double res, int method) {
  const Input& in = input(name, res);
  std::vector<VoxelKey> keys;
  for (const auto& c : in.cluster_voxels) keys.insert(keys.end(), c.begin(), c.end());
  for (auto _ : state) {
    if (method == 0) {
      benchmark::DoNotOptimize(perception::build_octree(keys, res));
    } else if (method == 1) {
      octomap::OcTree tree(res);
      for (const auto& p : in.obstacle_points) tree.updateNode(octomap::point3d(p.x(), p.y(), p.z()), true, true);
      tree.updateInnerOccupancy();
      benchmark::DoNotOptimize(tree.size());
    } else if (method == 3) {
      // The same work as veer's side: the same de-duplicated voxels, one occupied update each.
      octomap::OcTree tree(res);
      for (const VoxelKey& k : keys) {
        const Eigen::Vector3d c = perception::voxel_centre(k, res);
        tree.updateNode(
            octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())), true,
            true);
      }
      tree.updateInnerOccupancy();
      benchmark::DoNotOptimize(tree.size());
    } else {
      octomap::OcTree tree(res);
      octomap::Pointcloud cloud;
      for (const auto& p : in.obstacle_points) cloud.push_back(p.x(), p.y(), p.z());
      const Eigen::Vector3d o = in.synthetic ? Eigen::Vector3d(in.scene.X_WC.translation()) : Eigen::Vector3d::Zero();
      tree.insertPointCloud(cloud, octomap::point3d(o.x(), o.y(), o.z()));
      benchmark::DoNotOptimize(tree.size());
    }
  }
}

void register_all() {
  const std::vector<std::string> synthetic = {"one_arm", "two_arms", "upper_body"};
  const std::vector<std::string> real = {"five_people", "table_scene_mug_stereo_textured"};
  std::vector<std::pair<std::string, double>> cases;
  for (const auto& s : synthetic) {
    for (double r : {0.01, 0.02}) cases.emplace_back(s, r);
  }
  for (const auto& s : real) {
    if (std::filesystem::exists(shared_data("clouds/" + s + ".pcd"))) cases.emplace_back(s, 0.02);
  }
  auto reg = [](const std::string& n, auto fn) {
    benchmark::RegisterBenchmark(n.c_str(), fn)->Unit(benchmark::kMicrosecond);
  };
  for (const auto& [s, r] : cases) {
    const std::string c = s + "/" + res_name(r);
    reg("frame_to_hulls/" + c + "/veer", [s, r](benchmark::State& st) { frame_veer(st, s, r); });
  }
  for (const auto& [s, r] : cases) {
    const std::string c = s + "/" + res_name(r);
    reg("points_to_hulls/" + c + "/veer", [s, r](benchmark::State& st) { points_veer(st, s, r); });
    reg("points_to_hulls/" + c + "/paper_octomap_multimap_qhull",
        [s, r](benchmark::State& st) { points_paper(st, s, r); });
    reg("points_to_hulls/" + c + "/octomap_raycast_multimap_qhull",
        [s, r](benchmark::State& st) { points_raycast(st, s, r); });
#ifdef VEER_WITH_PCL
    reg("points_to_hulls/" + c + "/pcl_voxelgrid_convexhull", [s, r](benchmark::State& st) { points_pcl(st, s, r); });
#endif
  }
  for (const auto& [s, r] : cases) {
    const std::string c = s + "/" + res_name(r);
    reg("inner_deletion/" + c + "/veer", [s, r](benchmark::State& st) { deletion(st, s, r, false); });
    reg("inner_deletion/" + c + "/paper_multimap", [s, r](benchmark::State& st) { deletion(st, s, r, true); });
  }
  for (const auto& [s, r] : cases) {
    const std::string c = s + "/" + res_name(r);
    reg("figure3_quickhull/" + c + "/veer", [s, r](benchmark::State& st) { quickhull(st, s, r, true); });
    reg("figure3_quickhull/" + c + "/no_deletion", [s, r](benchmark::State& st) { quickhull(st, s, r, false); });
  }
  for (const auto& [s, r] : cases) {
    const std::string c = s + "/" + res_name(r);
    reg("octree_build/" + c + "/veer", [s, r](benchmark::State& st) { octree(st, s, r, 0); });
    reg("octree_build/" + c + "/octomap_keys", [s, r](benchmark::State& st) { octree(st, s, r, 3); });
    reg("octree_build/" + c + "/octomap_endpoints", [s, r](benchmark::State& st) { octree(st, s, r, 1); });
    reg("octree_build/" + c + "/octomap_raycast", [s, r](benchmark::State& st) { octree(st, s, r, 2); });
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
