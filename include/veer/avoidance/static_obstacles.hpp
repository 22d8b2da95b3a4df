#pragma once

#include <span>

#include "veer/geometry/shape.hpp"
#include "veer/perception/obstacle_set.hpp"

namespace veer::avoidance {

/// The known static scene (tables, walls, fixtures: what the global path was planned against) as an obstacle set
/// the collision layer can check re-planned paths against. Boxes and convex polytopes are exact; a sphere, capsule
/// or cylinder becomes its oriented bounding box, and a shape's margin grows the box by that much along each
/// axis: the set always contains the shapes (conservative), and is exact for the boxes workcells are made of.
/// The set has status kOk, no voxels (the octree is not used) and timestamp 0. Throws veer::InputError naming
/// the shape's index when a shape is invalid (geometry::validate).
[[nodiscard]] perception::ObstacleSet static_obstacle_set(std::span<const geometry::PlacedShape> shapes);

}  // namespace veer::avoidance
