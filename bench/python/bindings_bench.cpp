// The cost of calling veer from Python: veer.distance against geometry::distance on the same placed shapes (one
// query per call, cold cache), and veer.distance_many against the same loop in C++ (warm-started along a sweep of
// poses). The Python side runs in this process's embedded interpreter, timed around a Python loop of calls.
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "veer/geometry/distance.hpp"
#include "veer/perception/convex_hull.hpp"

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
  return 0;
}();

}  // namespace
}  // namespace veer::bench

BENCHMARK_MAIN();
