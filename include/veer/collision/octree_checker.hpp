#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <span>

#include "veer/robot/collision_model.hpp"
#include "veer/robot/robot_description.hpp"

namespace octomap {
class OcTree;
}

namespace veer::collision {

/// Outcome of an octree collision test.
struct OctreeHit {
  bool hit{false};   ///< true when some padded, grown link shape touches an occupied voxel
  int shape{-1};     ///< index (CollisionModel::shapes) of the first shape that does, -1 if none
  int fcl_calls{0};  ///< FCL queries run (collide and distance), a measure of the cost
};

/// The link shapes against the exact occupied voxels of an OctoMap octree, through FCL
/// (fcl::OcTree against fcl::Cylinder, Box, Sphere, Capsule): the exact counterpart of the hull
/// check, used where the hull is in contact. The FCL shapes are made once per model (and once per
/// inflation value); per query only their transforms change. FCL allocates inside its queries, so
/// this is not an allocation-free path: it runs near contact only. Not thread-safe.
class OctreeChecker {
 public:
  /// Converts the link shapes of `robot` (shared, not null) to FCL shapes.
  explicit OctreeChecker(robot::RobotDescriptionPtr robot);
  /// The same for `model` alone (copied).
  explicit OctreeChecker(const robot::CollisionModel& model);
  ~OctreeChecker();
  OctreeChecker(OctreeChecker&&) noexcept;
  OctreeChecker& operator=(OctreeChecker&&) noexcept;

  /// Uses `tree` (shared; null = no octree). Cheap when it is the tree already in use.
  void set_octree(std::shared_ptr<const octomap::OcTree> tree);
  /// True when an octree with at least one occupied voxel is set.
  [[nodiscard]] bool has_voxels() const;

  /// Does any link shape, padded and grown by `inflation_m` (m, >= 0; the exact Minkowski sum with
  /// a ball), touch an occupied voxel of the octree translated by `shift_W`? `X_WS` holds the world
  /// pose of every shape. FCL collide() against the smallest enclosing primitive screens each shape;
  /// a screened hit is confirmed with FCL distance() when the grown shape is not itself a primitive.
  /// Without an octree: no hit.
  [[nodiscard]] OctreeHit collide(std::span<const Eigen::Isometry3d> X_WS, double inflation_m,
                                  const Eigen::Vector3d& shift_W = Eigen::Vector3d::Zero()) const;

  /// Distance (m) from link shape `shape` (padded) at `X_WS` to the nearest occupied voxel of the
  /// octree translated by `shift_W`, by FCL distance(); <= 0 when they touch, +inf without voxels.
  [[nodiscard]] double distance(int shape, const Eigen::Isometry3d& X_WS,
                                const Eigen::Vector3d& shift_W = Eigen::Vector3d::Zero()) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace veer::collision
