#include "ground_truth_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace veer::sim {
namespace {

// The arm has reached the goal when every joint is this close to it (rad).
constexpr double kGoalTolerance = 1e-3;

// The worse (larger) of a running maximum and a new latency; NaN means "none yet".
double worse(double so_far, double latency) { return std::isnan(so_far) ? latency : std::max(so_far, latency); }

}  // namespace

GroundTruthRecorder::GroundTruthRecorder(const Scenario& scenario)
    : scenario_(scenario),
      // A hull within two voxels of the true shape shows it.
      represented_tolerance_m_(2.0 * scenario.perception.resolution_m),
      trackers_(scenario.scene.obstacles().size()) {}

double GroundTruthRecorder::record(double t, double dt, const Eigen::VectorXd& q,
                                   std::span<const geometry::PlacedShape> arm_W,
                                   std::span<const geometry::PlacedShape> obstacles_W,
                                   std::span<const geometry::PlacedShape> statics_W, Report& r) {
  const TrueClearance c = obstacle_meter_.measure(arm_W, obstacles_W);
  if (!c.exact) r.inexact_ground_truth = true;
  if (c.arm_shape >= 0 && (std::isnan(r.min_clearance) || c.distance < r.min_clearance)) {
    r.min_clearance = c.distance;
    r.min_clearance_s = t;
    const int link = scenario_.robot.collision.shapes[static_cast<std::size_t>(c.arm_shape)].link;
    r.min_clearance_link = scenario_.robot.chain.link_names()[static_cast<std::size_t>(link)];
    r.min_clearance_obstacle = scenario_.scene.obstacles()[static_cast<std::size_t>(c.other)].name;
  }
  if (c.distance <= 0.0) {
    if (!r.collided) r.first_collision_s = t;
    r.collided = true;
    r.collision_time_s += dt;
  }
  if (c.distance < scenario_.safe_distance) {
    r.time_below_safe_s += dt;
    // Did the arm's own step close the clearance? The arm where it was one step ago against the obstacles where
    // they are now: what the clearance would be had the arm not moved.
    if (previous_arm_W_.size() == arm_W.size()) {
      const TrueClearance before = approach_meter_.measure(previous_arm_W_, obstacles_W);
      if (dt > 0.0 && (before.distance - c.distance) / dt > kApproachSpeed) r.time_approaching_below_safe_s += dt;
    }
  }
  previous_arm_W_.assign(arm_W.begin(), arm_W.end());
  const TrueClearance s = static_meter_.measure(arm_W, statics_W);
  if (s.arm_shape >= 0 && (std::isnan(r.min_static_clearance) || s.distance < r.min_static_clearance)) {
    r.min_static_clearance = s.distance;
  }
  if (!s.exact) r.inexact_ground_truth = true;
  if (!r.reached_goal && (q - scenario_.goal()).cwiseAbs().maxCoeff() <= kGoalTolerance) {
    r.reached_goal = true;
    r.time_to_goal = t;
  }
  for (std::size_t i = 0; i < trackers_.size(); ++i) {
    trackers_[i].observe_truth(t, meets_box(obstacles_W[i], scenario_.perception.crop_W));
  }
  return c.distance;
}

void GroundTruthRecorder::represented_in(const perception::ObstacleSet& set,
                                         std::span<const geometry::PlacedShape> obstacles_W,
                                         std::vector<char>& seen) const {
  seen.resize(trackers_.size());
  for (std::size_t i = 0; i < trackers_.size(); ++i) {
    seen[i] = represented(set, obstacles_W[i], represented_tolerance_m_) ? 1 : 0;
  }
}

void GroundTruthRecorder::observe_perception(double t, const std::vector<char>& seen) {
  for (std::size_t i = 0; i < trackers_.size(); ++i) trackers_[i].observe_perception(t, seen[i] != 0);
}

void GroundTruthRecorder::write_latencies(Report& r) const {
  for (std::size_t i = 0; i < trackers_.size(); ++i) {
    ObstacleLatency o;
    o.name = scenario_.scene.obstacles()[i].name;
    o.appear.assign(trackers_[i].appear_events().begin(), trackers_[i].appear_events().end());
    o.clear.assign(trackers_[i].clear_events().begin(), trackers_[i].clear_events().end());
    for (const auto& e : o.appear) {
      if (!std::isnan(e.t_perceived_s)) {
        r.appear_latency_s = worse(r.appear_latency_s, e.latency_s());
      } else {
        ++r.appear_missed;
      }
    }
    for (const auto& e : o.clear) {
      if (!std::isnan(e.t_perceived_s)) {
        r.clear_latency_s = worse(r.clear_latency_s, e.latency_s());
      } else if (!e.interrupted) {
        ++r.clear_missed;
      }
    }
    r.obstacles.push_back(std::move(o));
  }
}

}  // namespace veer::sim
