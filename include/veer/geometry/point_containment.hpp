#pragma once

#include <Eigen/Core>

#include "veer/geometry/shape.hpp"
#include "veer/geometry/shape_bounds.hpp"  // bounding_radius(), the cheap rejection before contains_point()

namespace veer::geometry {

/// Euclidean distance (metres) from point p_S, given in the shape's own frame S, to the solid
/// shape; 0 when the point is inside or on the surface. Degenerate polytopes (a point, a segment,
/// a flat polygon) are measured as the lower-dimensional sets they are.
[[nodiscard]] double distance_to_shape(const Sphere& shape, const Eigen::Vector3d& p_S);
[[nodiscard]] double distance_to_shape(const Capsule& shape, const Eigen::Vector3d& p_S);
[[nodiscard]] double distance_to_shape(const Cylinder& shape, const Eigen::Vector3d& p_S);
[[nodiscard]] double distance_to_shape(const Box& shape, const Eigen::Vector3d& p_S);
[[nodiscard]] double distance_to_shape(const ConvexPolytope& shape, const Eigen::Vector3d& p_S);
/// Distance from p_S (shape frame) to any shape, dispatching on the variant.
[[nodiscard]] double distance_to_shape(const Shape& shape, const Eigen::Vector3d& p_S);

/// True when p_W (world frame) lies inside `placed` inflated by `padding` metres (>= 0), i.e. within
/// `padding` of the solid shape.
[[nodiscard]] bool contains_point(const PlacedShape& placed, const Eigen::Vector3d& p_W, double padding);

}  // namespace veer::geometry
