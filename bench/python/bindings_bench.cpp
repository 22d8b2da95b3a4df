// The cost of calling veer from Python: veer.distance against geometry::distance on the same placed shapes (one
// query per call, cold cache), veer.distance_many against the same loop in C++ (warm-started along a sweep of
// poses), and ObstaclePipeline.process() on a real depth frame as uint16 millimetres and as float32 metres, from
// Python and from C++. The Python side runs in this process's embedded interpreter, timed around its calls.
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "veer/geometry/distance.hpp"
#include "veer/perception/convex_hull.hpp"
#include "veer/perception/obstacle_pipeline.hpp"

namespace py = pybind11;

namespace veer::bench {
namespace {

using geometry::PlacedShape;

constexpr int kCallsPerIteration = 1000;  // Python calls timed together (clock reads are ~20 ns)
constexpr int kSweepPoses = 1000;         // poses of one distance_many call

// The pairs of the tables: shape A at the origin, shape B 0.3 m away along x, turned about z.
struct Pair {
  const char* name;
  const char* python_a;  // the same shapes written with the Python API
  const char* python_b;
};
constexpr Pair kPairs[] = {
    {"sphere_sphere", "veer.Sphere(0.1)", "veer.Sphere(0.1)"},
    {"cylinder_box", "veer.Cylinder(0.06, 0.35)", "veer.Box([0.2, 0.3, 0.4])"},
    {"cylinder_convex64", "veer.Cylinder(0.06, 0.35)", "hull64"},
};

// 64 points on an ellipsoid (fixed seed-free formula: a Fibonacci lattice), as a hull.
std::vector<Eigen::Vector3d> ellipsoid_points() {
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 64; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / 64.0;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = 2.399963229728653 * i;
    p.emplace_back(0.05 * r * std::cos(phi), 0.08 * r * std::sin(phi), 0.25 * z);
  }
  return p;
}

geometry::Shape cpp_shape(const std::string& text) {
  if (text == "veer.Sphere(0.1)") return geometry::Sphere{0.1};
  if (text == "veer.Cylinder(0.06, 0.35)") return geometry::Cylinder{0.06, 0.35};
  if (text == "veer.Box([0.2, 0.3, 0.4])") return geometry::Box::from_size({0.2, 0.3, 0.4});
  return perception::convex_hull(ellipsoid_points());
}

Eigen::Isometry3d pose_b(double x) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(x, 0.05, 0.02);
  return X;
}

// The sweep of distance_many: B moving from 0.5 m to 0.2 m along x in kSweepPoses steps.
std::vector<Eigen::Isometry3d> sweep() {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < kSweepPoses; ++i) poses.push_back(pose_b(0.5 - 0.3 * i / (kSweepPoses - 1)));
  return poses;
}

// The interpreter, veer imported, and the Python objects of every pair (namespace "ns").
py::dict& python() {
  static py::scoped_interpreter interpreter;
  static py::dict ns = [] {
    py::dict d;
    py::module_::import("sys").attr("path").attr("insert")(0, VEER_PYTHON_MODULE_DIR);
    py::exec(R"(
import os
import pathlib
import time
import numpy as np
import veer
i = np.arange(64)
z = 1.0 - (2.0 * i + 1.0) / 64.0
r = np.sqrt(1.0 - z * z)
phi = 2.399963229728653 * i
hull64 = veer.Convex(np.stack([0.05 * r * np.cos(phi), 0.08 * r * np.sin(phi), 0.25 * z], axis=1))
turn = [0.0, 0.0, np.sin(0.2), np.cos(0.2)]
def pose_b(x):
    return veer.Pose([x, 0.05, 0.02], turn)
sweep = np.array([pose_b(x).matrix for x in 0.5 - 0.3 * np.arange(1000) / 999])
sweep_xyzw = np.array([[*pose_b(x).position, *turn] for x in 0.5 - 0.3 * np.arange(1000) / 999])

def time_calls(a, b, n):
    distance = veer.distance
    start = time.perf_counter()
    for _ in range(n):
        distance(a, b)
    return time.perf_counter() - start

def time_process(pipeline, depth, camera):
    start = time.perf_counter()
    pipeline.process(depth, camera, veer.Pose())
    return time.perf_counter() - start

def time_many(a, b, poses_b):
    start = time.perf_counter()
    veer.distance_many(a, b, np.eye(4), poses_b)
    return time.perf_counter() - start

outs = {}
def time_many_out(a, b, poses_b):
    out = outs.setdefault(len(poses_b), veer.distance_many(a, b, np.eye(4), poses_b))
    start = time.perf_counter()
    veer.distance_many(a, b, np.eye(4), poses_b, out=out)
    return time.perf_counter() - start
)",
             d);
    return d;
  }();
  return ns;
}

void BM_CppCall(benchmark::State& state, const Pair& pair) {
  const PlacedShape a{cpp_shape(pair.python_a), Eigen::Isometry3d::Identity(), 0.0};
  const PlacedShape b{cpp_shape(pair.python_b), pose_b(0.3), 0.0};
  const geometry::DistanceOptions options;
  for (auto _ : state) {
    geometry::DistanceCache cache;  // cold, as veer.distance(a, b) without a cache
    benchmark::DoNotOptimize(geometry::distance(a, b, options, cache));
  }
}

void BM_PythonCall(benchmark::State& state, const Pair& pair) {
  py::dict& ns = python();
  const py::object shape_a = py::eval(pair.python_a, ns);
  const py::object shape_b = py::eval(pair.python_b, ns);
  const py::object a = shape_a.attr("at")(py::eval("veer.Pose()", ns));
  const py::object b = shape_b.attr("at")(ns["pose_b"](0.3));
  const py::object time_calls = ns["time_calls"];
  for (auto _ : state) {
    state.SetIterationTime(time_calls(a, b, kCallsPerIteration).cast<double>() / kCallsPerIteration);
  }
}

void BM_CppMany(benchmark::State& state, const Pair& pair) {
  PlacedShape a{cpp_shape(pair.python_a), Eigen::Isometry3d::Identity(), 0.0};
  PlacedShape b{cpp_shape(pair.python_b), Eigen::Isometry3d::Identity(), 0.0};
  const std::vector<Eigen::Isometry3d> poses = sweep();
  const geometry::DistanceOptions options;
  std::vector<geometry::DistanceResult> results(poses.size());  // every field, as distance_many returns them
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    geometry::DistanceCache cache;  // warm-started along the sweep, as distance_many does
    for (std::size_t i = 0; i < poses.size(); ++i) {
      b.X_WS = poses[i];
      results[i] = geometry::distance(a, b, options, cache);
    }
    benchmark::DoNotOptimize(results.data());
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    state.SetIterationTime(elapsed.count() / kSweepPoses);
  }
}

// `sweep`: the poses as (N, 4, 4) matrices (checked for rigidity one by one) or as (N, 7) [x, y, z, qx, qy, qz, qw];
// `timer`: time_many (new result arrays) or time_many_out (the arrays of an earlier call, out=).
void BM_PythonMany(benchmark::State& state, const Pair& pair, const char* sweep, const char* timer) {
  py::dict& ns = python();
  const py::object a = py::eval(pair.python_a, ns);
  const py::object b = py::eval(pair.python_b, ns);
  const py::object time_many = ns[timer];
  const py::object poses = ns[sweep];
  for (auto _ : state) state.SetIterationTime(time_many(a, b, poses).cast<double>() / kSweepPoses);
}

// The depth frame of python_depth_process: a real Kinect (v1) frame of people walking past (its z per pixel, from
// ../shared/data), the static scene learnt from the frame 0.5 s before it; as float32 metres (NaN = no return) and
// as the uint16 millimetres the pipeline rounds them to. Set up in Python (veer.read_pcd); C++ reads the same arrays.
py::dict& depth_frames() {
  static py::dict& ns = []() -> py::dict& {
    py::dict& d = python();
    d["shared_data_dir"] = VEER_SHARED_DATA_DIR;
    py::exec(R"(
clouds = pathlib.Path(os.environ.get("VEER_SHARED_DATA") or shared_data_dir) / "clouds"
def metres_of(name):
    return np.ascontiguousarray(veer.read_pcd(clouds / name).points[:, 2].reshape(480, 640))
def millimetres_of(z):
    valid = np.isfinite(z) & (z > 0)
    return np.where(valid, np.clip(np.floor(1000.0 * np.where(valid, z, 0).astype(np.float64) + 0.5), 1, 65535),
                    0).astype(np.uint16)
kinect = veer.CameraModel()
kinect.width, kinect.height, kinect.fx, kinect.fy, kinect.cx, kinect.cy = 640, 480, 525.0, 525.0, 319.5, 239.5
kinect.min_depth, kinect.max_depth = 0.5, 8.0
empty_mm = millimetres_of(metres_of("frame_20121214T142255.814212.pcd"))
frame_m = metres_of("frame_20121214T142256.332395.pcd")
frame_mm = millimetres_of(frame_m)
frame_params = veer.PipelineParams()
frame_params.crop_min, frame_params.crop_max = [-3.0, -3.0, 0.5], [3.0, 3.0, 4.0]
frame_params.resolution_m = 0.05
frame_params.static_dilation_voxels = 0
def frame_pipeline():
    pipeline = veer.ObstaclePipeline(frame_params)
    pipeline.learn_static(empty_mm, kinect, veer.Pose())
    return pipeline
)",
             d);
    return d;
  }();
  return ns;
}

perception::ObstaclePipeline cpp_frame_pipeline(const perception::CameraModel& camera) {
  py::dict& ns = depth_frames();
  perception::PipelineParams params;
  params.crop_W = Eigen::AlignedBox3d(Eigen::Vector3d(-3.0, -3.0, 0.5), Eigen::Vector3d(3.0, 3.0, 4.0));
  params.resolution_m = 0.05;
  params.static_dilation_voxels = 0;
  perception::ObstaclePipeline pipeline(params);
  const auto empty = ns["empty_mm"].cast<py::array_t<std::uint16_t, py::array::c_style>>();
  pipeline.learn_static(perception::DepthImageView(640, 480, {empty.data(), static_cast<std::size_t>(empty.size())}),
                        camera, Eigen::Isometry3d::Identity());
  return pipeline;
}

// process() of the frame in C++: `metres` picks the float32 view, otherwise the uint16 one (both read in place);
// `converted`: the float32 frame rounded into a reused uint16 buffer first (the copy the in-place read saves).
void BM_CppProcess(benchmark::State& state, bool metres, bool converted) {
  py::dict& ns = depth_frames();
  const perception::CameraModel camera{640, 480, 525.0, 525.0, 319.5, 239.5, 0.5, 8.0};
  perception::ObstaclePipeline pipeline = cpp_frame_pipeline(camera);
  const auto frame_m = ns["frame_m"].cast<py::array_t<float, py::array::c_style>>();
  const auto frame_mm = ns["frame_mm"].cast<py::array_t<std::uint16_t, py::array::c_style>>();
  const perception::DepthImageView view =
      metres
          ? perception::DepthImageView::of_metres(640, 480, {frame_m.data(), static_cast<std::size_t>(frame_m.size())})
          : perception::DepthImageView(640, 480, {frame_mm.data(), static_cast<std::size_t>(frame_mm.size())});
  perception::ObstacleSet out;
  std::vector<std::uint16_t> buffer(static_cast<std::size_t>(frame_m.size()));
  const perception::DepthImageView buffer_view(640, 480, buffer);
  const perception::DepthUnits units = view.units();
  for (auto _ : state) {
    if (converted) {
      for (std::size_t i = 0; i < buffer.size(); ++i) buffer[i] = static_cast<std::uint16_t>(units(frame_m.data()[i]));
    }
    if (pipeline.process(converted ? buffer_view : view, camera, Eigen::Isometry3d::Identity(), {}, 0.0, out) !=
        perception::FrameStatus::kOk) {
      state.SkipWithError("the frame was not processed");
      break;
    }
  }
  state.counters["obstacles"] = static_cast<double>(out.obstacles.size());
}

// process() of the frame from Python: `frame` names the array (frame_mm or frame_m), one timed call per iteration.
void BM_PythonProcess(benchmark::State& state, const char* frame) {
  py::dict& ns = depth_frames();
  const py::object pipeline = ns["frame_pipeline"]();
  const py::object depth = ns[frame];
  const py::object camera = ns["kinect"];
  const py::object time_process = ns["time_process"];
  for (auto _ : state) state.SetIterationTime(time_process(pipeline, depth, camera).cast<double>());
  state.counters["obstacles"] =
      static_cast<double>(py::len(pipeline.attr("process")(depth, camera, ns["veer"].attr("Pose")())));
}

// Registered per pair: table "python_distance" (one call) and "python_distance_many" (per pair of a sweep),
// columns cpp then python. Manual time reports one call or one pair while an iteration runs a thousand of them,
// so the iteration counts are fixed (Google Benchmark would otherwise scale them up a thousandfold).
constexpr int kIterations = 100;

const int kRegistered = [] {
  for (const Pair& pair : kPairs) {
    const std::string name = pair.name;
    benchmark::RegisterBenchmark(("python_distance/" + name + "/cpp").c_str(), BM_CppCall, pair);
    benchmark::RegisterBenchmark(("python_distance/" + name + "/python").c_str(), BM_PythonCall, pair)
        ->UseManualTime()
        ->Iterations(kIterations);
    benchmark::RegisterBenchmark(("python_distance_many/" + name + "/cpp").c_str(), BM_CppMany, pair)
        ->UseManualTime()
        ->Iterations(kIterations);
    benchmark::RegisterBenchmark(("python_distance_many/" + name + "/python").c_str(), BM_PythonMany, pair, "sweep",
                                 "time_many")
        ->UseManualTime()
        ->Iterations(kIterations);
    benchmark::RegisterBenchmark(("python_distance_many/" + name + "/python_xyzw").c_str(), BM_PythonMany, pair,
                                 "sweep_xyzw", "time_many")
        ->UseManualTime()
        ->Iterations(kIterations);
    benchmark::RegisterBenchmark(("python_distance_many/" + name + "/python_out").c_str(), BM_PythonMany, pair, "sweep",
                                 "time_many_out")
        ->UseManualTime()
        ->Iterations(kIterations);
  }
  // Table "python_depth_process": rows cpp and python, columns uint16 then float32 (the same frame).
  benchmark::RegisterBenchmark("python_depth_process/cpp/uint16", BM_CppProcess, false, false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("python_depth_process/cpp/float32", BM_CppProcess, true, false)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("python_depth_process/cpp/float32_copied", BM_CppProcess, true, true)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("python_depth_process/python/uint16", BM_PythonProcess, "frame_mm")
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("python_depth_process/python/float32", BM_PythonProcess, "frame_m")
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond);
  return 0;
}();

}  // namespace
}  // namespace veer::bench

BENCHMARK_MAIN();
