#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "veer/geometry/shape.hpp"
#include "veer/perception/camera_model.hpp"
#include "veer/perception/depth_image.hpp"
#include "veer/sim/depth_camera_sim.hpp"
#include "veer/sim/scenario.hpp"

namespace veer::sim {

/// Slack (s) when comparing times built from different sums of periods (control steps, camera frames, delays).
inline constexpr double kTimeEpsilon = 1e-9;

/// A frame the camera captured, with the truth at its capture time (for the self filter, the replay and the
/// latency tracker). World frame, m, s.
struct CapturedFrame {
  double t_s{0.0};                                                 ///< capture time
  perception::DepthImage image;                                    ///< as the sensor delivers it
  std::vector<geometry::PlacedShape> arm_W;                        ///< the arm's true link shapes at t_s
  std::vector<geometry::PlacedShape> obstacles_W;                  ///< the true obstacle shapes at t_s, in scene order
  double clearance_true{std::numeric_limits<double>::infinity()};  ///< true arm-obstacle clearance at t_s
};

/// The run's depth camera and its timing. Frame i is due at i / rate; it is exposed at the first control step
/// at or after that time, rendering the true scene (static shapes, obstacles, the arm) with the noise seeded by
/// frame_seed(run seed, i), and arrives the camera latency later. Of the frames that have arrived, only the newest
/// one the pipeline has not taken is kept: a newer arrival overwrites it (counted as skipped).
class FrameScheduler {
 public:
  /// Throws veer::InputError when the camera's pose or model is invalid.
  FrameScheduler(const ScenarioCamera& camera, std::uint64_t run_seed, double latency_s = 0.0);

  [[nodiscard]] const ScenarioCamera& settings() const { return settings_; }     ///< rate, size, pose, noise
  [[nodiscard]] const perception::CameraModel& model() const { return model_; }  ///< pinhole model
  [[nodiscard]] const Eigen::Isometry3d& X_WC() const { return X_WC_; }          ///< pose of the optical frame

  /// True when the next frame is due at control time t (s).
  [[nodiscard]] bool due(double t) const;
  /// Exposes the due frame at time t: renders statics_W, obstacles_W and arm_W (in that order) and sends them,
  /// with `clearance_true`, on their way to the pipeline. Returns the render's wall-clock time, s.
  double capture(double t, std::span<const geometry::PlacedShape> statics_W,
                 std::span<const geometry::PlacedShape> obstacles_W, std::span<const geometry::PlacedShape> arm_W,
                 double clearance_true);
  /// The newest frame that has arrived by time t (exposure + latency <= t) and was not taken yet, now taken by the
  /// pipeline; nullptr when none waits. Valid until the next take().
  [[nodiscard]] const CapturedFrame* take(double t);

  [[nodiscard]] int captured() const { return static_cast<int>(next_); }  ///< frames captured so far
  [[nodiscard]] int skipped() const { return skipped_; }  ///< frames overwritten before the pipeline took them

 private:
  ScenarioCamera settings_;
  perception::CameraModel model_;
  Eigen::Isometry3d X_WC_;
  DepthCameraSim camera_;
  std::uint64_t run_seed_;
  double period_s_;
  double latency_s_;
  long next_{0};  // index of the next frame due
  int skipped_{0};
  bool waiting_{false};
  CapturedFrame frame_;                    // the newest arrived frame (waiting_ while not taken)
  std::vector<CapturedFrame> in_transit_;  // ring of exposed frames not arrived yet, oldest at first_
  std::size_t first_{0};
  std::size_t count_{0};
  std::vector<geometry::PlacedShape> scene_W_;  // what the camera renders
};

}  // namespace veer::sim
