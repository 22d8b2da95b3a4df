#pragma once

namespace veer::collision {

/// A place on a piecewise-linear joint path given as waypoints, the one type the path checker, the joint path
/// (planning::PathPosition is this type) and the local goal share: segment `segment` (from waypoint `segment`
/// to waypoint `segment + 1`) at parameter `t` in [0, 1] (0 = its first waypoint, 1 = its last). A path of one
/// waypoint has the single position {0, 0}.
struct PathPosition {
  int segment{0};  ///< segment index, 0 .. waypoints - 2 (0 when the path has one waypoint)
  double t{0.0};   ///< parameter along the segment, [0, 1]
};

}  // namespace veer::collision
