#pragma once

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "veer/geometry/shape.hpp"
#include "veer/geometry/shape_bounds.hpp"
#include "veer/robot/forward_kinematics.hpp"

namespace veer::robot {

/// Where a link shape came from (reported by tools; no effect on the geometry).
enum class ShapeSource {
  kUrdfCollision,  ///< a <collision> primitive of the URDF (of the link or of a link fixed to it)
  kJointSegment,   ///< fallback for meshes or missing geometry: cylinder between joint origins
  kBuiltIn,        ///< written in code for a built-in robot (e.g. the coarse Baxter model)
  kOverride,       ///< from a YAML override file
};

/// One convex shape rigidly attached to a link. The padded shape (what collision checks must keep
/// clear) is every point within `padding` of `shape`: distances to the padded shape are the
/// distances to `shape` minus `padding`; for GJK it is
/// geometry::inflate(geometry::support_map(shape), padding).
struct LinkShape {
  int link{0};                                ///< index of the link in the chain
  geometry::Shape shape{geometry::Sphere{}};  ///< sphere, capsule, cylinder or box (link shapes are never polytopes)
  Eigen::Isometry3d X_LS{Eigen::Isometry3d::Identity()};  ///< pose of the shape frame S in the link frame L
  double padding{0.0};                                    ///< metres, >= 0, safety margin around the shape
  ShapeSource source{ShapeSource::kUrdfCollision};        ///< provenance
};

/// The collision model of a chain: a list of link shapes (any number per link, including none).
/// Immutable once built; links rigidly attached to the base (that never move) carry no shapes.
struct CollisionModel {
  std::vector<LinkShape> shapes;  ///< in chain order of their links

  /// Number of shapes attached to link `link`.
  [[nodiscard]] int count_on_link(int link) const;
  /// Throws veer::InputError naming `where` when a shape is invalid for `chain`: link index out of
  /// range, non-finite or non-positive dimensions, a polytope, non-finite pose, negative padding.
  void validate(const KinematicChain& chain, const std::string& where) const;
};

/// Writes the world pose of every shape of `model` (X_WS[i] = X_WL[link] * X_LS) for the link poses
/// `poses`. `X_WS` must hold model.shapes.size() poses. Allocation-free. Returns kWrongSize when
/// the sizes do not fit.
KinematicsStatus shape_poses(const CollisionModel& model, const LinkPoses& poses, std::span<Eigen::Isometry3d> X_WS);

/// The shapes of `model` placed in the world at `poses`, unpadded (allocates; for tools and tests).
[[nodiscard]] std::vector<geometry::PlacedShape> placed_shapes(const CollisionModel& model, const LinkPoses& poses);

/// A shape of the same type that encloses every point within `padding` (m, >= 0) of `shape`:
/// exact for spheres and capsules; the smallest such cylinder (radius + padding, length +
/// 2 padding) or box (half extents + padding) otherwise. Throws veer::InputError for polytopes.
[[nodiscard]] geometry::Shape padded_enclosure(const geometry::Shape& shape, double padding);

/// Radius (m) of the smallest ball about the shape frame's origin that contains the shape.
using geometry::bounding_radius;

/// Name of a shape source: "urdf", "joint_segment", "built_in", "override".
[[nodiscard]] const char* shape_source_name(ShapeSource source);

}  // namespace veer::robot
