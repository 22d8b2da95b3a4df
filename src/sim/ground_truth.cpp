#include "veer/sim/ground_truth.hpp"

#include <cmath>
#include <variant>

namespace veer::sim {
namespace {

// The distance a result proves: the converged value, or the proven lower bound when GJK/EPA only bounded it
// (conservative for collisions and clearance: never reports more room than there is).
double proven_distance(const geometry::DistanceResult& r, bool& exact) {
  switch (r.status) {
    case geometry::DistanceStatus::kSeparated:
    case geometry::DistanceStatus::kTouching:
    case geometry::DistanceStatus::kPenetrating:
      return r.distance;
    case geometry::DistanceStatus::kAboveCutoff:
    case geometry::DistanceStatus::kBounded:
    case geometry::DistanceStatus::kInvalidInput:
      break;
  }
  exact = false;
  return r.lower_bound;
}

}  // namespace

TrueClearance ClearanceMeter::measure(std::span<const geometry::PlacedShape> arm_W,
                                      std::span<const geometry::PlacedShape> others_W) {
  const int n_arm = static_cast<int>(arm_W.size());
  const int n_other = static_cast<int>(others_W.size());
  if (n_arm != arm_count_ || n_other != other_count_) {
    caches_.assign(static_cast<std::size_t>(n_arm) * static_cast<std::size_t>(n_other), geometry::DistanceCache{});
    arm_count_ = n_arm;
    other_count_ = n_other;
  }
  TrueClearance best;
  const geometry::DistanceOptions options;  // exact: no cutoff
  for (int i = 0; i < n_arm; ++i) {
    for (int j = 0; j < n_other; ++j) {
      auto& cache = caches_[static_cast<std::size_t>(i) * n_other + j];
      const geometry::DistanceResult r = geometry::distance(arm_W[i], others_W[j], options, cache);
      bool exact = true;
      const double d = proven_distance(r, exact);
      best.exact = best.exact && exact;
      if (d < best.distance) {
        best.distance = d;
        best.arm_shape = i;
        best.other = j;
        best.p_arm_W = r.p_WA;
        best.p_other_W = r.p_WB;
      }
    }
  }
  return best;
}

bool meets_box(const geometry::PlacedShape& shape_W, const Eigen::AlignedBox3d& box_W) {
  geometry::PlacedShape box{geometry::Box{0.5 * box_W.sizes()}, Eigen::Isometry3d::Identity(), 0.0};
  box.X_WS.translation() = box_W.center();
  geometry::DistanceCache cache;
  const geometry::DistanceResult r = geometry::distance(shape_W, box, geometry::DistanceOptions{}, cache);
  bool exact = true;
  return proven_distance(r, exact) <= 0.0;
}

bool represented(const perception::ObstacleSet& set, const geometry::PlacedShape& shape_W, double tolerance_m) {
  if (!perception::usable(set.status)) return false;
  geometry::DistanceOptions options;
  options.cutoff = tolerance_m;  // only "within tolerance or not" matters
  for (const auto& obstacle : set.obstacles) {
    if (obstacle.hull_W.vertices().empty()) continue;
    geometry::DistanceCache cache;
    const auto hull = geometry::inflate(geometry::support_map(obstacle.hull_W), set.hull_margin_m);
    const geometry::DistanceResult r = std::visit(
        [&](const auto& s) {
          return geometry::distance(geometry::inflate(geometry::support_map(s), shape_W.margin), shape_W.X_WS, hull,
                                    Eigen::Isometry3d::Identity(), options, cache);
        },
        shape_W.shape);
    // kAboveCutoff proves the hull is farther than the tolerance; bounded results use their lower bound.
    if (r.status != geometry::DistanceStatus::kAboveCutoff && r.status != geometry::DistanceStatus::kInvalidInput &&
        (r.status == geometry::DistanceStatus::kBounded ? r.lower_bound : r.distance) <= tolerance_m) {
      return true;
    }
  }
  return false;
}

void LatencyTracker::observe_truth(double t_s, bool inside) {
  const bool was = seen_any_truth_ ? inside_ : false;
  seen_any_truth_ = true;
  inside_ = inside;
  if (inside == was) return;
  if (inside) {
    // Entering: a clear still waiting for the pipeline is cut short by the return.
    if (!clear_.empty() && std::isnan(clear_.back().t_perceived_s) && !clear_.back().interrupted) {
      clear_.back().interrupted = true;
    }
    appear_.push_back({t_s});
  } else {
    if (!appear_.empty() && std::isnan(appear_.back().t_perceived_s) && !appear_.back().interrupted) {
      appear_.back().interrupted = true;  // left before the pipeline ever showed it
    }
    clear_.push_back({t_s});
  }
}

void LatencyTracker::observe_perception(double t_s, bool is_represented) {
  if (inside_ && is_represented && !appear_.empty()) {
    LatencyEvent& e = appear_.back();
    if (std::isnan(e.t_perceived_s) && !e.interrupted) e.t_perceived_s = t_s;
  }
  if (!inside_ && !is_represented && !clear_.empty()) {
    LatencyEvent& e = clear_.back();
    if (std::isnan(e.t_perceived_s) && !e.interrupted) e.t_perceived_s = t_s;
  }
}

}  // namespace veer::sim
