// The exact voxel check through FCL. FCL's octree collision visits the occupied leaves whose boxes
// overlap the shape's bounding box and tests each leaf box against the shape (libccd); its octree
// distance has to bound every leaf and is several times slower (bench/collision), so the check is
// a collision test: each link shape grown by the padding and the required clearance. FCL has no
// "cylinder grown by a ball" primitive, so the grown shape is screened with its smallest enclosing
// primitive (robot::padded_enclosure: a superset, so no hit there means no hit), and a screened hit
// of a non-exact enclosure is confirmed by the distance of the exact shape to the voxels.
#include "veer/collision/octree_checker.hpp"

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "veer/assert.hpp"
#include "veer/error.hpp"

namespace veer::collision {

namespace {

using GeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

struct ToFcl {
  GeometryPtr operator()(const geometry::Sphere& s) const { return std::make_shared<fcl::Sphered>(s.radius); }
  GeometryPtr operator()(const geometry::Capsule& c) const {
    return std::make_shared<fcl::Capsuled>(c.radius, c.length);
  }
  GeometryPtr operator()(const geometry::Cylinder& c) const {
    return std::make_shared<fcl::Cylinderd>(c.radius, c.length);
  }
  GeometryPtr operator()(const geometry::Box& b) const {
    const Eigen::Vector3d size = 2.0 * b.half_extents;
    return std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
  }
  GeometryPtr operator()(const geometry::ConvexPolytope&) const {
    throw InputError("octree checker: link shapes are never polytopes");
  }
};

GeometryPtr to_fcl(const geometry::Shape& shape) {
  GeometryPtr g = std::visit(ToFcl{}, shape);
  g->computeLocalAABB();
  return g;
}

// Spheres and capsules grown by a ball are again spheres and capsules: their enclosure is exact.
bool grows_exactly(const geometry::Shape& shape) {
  return std::holds_alternative<geometry::Sphere>(shape) || std::holds_alternative<geometry::Capsule>(shape);
}

}  // namespace

struct OctreeChecker::Impl {
  std::shared_ptr<const robot::CollisionModel> model;  // shared with the robot description when given one
  std::vector<GeometryPtr> exact;                      // unpadded shapes
  std::vector<GeometryPtr> enclosure;                  // padded + grown enclosures for `enclosure_inflation`
  double enclosure_inflation{-1.0};
  std::shared_ptr<const octomap::OcTree> tree;
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  bool has_voxels{false};

  void make_enclosures(double inflation) {
    if (inflation == enclosure_inflation) return;
    enclosure.clear();
    for (const auto& s : model->shapes)
      enclosure.push_back(to_fcl(robot::padded_enclosure(s.shape, s.padding + inflation)));
    enclosure_inflation = inflation;
  }

  Eigen::Isometry3d tree_pose(const Eigen::Vector3d& shift_W) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = shift_W;
    return X;
  }

  // FCL distance from the exact (unpadded) shape to the voxels; <= 0 on contact.
  double exact_distance(int shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& shift_W) const {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    const double d = fcl::distance(fcl_tree.get(), tree_pose(shift_W), exact[shape].get(), X_WS, request, result);
    return d;
  }
};

OctreeChecker::OctreeChecker(const robot::CollisionModel& model) : impl_(std::make_unique<Impl>()) {
  impl_->model = std::make_shared<const robot::CollisionModel>(model);
  for (const auto& s : model.shapes) impl_->exact.push_back(to_fcl(s.shape));
}

OctreeChecker::OctreeChecker(robot::RobotDescriptionPtr robot) : impl_(std::make_unique<Impl>()) {
  VEER_DEMAND(robot != nullptr, "an octree checker needs a robot description");
  // Aliasing pointer: the collision model stays owned by (and alive with) the description.
  impl_->model = std::shared_ptr<const robot::CollisionModel>(robot, &robot->collision());
  for (const auto& s : impl_->model->shapes) impl_->exact.push_back(to_fcl(s.shape));
}

OctreeChecker::~OctreeChecker() = default;
OctreeChecker::OctreeChecker(OctreeChecker&&) noexcept = default;
OctreeChecker& OctreeChecker::operator=(OctreeChecker&&) noexcept = default;

void OctreeChecker::set_octree(std::shared_ptr<const octomap::OcTree> tree) {
  if (tree == impl_->tree) return;
  impl_->tree = std::move(tree);
  impl_->fcl_tree.reset();
  impl_->has_voxels = false;
  if (impl_->tree) {
    impl_->fcl_tree = std::make_shared<fcl::OcTreed>(impl_->tree);
    impl_->fcl_tree->computeLocalAABB();
    impl_->has_voxels = impl_->tree->size() > 0;
  }
}

bool OctreeChecker::has_voxels() const { return impl_->has_voxels; }

OctreeHit OctreeChecker::collide(std::span<const Eigen::Isometry3d> X_WS, double inflation_m,
                                 const Eigen::Vector3d& shift_W) const {
  OctreeHit hit;
  if (!impl_->has_voxels) return hit;
  const double inflation = std::max(0.0, inflation_m);
  impl_->make_enclosures(inflation);
  const Eigen::Isometry3d X_WT = impl_->tree_pose(shift_W);
  const int n = std::min(static_cast<int>(X_WS.size()), static_cast<int>(impl_->exact.size()));
  for (int s = 0; s < n; ++s) {
    fcl::CollisionRequestd request;  // one contact is enough: stop at the first hit
    fcl::CollisionResultd result;
    ++hit.fcl_calls;
    if (fcl::collide(impl_->fcl_tree.get(), X_WT, impl_->enclosure[s].get(), X_WS[s], request, result) == 0) continue;
    const auto& link = impl_->model->shapes[s];
    const double grow = link.padding + inflation;
    if (grow > 0.0 && !grows_exactly(link.shape)) {
      // The enclosure's corners reach beyond the rounded grown shape: confirm with the exact distance.
      ++hit.fcl_calls;
      if (impl_->exact_distance(s, X_WS[s], shift_W) >= grow) continue;
    }
    hit.hit = true;
    hit.shape = s;
    return hit;
  }
  return hit;
}

double OctreeChecker::distance(int shape, const Eigen::Isometry3d& X_WS, const Eigen::Vector3d& shift_W) const {
  if (!impl_->has_voxels) return std::numeric_limits<double>::infinity();
  if (shape < 0 || shape >= static_cast<int>(impl_->exact.size())) return -std::numeric_limits<double>::infinity();
  // FCL reports contact as a distance <= 0 (not a depth): the padded shape then touches too.
  return impl_->exact_distance(shape, X_WS, shift_W) - impl_->model->shapes[shape].padding;
}

}  // namespace veer::collision
