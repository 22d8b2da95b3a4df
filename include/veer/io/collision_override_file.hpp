#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "veer/robot/collision_model.hpp"

namespace veer::io {

/// Applies a YAML override file to `model` (the collision model of `chain`) and returns the
/// result. The file may set `padding` (m, every shape), and per link under `links: <name>:` a
/// `padding` and/or a `shapes` list that replaces the link's shapes (an empty list removes them).
/// A shape is `{type: sphere|capsule|cylinder|box, ...}` with `radius`, `length`, `size: [x, y, z]`
/// and a pose `xyz: [..]`, `rpy: [..]` (URDF convention), or for cylinders and capsules
/// `from: [..]`, `to: [..]` (end points in the link frame) instead of `length` and a pose. See
/// data/robots/baxter_override.yaml. Throws veer::InputError naming the file and field on unknown
/// links or fields, wrong types, non-finite or non-positive sizes, negative padding.
[[nodiscard]] robot::CollisionModel apply_collision_override(const robot::KinematicChain& chain,
                                                             const robot::CollisionModel& model,
                                                             const std::filesystem::path& path);

/// As apply_collision_override, from YAML text; `where` names the source in error messages.
[[nodiscard]] robot::CollisionModel apply_collision_override_text(const robot::KinematicChain& chain,
                                                                  const robot::CollisionModel& model,
                                                                  std::string_view yaml, const std::string& where);

}  // namespace veer::io
