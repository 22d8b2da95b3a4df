#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

namespace veer::geometry {
struct PlacedShape;
class ConvexPolytope;
}  // namespace veer::geometry

namespace veer::cli {

/// A placed shape as a replay shape (docs/replay-format.md): {"type", size fields, "pose":
/// {"position", "rotation": [qx, qy, qz, qw]}} with the pose X_WS in the world frame. Spheres,
/// capsules, cylinders and boxes only: throws veer::InputError for a convex polytope (write those
/// with replay_hull).
[[nodiscard]] nlohmann::json replay_shape(const geometry::PlacedShape& shape);

/// A hull as a replay hull: {"vertices": [[x, y, z], ...] in the world frame (X_WH applied),
/// "triangles": [[i, j, k], ...]}. A degenerate hull (no triangles) gives an empty triangle list.
[[nodiscard]] nlohmann::json replay_hull(const geometry::ConvexPolytope& hull,
                                         const Eigen::Isometry3d& X_WH = Eigen::Isometry3d::Identity());

}  // namespace veer::cli
