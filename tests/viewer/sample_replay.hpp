#pragma once

#include <nlohmann/json.hpp>

namespace veer::test {

/// A replay (docs/replay-format.md) of a small closed-loop scene, made without the simulator so
/// that the viewer can be tested on its own: a 3-cylinder arm (yaw column + two pitch links) sweeps
/// across a table while a capsule "forearm" moves into its way and back out. The obstacle is
/// "perceived" as the Qhull hull of the 2 cm voxels of noisy camera-facing surface samples, distances
/// come from veer's GJK (links as cylinders vs the true capsule and vs the hull); the arm
/// stops below the safe distance, slows near it and re-plans when it moves on. Deterministic
/// (fixed seed). `duration_s` at `rate_hz` frames.
[[nodiscard]] nlohmann::json make_sample_replay(double duration_s = 20.0, double rate_hz = 30.0);

}  // namespace veer::test
