#include "veer/avoidance/obstacle_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "veer/avoidance/static_obstacles.hpp"
#include "veer/geometry/shape_bounds.hpp"
#include "veer/perception/convex_hull.hpp"

namespace veer::avoidance {

ObstacleTracker::ObstacleTracker(TrackerOptions options) : options_(options) {}

std::span<const Eigen::Vector3d> ObstacleTracker::update(const perception::ObstacleSet& set) {
  const std::size_t n = set.obstacles.size();
  velocities_.assign(n, Eigen::Vector3d::Zero());
  tracked_.assign(n, 0);
  const double dt = set.timestamp_s - previous_t_;
  if (have_previous_ && dt > 0.0 && std::isfinite(dt)) {
    const double gate = options_.max_speed_mps * dt + options_.gate_margin_m;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d& c = set.obstacles[i].centroid_W;
      double best = gate * gate;
      int match = -1;
      for (std::size_t j = 0; j < previous_centroids_.size(); ++j) {
        const double d2 = (c - previous_centroids_[j]).squaredNorm();
        if (d2 <= best) {
          best = d2;
          match = static_cast<int>(j);
        }
      }
      if (match < 0) continue;
      const Eigen::Vector3d measured = (c - previous_centroids_[static_cast<std::size_t>(match)]) / dt;
      const Eigen::Vector3d& before = previous_velocities_[static_cast<std::size_t>(match)];
      velocities_[i] = before + options_.smoothing * (measured - before);
      tracked_[i] = 1;
    }
  }
  previous_centroids_.resize(n);
  for (std::size_t i = 0; i < n; ++i) previous_centroids_[i] = set.obstacles[i].centroid_W;
  previous_velocities_.assign(velocities_.begin(), velocities_.end());
  previous_t_ = set.timestamp_s;
  have_previous_ = true;
  return velocities_;
}

double ObstacleTracker::max_speed() const {
  double v = 0.0;
  for (const Eigen::Vector3d& u : velocities_) v = std::max(v, u.norm());
  return v;
}

void ObstacleTracker::reset() {
  have_previous_ = false;
  previous_centroids_.clear();
  previous_velocities_.clear();
  velocities_.clear();
  tracked_.clear();
}

void sweep_obstacles(const perception::ObstacleSet& set, std::span<const Eigen::Vector3d> velocities, double horizon_s,
                     double min_speed_mps, perception::ObstacleSet& out) {
  out.timestamp_s = set.timestamp_s;
  out.resolution_m = set.resolution_m;
  out.hull_margin_m = set.hull_margin_m;
  out.status = set.status;
  out.timings = set.timings;
  out.counts = set.counts;
  out.voxels.clear();
  out.invalidate_octree();
  out.obstacles.clear();
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < set.obstacles.size(); ++i) {
    perception::Obstacle o = set.obstacles[i];
    o.first_voxel = 0;
    o.voxel_count = 0;
    const Eigen::Vector3d v = i < velocities.size() ? velocities[i] : Eigen::Vector3d::Zero();
    if (v.norm() > min_speed_mps) {
      const Eigen::Vector3d shift = horizon_s * v;
      const auto vertices = o.hull_W.vertices();
      points.assign(vertices.begin(), vertices.end());
      for (const Eigen::Vector3d& p : vertices) points.push_back(p + shift);
      if (auto hull = perception::try_convex_hull(points)) {
        o.hull_W = std::move(*hull);
      } else {
        // Qhull refused the points: their bounding box still contains the swept volume.
        Eigen::AlignedBox3d box;
        for (const Eigen::Vector3d& p : points) box.extend(p);
        o.hull_W = geometry::box_polytope(box);
      }
      o.aabb_W.extend(o.aabb_W.min() + shift);
      o.aabb_W.extend(o.aabb_W.max() + shift);
      o.centroid_W += 0.5 * shift;
    }
    out.obstacles.push_back(std::move(o));
  }
}

}  // namespace veer::avoidance
