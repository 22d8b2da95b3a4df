#include "frame_scheduler.hpp"

#include <cmath>
#include <utility>

#include "stage_statistics.hpp"

namespace veer::sim {

FrameScheduler::FrameScheduler(const ScenarioCamera& camera, std::uint64_t run_seed, double latency_s)
    : settings_(camera),
      model_(camera.model()),
      X_WC_(camera.pose()),
      camera_(model_, camera.noise),
      run_seed_(run_seed),
      period_s_(1.0 / camera.rate_hz),
      latency_s_(latency_s),
      // Frames in flight at once: those exposed within one latency, plus the one being captured.
      in_transit_(static_cast<std::size_t>(std::ceil(latency_s / period_s_)) + 2) {}

bool FrameScheduler::due(double t) const { return static_cast<double>(next_) * period_s_ <= t + kTimeEpsilon; }

double FrameScheduler::capture(double t, std::span<const geometry::PlacedShape> statics_W,
                               std::span<const geometry::PlacedShape> obstacles_W,
                               std::span<const geometry::PlacedShape> arm_W, double clearance_true) {
  if (count_ == in_transit_.size()) {  // cannot happen with the ring's size; kept as the driver would: drop the oldest
    first_ = (first_ + 1) % in_transit_.size();
    --count_;
    ++skipped_;
  }
  CapturedFrame& frame = in_transit_[(first_ + count_) % in_transit_.size()];
  scene_W_.assign(statics_W.begin(), statics_W.end());
  scene_W_.insert(scene_W_.end(), obstacles_W.begin(), obstacles_W.end());
  scene_W_.insert(scene_W_.end(), arm_W.begin(), arm_W.end());
  const auto start = StageClock::now();
  camera_.render(scene_W_, X_WC_, frame_seed(run_seed_, static_cast<std::uint64_t>(next_)), frame.image);
  const double render_s = seconds_since(start);
  frame.t_s = t;
  frame.arm_W.assign(arm_W.begin(), arm_W.end());
  frame.obstacles_W.assign(obstacles_W.begin(), obstacles_W.end());
  frame.clearance_true = clearance_true;
  ++count_;
  ++next_;
  return render_s;
}

const CapturedFrame* FrameScheduler::take(double t) {
  while (count_ > 0 && in_transit_[first_].t_s + latency_s_ <= t + kTimeEpsilon) {
    if (waiting_) ++skipped_;                // the driver keeps the newest frame only
    std::swap(frame_, in_transit_[first_]);  // buffers are swapped, not copied: no allocation after warm-up
    waiting_ = true;
    first_ = (first_ + 1) % in_transit_.size();
    --count_;
  }
  if (!waiting_) return nullptr;
  waiting_ = false;
  return &frame_;
}

}  // namespace veer::sim
