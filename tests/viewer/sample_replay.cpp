#include "sample_replay.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "replay_json.hpp"
#include "veer/geometry/distance.hpp"
#include "veer/geometry/shape.hpp"
#include "veer/geometry/support_map.hpp"
#include "veer/perception/convex_hull.hpp"

namespace veer::test {
namespace {

using Eigen::Vector3d;
using nlohmann::json;

constexpr double kSafe = 0.10;   // m
constexpr double kVoxel = 0.02;  // m
constexpr double kPi = 3.14159265358979323846;

struct Segment {
  Vector3d a, b;
  double radius;
};

// The pose of a shape whose local z axis runs from s.a to s.b, centred between them.
Eigen::Isometry3d axis_pose(const Segment& s) {
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
  X_WS.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), s.b - s.a).toRotationMatrix();
  X_WS.translation() = 0.5 * (s.a + s.b);
  return X_WS;
}

geometry::CylinderSupport cylinder_of(const Segment& s) { return {s.radius, 0.5 * (s.b - s.a).norm()}; }

geometry::Inflated<geometry::SegmentSupport> capsule_of(const Segment& s) {
  return {geometry::SegmentSupport{0.5 * (s.b - s.a).norm()}, s.radius};
}

json vec(const Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// Link axes of the arm at joint angles q (yaw, shoulder pitch, elbow pitch; pitch = elevation).
std::array<Segment, 3> arm_links(const std::array<double, 3>& q) {
  const Vector3d shoulder(0.0, 0.0, 0.32);
  const auto dir = [&](double elevation) {
    return Vector3d(std::cos(elevation) * std::cos(q[0]), std::cos(elevation) * std::sin(q[0]), std::sin(elevation));
  };
  const Vector3d elbow = shoulder + 0.45 * dir(q[1]);
  const Vector3d tip = elbow + 0.40 * dir(q[1] + q[2]);
  return {Segment{Vector3d(0, 0, 0), shoulder, 0.07}, Segment{shoulder, elbow, 0.055}, Segment{elbow, tip, 0.045}};
}

// Planned motion: joint angles at path progress s in [0, 1].
std::array<double, 3> path_at(double s) {
  const double u = s * s * (3.0 - 2.0 * s);
  const std::array<double, 3> start{-1.0, 0.45, -1.0}, goal{0.9, 0.15, -0.55};
  return {start[0] + u * (goal[0] - start[0]), start[1] + u * (goal[1] - start[1]),
          start[2] + u * (goal[2] - start[2])};
}

// The forearm's axis at time t: it comes in from +y, holds over the arm's path, leaves, and later
// reaches towards the arm's goal pose once more.
Segment forearm_at(double t) {
  const auto ramp = [](double x) { return std::clamp(x, 0.0, 1.0); };
  const double first = ramp((t - 1.0) / 3.0) - ramp((t - 8.0) / 3.0);
  const double second = ramp((t - 12.5) / 2.5) - ramp((t - 16.0) / 2.5);
  const double y = 1.1 - 0.85 * first - 0.5 * second;
  const Vector3d centre(0.62, y, 0.36);
  const Vector3d half(0.14 * std::cos(0.5), 0.14 * std::sin(0.5), 0.0);
  return {centre - half, centre + half, 0.045};
}

// What the pipeline would see: camera-facing surface samples with noise, snapped to voxels, hulled
// over the voxel corners (conservative, like hulls of occupied voxels).
geometry::ConvexPolytope perceived_hull(const Segment& c, const Vector3d& camera, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.004);
  const Vector3d axis = (c.b - c.a).normalized();
  const Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
  std::set<std::array<long, 3>> voxels;
  for (int i = 0; i <= 20; ++i) {
    for (int k = 0; k < 32; ++k) {
      const double phi = 2.0 * kPi * k / 32.0;
      // i = 0..20 walks the cap at a, the side, and the cap at b.
      const double theta = i < 5 ? kPi / 2 * (1.0 - i / 5.0) : (i > 15 ? kPi / 2 * ((i - 15) / 5.0) : 0.0);
      const Vector3d centre = i <= 5 ? c.a : (i >= 15 ? c.b : c.a + (c.b - c.a) * ((i - 5) / 10.0));
      const double along = i < 5 ? -1.0 : 1.0;
      const Vector3d n = std::cos(theta) * (std::cos(phi) * u + std::sin(phi) * w) + along * std::sin(theta) * axis;
      const Vector3d p = centre + c.radius * n;
      if (n.dot(camera - p) <= 0.0) continue;  // the camera sees only the facing side
      const Vector3d q = p + Vector3d(noise(rng), noise(rng), noise(rng));
      voxels.insert({static_cast<long>(std::floor(q.x() / kVoxel)), static_cast<long>(std::floor(q.y() / kVoxel)),
                     static_cast<long>(std::floor(q.z() / kVoxel))});
    }
  }
  std::vector<Vector3d> corners;
  for (const auto& v : voxels) {
    for (int m = 0; m < 8; ++m) {
      corners.emplace_back((v[0] + (m & 1)) * kVoxel, (v[1] + ((m >> 1) & 1)) * kVoxel,
                           (v[2] + ((m >> 2) & 1)) * kVoxel);
    }
  }
  return perception::convex_hull(corners);
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())) - 1.0);
  return v[std::min(i, v.size() - 1)];
}

}  // namespace

json make_sample_replay(double duration_s, double rate_hz) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  const Vector3d camera(1.7, -0.35, 0.95), look_at(0.55, 0.1, 0.2);
  const double nominal_s = 8.0;  // path duration at full speed
  const double dt = 1.0 / rate_hz;
  const int n = static_cast<int>(std::floor(duration_s * rate_hz)) + 1;

  json frames = json::array();
  std::vector<double> cycles;
  double progress = 0.0, min_clearance = INFINITY, time_to_goal = -1.0;
  int replans = 0, stops = 0;
  std::string previous = "follow";
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const auto links = arm_links(path_at(progress));
    const Segment forearm = forearm_at(t);
    const bool in_workspace = forearm.a.y() < 0.95;

    json frame{{"t", t}};
    json link_shapes = json::array();
    for (const auto& l : links) {
      link_shapes.push_back(cli::replay_shape({geometry::Cylinder{l.radius, (l.b - l.a).norm()}, axis_pose(l)}));
    }
    frame["links"] = link_shapes;
    frame["obstacles"] = json::array(
        {cli::replay_shape({geometry::Capsule{forearm.radius, (forearm.b - forearm.a).norm()}, axis_pose(forearm)})});

    // Ground truth: the link cylinders against the true capsule.
    double clearance = INFINITY;
    for (const auto& l : links) {
      geometry::DistanceCache cache;
      const auto r = geometry::distance(cylinder_of(l), axis_pose(l), capsule_of(forearm), axis_pose(forearm),
                                        geometry::DistanceOptions{}, cache);
      clearance = std::min(clearance, r.distance);
    }
    min_clearance = std::min(min_clearance, clearance);
    frame["clearance_true"] = clearance;

    // What the pipeline measures: the link cylinders against the perceived hull.
    json hulls = json::array();
    double distance = INFINITY;
    frame["closest"] = nullptr;
    if (in_workspace) {
      const auto hull = perceived_hull(forearm, camera, rng);
      hulls.push_back(cli::replay_hull(hull));
      for (const auto& l : links) {
        geometry::DistanceCache cache;
        const auto r = geometry::distance(cylinder_of(l), axis_pose(l), geometry::PolytopeSupport{&hull},
                                          Eigen::Isometry3d::Identity(), geometry::DistanceOptions{}, cache);
        if (r.distance < distance) {
          distance = r.distance;
          frame["closest"] = {{"a", vec(r.p_WA)}, {"b", vec(r.p_WB)}, {"distance", r.distance}};
        }
      }
    }
    frame["hulls"] = hulls;

    std::string decision = "follow";
    double speed = 1.0;
    if (distance < kSafe) {
      decision = "stop";
      speed = 0.0;
    } else if (previous == "stop") {
      decision = "replan";
    } else if (distance < 2.0 * kSafe) {
      decision = "slow";
      speed = 0.4;
    }
    if (decision == "stop" && previous != "stop") ++stops;
    if (decision == "replan") ++replans;
    previous = decision;
    frame["decision"] = decision;
    if (progress >= 1.0) speed = 0.0;  // holding at the goal
    progress = std::min(1.0, progress + speed * dt / nominal_s);
    if (progress >= 1.0 && time_to_goal < 0.0) time_to_goal = t + dt;

    const double cycle = 0.7 + 0.3 * jitter(rng) + (in_workspace ? 0.5 : 0.0) + (decision == "replan" ? 6.0 : 0.0);
    cycles.push_back(cycle);
    frame["cycle_ms"] = cycle;
    frames.push_back(frame);
  }

  Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
  X_WT.translation() = Vector3d(0.45, 0.0, -0.02);
  const json table = cli::replay_shape({geometry::Box::from_size(Vector3d(1.3, 1.8, 0.04)), X_WT});
  json summary{
      {"scenario", "sample-crossing-forearm"},
      {"collided", min_clearance <= 0.0},
      {"min_clearance", min_clearance},
      {"reached_goal", time_to_goal >= 0.0},
      {"time_to_goal", time_to_goal >= 0.0 ? json(time_to_goal) : json(nullptr)},
      {"replans", replans},
      {"stops", stops},
      {"frames", n},
      {"cycle_ms",
       {{"median", percentile(cycles, 0.5)}, {"p99", percentile(cycles, 0.99)}, {"max", percentile(cycles, 1.0)}}}};
  return {{"format", "veer-replay"},
          {"version", 1},
          {"scenario", "sample-crossing-forearm"},
          {"summary", summary},
          {"safe_distance", kSafe},
          {"static", json::array({table})},
          {"camera", {{"position", vec(camera)}, {"look_at", vec(look_at)}}},
          {"frames", frames}};
}

}  // namespace veer::test
