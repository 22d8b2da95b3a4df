#include "veer/geometry/shape.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "veer/error.hpp"

namespace veer::geometry {
namespace {
struct TypeName {
  const char* operator()(const Sphere&) const { return "sphere"; }
  const char* operator()(const Capsule&) const { return "capsule"; }
  const char* operator()(const Cylinder&) const { return "cylinder"; }
  const char* operator()(const Box&) const { return "box"; }
  const char* operator()(const ConvexPolytope&) const { return "convex"; }
};

[[noreturn]] void fail(std::string_view where, const std::string& what, double value) {
  std::ostringstream message;
  message << where << ": " << what << " (got " << value << ")";
  throw InputError(message.str());
}

std::optional<DimensionProblem> need_positive(const char* field, double value) {
  if (std::isfinite(value) && value > 0.0) return std::nullopt;
  return DimensionProblem{field, value, false};
}

struct FirstDimensionProblem {
  std::optional<DimensionProblem> operator()(const Sphere& s) const { return need_positive("radius", s.radius); }
  std::optional<DimensionProblem> operator()(const Capsule& c) const {
    if (auto p = need_positive("radius", c.radius)) return p;
    if (!std::isfinite(c.length) || c.length < 0.0) return DimensionProblem{"length", c.length, true};
    return std::nullopt;
  }
  std::optional<DimensionProblem> operator()(const Cylinder& c) const {
    if (auto p = need_positive("radius", c.radius)) return p;
    return need_positive("length", c.length);
  }
  std::optional<DimensionProblem> operator()(const Box& b) const {
    for (int k = 0; k < 3; ++k) {
      if (auto p = need_positive("size", 2.0 * b.half_extents[k])) return p;
    }
    return std::nullopt;
  }
  std::optional<DimensionProblem> operator()(const ConvexPolytope&) const { return std::nullopt; }
};
}  // namespace

const char* shape_type_name(const Shape& shape) { return std::visit(TypeName{}, shape); }

std::optional<DimensionProblem> dimension_problem(const Shape& shape) {
  return std::visit(FirstDimensionProblem{}, shape);
}

void validate(const Shape& shape, std::string_view where) {
  if (const auto p = dimension_problem(shape)) {
    fail(where,
         std::string(shape_type_name(shape)) + " " + p->field +
             (p->zero_allowed ? " must be finite and >= 0" : " must be finite and > 0"),
         p->value);
  }
  if (const auto* polytope = std::get_if<ConvexPolytope>(&shape)) {
    for (const auto& v : polytope->vertices()) {
      if (!v.allFinite()) throw InputError(std::string(where) + ": convex vertex is not finite");
    }
  }
}

void validate(const PlacedShape& placed, std::string_view where) {
  validate(placed.shape, where);
  if (!placed.X_WS.matrix().allFinite()) throw InputError(std::string(where) + ": pose is not finite");
  const double error = (placed.X_WS.linear().transpose() * placed.X_WS.linear() - Eigen::Matrix3d::Identity()).norm();
  if (!(error <= 1e-6) || placed.X_WS.linear().determinant() < 0.0) {
    fail(where, "pose rotation is not a rotation (orthonormality error)", error);
  }
  if (!std::isfinite(placed.margin) || placed.margin < 0.0)
    fail(where, "margin must be finite and >= 0", placed.margin);
}

}  // namespace veer::geometry
