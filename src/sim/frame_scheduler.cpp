#include "frame_scheduler.hpp"

#include "stage_statistics.hpp"

namespace veer::sim {

FrameScheduler::FrameScheduler(const ScenarioCamera& camera, std::uint64_t run_seed)
    : settings_(camera),
      model_(camera.model()),
      X_WC_(camera.pose()),
      camera_(model_, camera.noise),
      run_seed_(run_seed),
      period_s_(1.0 / camera.rate_hz) {}

bool FrameScheduler::due(double t) const { return static_cast<double>(next_) * period_s_ <= t + kTimeEpsilon; }

double FrameScheduler::capture(double t, std::span<const geometry::PlacedShape> statics_W,
                               std::span<const geometry::PlacedShape> obstacles_W,
                               std::span<const geometry::PlacedShape> arm_W, double clearance_true) {
  if (waiting_) ++skipped_;  // the driver keeps the newest frame only
  scene_W_.assign(statics_W.begin(), statics_W.end());
  scene_W_.insert(scene_W_.end(), obstacles_W.begin(), obstacles_W.end());
  scene_W_.insert(scene_W_.end(), arm_W.begin(), arm_W.end());
  const auto start = StageClock::now();
  camera_.render(scene_W_, X_WC_, frame_seed(run_seed_, static_cast<std::uint64_t>(next_)), frame_.image);
  const double render_s = seconds_since(start);
  frame_.t_s = t;
  frame_.arm_W.assign(arm_W.begin(), arm_W.end());
  frame_.obstacles_W.assign(obstacles_W.begin(), obstacles_W.end());
  frame_.clearance_true = clearance_true;
  waiting_ = true;
  ++next_;
  return render_s;
}

const CapturedFrame* FrameScheduler::take() {
  if (!waiting_) return nullptr;
  waiting_ = false;
  return &frame_;
}

}  // namespace veer::sim
