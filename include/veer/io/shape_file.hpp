#pragma once

#include <filesystem>

#include "veer/geometry/shape.hpp"

namespace veer::io {

/// Reads a shape file (JSON, or YAML for other extensions): `{"type": sphere|capsule|cylinder|box|convex,
/// "radius", "length", "size": [x, y, z], "points": [[x, y, z], ...], "pose": {"position": [x, y, z],
/// "rotation": [qx, qy, qz, qw]}, "margin"}` (the form of `veer distance` and of check-path scenes). Throws
/// veer::InputError "FILE: field: problem" for an unreadable file, a syntax error, a missing, wrong-typed,
/// non-finite or out-of-range field, an unknown type or a non-unit quaternion.
[[nodiscard]] geometry::PlacedShape read_shape_file(const std::filesystem::path& path);

}  // namespace veer::io
