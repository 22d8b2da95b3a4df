#include "veer/sim/scene.hpp"

#include <cmath>
#include <optional>
#include <sstream>

#include "veer/error.hpp"

namespace veer::sim {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

// "<field>: <what>" for a shape's first bad dimension (geometry::dimension_problem), or nothing.
std::optional<std::string> dimension_message(const geometry::Shape& shape) {
  const auto p = geometry::dimension_problem(shape);
  if (!p) return std::nullopt;
  const char* rule = p->zero_allowed ? ": must be finite and >= 0 (got " : ": must be positive and finite (got ";
  return std::string(p->field) + rule + number(p->value) + ")";
}

std::optional<std::string> need_positive(double x, const char* field) {
  if (positive(x)) return std::nullopt;
  return std::string(field) + ": must be positive and finite (got " + number(x) + ")";
}

std::optional<std::string> pose_problem(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d R = X.linear();
  if (!X.translation().allFinite()) return "position: not finite";
  if (!R.allFinite()) return "orientation: not finite";
  if (!((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 && R.determinant() > 0.0)) {
    return "orientation: not a rotation";
  }
  return std::nullopt;
}

std::optional<std::string> shape_problem(const geometry::PlacedShape& shape) {
  if (auto p = pose_problem(shape.X_WS)) return p;
  return dimension_message(shape.shape);
}

void require_positive(double x, std::string_view where, const char* field) {
  if (auto p = need_positive(x, field)) throw InputError(std::string(where) + "." + *p);
}

}  // namespace

void validate_pose(const Eigen::Isometry3d& X, std::string_view where) {
  if (auto p = pose_problem(X)) throw InputError(std::string(where) + "." + *p);
}

void validate_shape(const geometry::PlacedShape& shape, std::string_view where) {
  if (auto p = shape_problem(shape)) throw InputError(std::string(where) + "." + *p);
}

bool is_valid_shape(const geometry::PlacedShape& shape) { return !shape_problem(shape); }

geometry::PlacedShape capsule_between(const Eigen::Vector3d& a_W, const Eigen::Vector3d& b_W, double radius,
                                      const std::string& where) {
  if (!a_W.allFinite()) throw InputError(where + ".a: not finite");
  if (!b_W.allFinite()) throw InputError(where + ".b: not finite");
  require_positive(radius, where, "radius");
  const Eigen::Vector3d axis = b_W - a_W;
  geometry::PlacedShape placed{geometry::Capsule{radius, axis.norm()}, Eigen::Isometry3d::Identity()};
  if (axis.norm() > 0.0) {
    placed.X_WS.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  }
  placed.X_WS.translation() = 0.5 * (a_W + b_W);
  return placed;
}

geometry::PlacedShape box_at(const Eigen::Vector3d& size, const Eigen::Isometry3d& X_WB, const std::string& where) {
  geometry::PlacedShape placed{geometry::Box::from_size(size), X_WB};
  validate_shape(placed, where);
  return placed;
}

geometry::PlacedShape MovingObstacle::at(double t) const {
  geometry::PlacedShape placed = shape;
  placed.X_WS.translation() += motion.offset(t);
  return placed;
}

void Scene::add_static(std::string name, geometry::PlacedShape shape) {
  validate_shape(shape, name);
  statics_.push_back({std::move(name), std::move(shape)});
}

void Scene::add_obstacle(std::string name, geometry::PlacedShape shape, Motion motion) {
  validate_shape(shape, name);
  obstacles_.push_back({std::move(name), std::move(shape), std::move(motion)});
}

void Scene::static_shapes(std::vector<geometry::PlacedShape>& out) const {
  out.resize(statics_.size());
  for (std::size_t i = 0; i < statics_.size(); ++i) out[i] = statics_[i].shape;
}

void Scene::obstacle_shapes_at(double t, std::vector<geometry::PlacedShape>& out) const {
  out.resize(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) out[i] = obstacles_[i].at(t);
}

std::vector<geometry::PlacedShape> Scene::obstacle_shapes_at(double t) const {
  std::vector<geometry::PlacedShape> out;
  obstacle_shapes_at(t, out);
  return out;
}

void Scene::obstacle_velocities_at(double t, std::vector<Eigen::Vector3d>& out) const {
  out.resize(obstacles_.size());
  for (std::size_t i = 0; i < obstacles_.size(); ++i) out[i] = obstacles_[i].motion.velocity(t);
}

void Scene::shapes_at(double t, std::vector<geometry::PlacedShape>& out) const {
  out.resize(statics_.size() + obstacles_.size());
  for (std::size_t i = 0; i < statics_.size(); ++i) out[i] = statics_[i].shape;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) out[statics_.size() + i] = obstacles_[i].at(t);
}

}  // namespace veer::sim
