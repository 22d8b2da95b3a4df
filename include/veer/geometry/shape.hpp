#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string_view>
#include <variant>

#include "veer/geometry/box.hpp"
#include "veer/geometry/capsule.hpp"
#include "veer/geometry/convex_polytope.hpp"
#include "veer/geometry/cylinder.hpp"
#include "veer/geometry/sphere.hpp"

namespace veer::geometry {

/// Any convex shape veer knows, for the edges of the library (files, robot models, the CLI).
/// Hot loops dispatch once on the variant and then call templated code.
using Shape = std::variant<Sphere, Capsule, Cylinder, Box, ConvexPolytope>;

/// A shape placed in the world: `X_WS` is the pose of the shape's frame S in the world W.
struct PlacedShape {
  Shape shape;
  Eigen::Isometry3d X_WS{Eigen::Isometry3d::Identity()};
  /// Metres, >= 0: the placed shape is grown by this radius in every direction (Minkowski sum with a
  /// ball), e.g. a link cylinder's safety padding. 0 = the shape itself.
  double margin{0.0};
};

/// Name of the shape's type as used in shape files: "sphere", "capsule", "cylinder", "box", "convex".
[[nodiscard]] const char* shape_type_name(const Shape& shape);

/// A dimension of a shape that validate() rejects.
struct DimensionProblem {
  const char* field{""};     ///< "radius", "length" or "size"
  double value{0.0};         ///< the value found (metres; a box's size is twice its half extent)
  bool zero_allowed{false};  ///< the rule broken: finite and >= 0 (a capsule's length), else finite and > 0
};

/// The first dimension of `shape` that is not finite or not positive (a capsule's length may be 0),
/// in the order radius, length, size x/y/z; nothing for a valid shape or a polytope (its vertices
/// are checked when it is built). The one rule every layer validates shapes by.
[[nodiscard]] std::optional<DimensionProblem> dimension_problem(const Shape& shape);

/// Throws veer::InputError, with a message starting with `where`, when the shape cannot be used:
/// a radius, length or size that is not finite or not positive (a capsule's length may be 0).
/// A ConvexPolytope's vertices are checked when it is built. For shapes that enter from outside.
void validate(const Shape& shape, std::string_view where);

/// As validate(const Shape&), and also rejects a pose that is not finite or whose rotation is not
/// orthonormal (within 1e-6), and a margin that is negative or not finite.
void validate(const PlacedShape& placed, std::string_view where);

}  // namespace veer::geometry
