// Python bindings of the geometry layer: shapes, poses, placed shapes and the GJK/EPA distance query, one pair
// at a time (distance) or over arrays of poses (distance_many).
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "veer/error.hpp"
#include "veer/geometry/distance.hpp"
#include "veer/io/quaternion.hpp"
#include "veer/perception/convex_hull.hpp"

// A cold DistanceCache leaves its Eigen entries unset (count = 0: they are never read); GCC cannot see that
// through the inlined kernel and warns where a cache is made here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

namespace veer::python {

namespace {

using geometry::DistanceCache;
using geometry::DistanceOptions;
using geometry::DistanceResult;
using geometry::DistanceStatus;
using geometry::PlacedShape;

// The Python classes Sphere, Capsule, ... are subclasses of Shape that only add a constructor.
struct SphereHandle : ShapeHandle {};
struct CapsuleHandle : ShapeHandle {};
struct CylinderHandle : ShapeHandle {};
struct BoxHandle : ShapeHandle {};
struct ConvexHandle : ShapeHandle {};

ShapeHandle checked(geometry::Shape shape, const char* where) {
  geometry::validate(shape, where);
  return ShapeHandle{std::move(shape)};
}

const geometry::ConvexPolytope& polytope_of(const ShapeHandle& s) {
  const auto* p = std::get_if<geometry::ConvexPolytope>(&s.shape);
  if (p == nullptr) throw py::attribute_error(std::string(geometry::shape_type_name(s.shape)) + " has no vertices");
  return *p;
}

// (N, 3) float64 points, finite, as Eigen vectors.
std::vector<Eigen::Vector3d> points_of(const py::handle& object, const std::string& what) {
  const DoubleArray a = as_double_array(object, what);
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw InputError(what + ": need an (N, 3) array, got " + std::to_string(a.ndim()) + " dimension(s)" +
                     (a.ndim() == 2 ? " with " + std::to_string(a.shape(1)) + " columns" : ""));
  }
  require_finite(a.data(), a.size(), what);
  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t i = 0; i < a.shape(0); ++i) points[i] = Eigen::Vector3d(a.data() + 3 * i);
  return points;
}

// A rotation from a unit quaternion [qx, qy, qz, qw] (unit within io::kQuaternionNormTolerance).
Eigen::Matrix3d rotation_of(const py::handle& object, const std::string& what) {
  const DoubleArray q = as_double_array(object, what);
  if (q.ndim() != 1 || q.shape(0) != 4) throw InputError(what + ": need 4 values [qx, qy, qz, qw]");
  require_finite(q.data(), 4, what);
  const Eigen::Vector4d xyzw(q.data()[0], q.data()[1], q.data()[2], q.data()[3]);
  const auto rotation = io::unit_quaternion_xyzw(xyzw);
  if (!rotation) throw InputError(what + ": norm " + std::to_string(xyzw.norm()) + ", need 1");
  return rotation->toRotationMatrix();
}

double margin_of(double margin, const char* what) {
  if (!std::isfinite(margin) || margin < 0.0) {
    throw InputError(std::string(what) + ": " + std::to_string(margin) + ", need a finite value >= 0");
  }
  return margin;
}

// Poses of distance_many: (N, 4, 4) or (N, 7) float64, or one pose ((4, 4) or (7,)) used for every pair.
class PoseArray {
 public:
  PoseArray(const py::handle& object, const std::string& what) : what_(what), array_(as_double_array(object, what)) {
    const auto nd = array_.ndim();
    if (nd == 3 && array_.shape(1) == 4 && array_.shape(2) == 4) {
      count_ = array_.shape(0);
      stride_ = 16;
      matrix_ = true;
    } else if (nd == 2 && array_.shape(1) == 7) {
      count_ = array_.shape(0);
      stride_ = 7;
    } else if ((nd == 2 && array_.shape(0) == 4 && array_.shape(1) == 4) || (nd == 1 && array_.shape(0) == 7)) {
      single_ = pose_from(array_, what);
      count_ = -1;
    } else {
      throw InputError(what + ": need an (N, 4, 4) or (N, 7) array of poses, or one pose");
    }
  }
  // -1: one pose for every pair.
  [[nodiscard]] py::ssize_t count() const { return count_; }

  // Checks every pose by the library's rule for a rigid pose (geometry::validate of a PlacedShape: finite, last row
  // [0, 0, 0, 1], |R^T R - I| <= 1e-6, det R > 0; a finite position and a quaternion of unit norm make one); throws
  // veer::InputError naming "what[i]". One pass before the queries, so that their loop only reads the poses.
  void check() const {
    for (py::ssize_t i = 0; i < count_; ++i) {
      const double* v = array_.data() + i * stride_;
      if (!matrix_) {
        if (!io::unit_quaternion_xyzw(Eigen::Vector4d(v[3], v[4], v[5], v[6]))) {
          fail(i, "quaternion [qx, qy, qz, qw] is not finite or not of unit norm");
        }
        if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) fail(i, "position is not finite");
        continue;
      }
      const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> X(v);
      if (!X.allFinite()) fail(i, "pose is not finite");
      if (v[12] != 0.0 || v[13] != 0.0 || v[14] != 0.0 || v[15] != 1.0) fail(i, "last row must be [0, 0, 0, 1]");
      // |R^T R - I| (Frobenius) and det R = c0 . (c1 x c2), written out: Eigen's 3x3 product of a row-major block
      // is not inlined, and this check runs once per pose.
      const auto column = [v](int c) { return Eigen::Vector3d(v[c], v[4 + c], v[8 + c]); };
      const Eigen::Vector3d c0 = column(0), c1 = column(1), c2 = column(2);
      const double d00 = c0.dot(c0) - 1.0, d11 = c1.dot(c1) - 1.0, d22 = c2.dot(c2) - 1.0;
      const double d01 = c0.dot(c1), d02 = c0.dot(c2), d12 = c1.dot(c2);
      const double error = std::sqrt(d00 * d00 + d11 * d11 + d22 * d22 + 2.0 * (d01 * d01 + d02 * d02 + d12 * d12));
      if (!(error <= 1e-6) || c0.dot(c1.cross(c2)) < 0.0) {
        fail(i, "pose rotation is not a rotation (orthonormality error " + std::to_string(error) + ")");
      }
    }
  }

  // Pose i of a checked array (or the single pose) into `X`.
  void read(py::ssize_t i, Eigen::Isometry3d& X) const {
    if (count_ < 0) {
      X = single_;
      return;
    }
    const double* v = array_.data() + i * stride_;
    if (matrix_) {
      X.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(v);
    } else {
      X.linear() = io::unit_quaternion_xyzw(Eigen::Vector4d(v[3], v[4], v[5], v[6]))->toRotationMatrix();
      X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    }
  }

 private:
  [[noreturn]] void fail(py::ssize_t i, const std::string& problem) const {
    throw InputError(what_ + "[" + std::to_string(i) + "]: " + problem);
  }

  std::string what_;
  DoubleArray array_;
  py::ssize_t count_{0};
  py::ssize_t stride_{0};
  bool matrix_{false};
  Eigen::Isometry3d single_{Eigen::Isometry3d::Identity()};
};

// An output array of distance_many: new, or out[key] of an earlier call when `out` is given (the right dtype, shape
// (n,) or (n, 3), C-contiguous and writeable), so that a loop of calls reuses its arrays.
template <class T>
py::array_t<T> output(const py::object& out, const char* key, py::ssize_t n, py::ssize_t columns) {
  const std::vector<py::ssize_t> shape =
      columns == 0 ? std::vector<py::ssize_t>{n} : std::vector<py::ssize_t>{n, columns};
  if (out.is_none()) return py::array_t<T>(shape);
  const std::string what = std::string("out['") + key + "']";
  if (!py::isinstance<py::dict>(out) || !out.contains(key)) {
    throw InputError(std::string("out: need the dict of an earlier distance_many call, with '") + key + "'");
  }
  const py::object value = out[key];
  if (!py::isinstance<py::array>(value)) throw InputError(what + ": need a numpy array");
  const auto array = py::reinterpret_borrow<py::array>(value);
  require_dtype(array, py::dtype::of<T>(), what);
  const auto flags = py::detail::array_proxy(array.ptr())->flags;
  const bool writeable = (flags & py::detail::npy_api::NPY_ARRAY_WRITEABLE_) != 0;
  const bool contiguous = (flags & py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_) != 0;
  if (array.ndim() != static_cast<py::ssize_t>(shape.size()) ||
      !std::equal(shape.begin(), shape.end(), array.shape()) || !writeable || !contiguous) {
    throw InputError(what + ": need a writeable C-contiguous array of shape (" + std::to_string(n) +
                     (columns == 0 ? ",)" : ", " + std::to_string(columns) + ")"));
  }
  return py::reinterpret_borrow<py::array_t<T>>(array);
}

py::dict distance_many(const ShapeHandle& a, const ShapeHandle& b, const py::handle& poses_a, const py::handle& poses_b,
                       double margin_a, double margin_b, const DistanceOptions& options, bool warm_start,
                       const py::object& out) {
  const PoseArray pa(poses_a, "poses_a");
  const PoseArray pb(poses_b, "poses_b");
  if (pa.count() >= 0 && pb.count() >= 0 && pa.count() != pb.count()) {
    throw InputError("poses_a has " + std::to_string(pa.count()) + " poses, poses_b " + std::to_string(pb.count()));
  }
  const py::ssize_t n = std::max<py::ssize_t>({pa.count(), pb.count(), pa.count() < 0 && pb.count() < 0 ? 1 : 0});
  PlacedShape placed_a{a.shape, Eigen::Isometry3d::Identity(), margin_of(margin_a, "margin_a")};
  PlacedShape placed_b{b.shape, Eigen::Isometry3d::Identity(), margin_of(margin_b, "margin_b")};
  auto distance = output<double>(out, "distance", n, 0);
  auto lower = output<double>(out, "lower_bound", n, 0);
  auto upper = output<double>(out, "upper_bound", n, 0);
  auto p_a = output<double>(out, "p_a", n, 3);
  auto p_b = output<double>(out, "p_b", n, 3);
  auto normal = output<double>(out, "normal", n, 3);
  auto status = output<std::uint8_t>(out, "status", n, 0);
  auto iterations = output<std::int32_t>(out, "iterations", n, 0);
  auto penetration_iterations = output<std::int32_t>(out, "penetration_iterations", n, 0);
  double* d = distance.mutable_data();
  double* lo = lower.mutable_data();
  double* up = upper.mutable_data();
  double* wa = p_a.mutable_data();
  double* wb = p_b.mutable_data();
  double* nw = normal.mutable_data();
  std::uint8_t* st = status.mutable_data();
  std::int32_t* it = iterations.mutable_data();
  std::int32_t* pit = penetration_iterations.mutable_data();
  {
    // The poses are read from the caller's arrays while the GIL is released: the arrays are kept alive by
    // PoseArray; a caller that writes to them from another thread meanwhile gets what it wrote.
    py::gil_scoped_release release;
    pa.check();
    pb.check();
    pa.read(0, placed_a.X_WS);  // a single pose is set once
    pb.read(0, placed_b.X_WS);
    DistanceCache cache;
    for (py::ssize_t i = 0; i < n; ++i) {
      if (pa.count() >= 0) pa.read(i, placed_a.X_WS);
      if (pb.count() >= 0) pb.read(i, placed_b.X_WS);
      if (!warm_start) cache.reset();
      const DistanceResult r = geometry::distance(placed_a, placed_b, options, cache);
      d[i] = r.distance;
      lo[i] = r.lower_bound;
      up[i] = r.upper_bound;
      std::copy(r.p_WA.data(), r.p_WA.data() + 3, wa + 3 * i);
      std::copy(r.p_WB.data(), r.p_WB.data() + 3, wb + 3 * i);
      std::copy(r.normal_W.data(), r.normal_W.data() + 3, nw + 3 * i);
      st[i] = static_cast<std::uint8_t>(r.status);
      it[i] = r.iterations;
      pit[i] = r.penetration_iterations;
    }
  }
  py::dict result;
  result["distance"] = distance;
  result["lower_bound"] = lower;
  result["upper_bound"] = upper;
  result["p_a"] = p_a;
  result["p_b"] = p_b;
  result["normal"] = normal;
  result["status"] = status;
  result["iterations"] = iterations;
  result["penetration_iterations"] = penetration_iterations;
  return result;
}

}  // namespace

void bind_geometry(py::module_& m) {
  py::class_<Eigen::Isometry3d>(m, "Pose", "A rigid pose (rotation and translation) of a frame in the world, metres.")
      .def(py::init([](const py::handle& position, const py::handle& quaternion) {
             Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
             X.translation() = vector3(position, "Pose: position");
             X.linear() = rotation_of(quaternion, "Pose: quaternion");
             return X;
           }),
           py::arg("position") = std::array<double, 3>{0.0, 0.0, 0.0},
           py::arg("quaternion") = std::array<double, 4>{0.0, 0.0, 0.0, 1.0},
           "Pose at `position` (3 values) with rotation `quaternion` [qx, qy, qz, qw] (unit within 1e-6). "
           "Raises ValueError for non-finite values or a quaternion off unit length.")
      .def_static(
          "from_matrix", [](const py::handle& matrix) { return pose_from(matrix, "Pose.from_matrix"); },
          py::arg("matrix"),
          "Pose of a 4x4 homogeneous float64 matrix; raises ValueError when it is not a finite rigid transform "
          "(rotation orthonormal within 1e-6, last row [0, 0, 0, 1]).")
      .def_property_readonly(
          "matrix", [](const Eigen::Isometry3d& X) { return matrix_of(X); }, "The 4x4 homogeneous matrix (a copy).")
      .def_property_readonly(
          "position", [](const Eigen::Isometry3d& X) { return array_of(X.translation()); }, "Translation, metres.")
      .def_property_readonly(
          "quaternion",
          [](const Eigen::Isometry3d& X) {
            const Eigen::Quaterniond q(X.linear());
            py::array_t<double> out(4);
            const std::array<double, 4> xyzw{q.x(), q.y(), q.z(), q.w()};
            std::copy(xyzw.begin(), xyzw.end(), out.mutable_data());
            return out;
          },
          "Rotation as a unit quaternion [qx, qy, qz, qw].")
      .def(
          "inverse", [](const Eigen::Isometry3d& X) -> Eigen::Isometry3d { return X.inverse(); }, "The inverse pose.")
      .def(
          "__mul__", [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) -> Eigen::Isometry3d { return a * b; },
          py::is_operator(), "Composition: (X_AB * X_BC) = X_AC.")
      .def(
          "transform",
          [](const Eigen::Isometry3d& X, const py::handle& p) { return array_of(X * vector3(p, "transform: point")); },
          py::arg("point"), "The point (3 values) mapped by this pose.")
      .def("__repr__", [](const Eigen::Isometry3d& X) {
        const Eigen::Quaterniond q(X.linear());
        const Eigen::Vector3d t = X.translation();
        return "Pose(position=[" + std::to_string(t.x()) + ", " + std::to_string(t.y()) + ", " + std::to_string(t.z()) +
               "], quaternion=[" + std::to_string(q.x()) + ", " + std::to_string(q.y()) + ", " + std::to_string(q.z()) +
               ", " + std::to_string(q.w()) + "])";
      });

  py::class_<ShapeHandle>(m, "Shape",
                          "A convex shape in its own frame (sphere, capsule, cylinder, box or convex polytope).")
      .def_property_readonly(
          "type", [](const ShapeHandle& s) { return geometry::shape_type_name(s.shape); },
          "\"sphere\", \"capsule\", \"cylinder\", \"box\" or \"convex\".")
      .def_property_readonly(
          "radius",
          [](const ShapeHandle& s) -> py::object {
            return std::visit(
                [](const auto& shape) -> py::object {
                  if constexpr (requires { shape.radius; }) return py::float_(shape.radius);
                  return py::none();
                },
                s.shape);
          },
          "Radius, metres (None for a box or a polytope).")
      .def_property_readonly(
          "length",
          [](const ShapeHandle& s) -> py::object {
            return std::visit(
                [](const auto& shape) -> py::object {
                  if constexpr (requires { shape.length; }) return py::float_(shape.length);
                  return py::none();
                },
                s.shape);
          },
          "Length along the local z axis, metres (capsule: between the cap centres; None for other shapes).")
      .def_property_readonly(
          "size",
          [](const ShapeHandle& s) -> py::object {
            if (const auto* box = std::get_if<geometry::Box>(&s.shape)) return array_of(2.0 * box->half_extents);
            return py::none();
          },
          "A box's full edge lengths, metres (None for other shapes).")
      .def_property_readonly(
          "vertices",
          [](py::object self) {
            const auto& p = polytope_of(self.cast<const ShapeHandle&>());
            return view_of(p.vertices().data()->data(), p.vertex_count(), 3, self);
          },
          "A polytope's hull vertices, (V, 3) float64, a read-only view of the shape's own storage.")
      .def_property_readonly(
          "triangles",
          [](py::object self) {
            const auto& p = polytope_of(self.cast<const ShapeHandle&>());
            return view_of(p.triangles().data()->data(), static_cast<py::ssize_t>(p.triangles().size()), 3, self);
          },
          "A polytope's hull triangles, (T, 3) int32 vertex indices, counter-clockwise seen from outside.")
      .def_property_readonly(
          "volume", [](const ShapeHandle& s) { return polytope_of(s).volume(); },
          "A polytope's volume, cubic metres (0 for a flat or degenerate hull).")
      .def(
          "at",
          [](const ShapeHandle& s, const py::handle& pose, double margin) {
            return PlacedShape{s.shape, pose_from(pose, "Shape.at: pose"), margin_of(margin, "Shape.at: margin")};
          },
          py::arg("pose"), py::arg("margin") = 0.0, "This shape placed at `pose`, grown by `margin` metres.")
      .def("__repr__",
           [](const ShapeHandle& s) { return std::string("<veer.Shape ") + shape_type_name(s.shape) + ">"; });

  py::class_<SphereHandle, ShapeHandle>(m, "Sphere", "A ball of `radius` metres about its frame's origin.")
      .def(py::init([](double radius) { return SphereHandle{checked(geometry::Sphere{radius}, "Sphere")}; }),
           py::arg("radius"), "Raises ValueError unless radius is finite and > 0.");
  py::class_<CapsuleHandle, ShapeHandle>(
      m, "Capsule", "A segment of `length` along the local z axis swept by a ball of `radius` (caps excluded).")
      .def(py::init([](double radius, double length) {
             return CapsuleHandle{checked(geometry::Capsule{radius, length}, "Capsule")};
           }),
           py::arg("radius"), py::arg("length"), "Raises ValueError unless radius > 0 and length >= 0 (finite).");
  py::class_<CylinderHandle, ShapeHandle>(m, "Cylinder",
                                          "A solid cylinder about the local z axis, centred, `length` end to end.")
      .def(py::init([](double radius, double length) {
             return CylinderHandle{checked(geometry::Cylinder{radius, length}, "Cylinder")};
           }),
           py::arg("radius"), py::arg("length"), "Raises ValueError unless radius and length are finite and > 0.");
  py::class_<BoxHandle, ShapeHandle>(m, "Box", "A box centred at its frame's origin, axis-aligned in that frame.")
      .def(py::init([](const py::handle& size) {
             return BoxHandle{checked(geometry::Box::from_size(vector3(size, "Box: size")), "Box")};
           }),
           py::arg("size"), "Full edge lengths [x, y, z], metres; raises ValueError unless each is > 0.");
  py::class_<ConvexHandle, ShapeHandle>(m, "Convex", "The convex hull of a set of points, as a polytope.")
      .def(py::init([](const py::handle& points) {
             const std::vector<Eigen::Vector3d> p = points_of(points, "Convex: points");
             if (p.empty()) throw InputError("Convex: points: no points");
             return ConvexHandle{ShapeHandle{perception::convex_hull(p)}};
           }),
           py::arg("points"),
           "Hull of (N, 3) float64 points (veer's QuickHull); raises ValueError for a wrong shape, dtype or a "
           "non-finite point.");

  py::class_<PlacedShape>(m, "PlacedShape", "A shape placed in the world at `pose`, grown by `margin` metres.")
      .def(py::init([](const ShapeHandle& shape, const py::handle& pose, double margin) {
             return PlacedShape{shape.shape, pose_from(pose, "PlacedShape: pose"),
                                margin_of(margin, "PlacedShape: margin")};
           }),
           py::arg("shape"), py::arg("pose") = Eigen::Isometry3d::Identity(), py::arg("margin") = 0.0)
      .def_property_readonly(
          "shape", [](const PlacedShape& p) { return ShapeHandle{p.shape}; }, "The shape (a copy).")
      .def_property(
          "pose", [](const PlacedShape& p) { return p.X_WS; },
          [](PlacedShape& p, const py::handle& pose) { p.X_WS = pose_from(pose, "PlacedShape.pose"); },
          "Pose of the shape's frame in the world.")
      .def_property(
          "margin", [](const PlacedShape& p) { return p.margin; },
          [](PlacedShape& p, double margin) { p.margin = margin_of(margin, "PlacedShape.margin"); },
          "Growth in every direction, metres (>= 0).")
      .def("__repr__", [](const PlacedShape& p) {
        return std::string("<veer.PlacedShape ") + shape_type_name(p.shape) + " margin=" + std::to_string(p.margin) +
               ">";
      });

  py::class_<DistanceOptions>(m, "DistanceOptions", "Settings of a distance query (defaults as in C++).")
      .def(py::init<>())
      .def_readwrite("absolute_tolerance", &DistanceOptions::absolute_tolerance, "Metres.")
      .def_readwrite("relative_tolerance", &DistanceOptions::relative_tolerance, "Unitless.")
      .def_readwrite("cutoff", &DistanceOptions::cutoff, "Stop once the distance is proven above this, metres.")
      .def_readwrite("max_iterations", &DistanceOptions::max_iterations, "GJK iterations before 'bounded'.");

  py::class_<DistanceCache>(m, "DistanceCache",
                            "Warm-start state of one shape pair (use one per pair, in the same order).")
      .def(py::init<>())
      .def("reset", &DistanceCache::reset, "Forget everything: the next query starts cold.")
      .def_readonly("count", &DistanceCache::count, "Size of the stored simplex (0 = cold).");

  py::class_<DistanceResult>(m, "DistanceResult", "Outcome of a distance query; points and normal in the world.")
      .def_property_readonly(
          "status", [](const DistanceResult& r) { return geometry::to_string(r.status); },
          "\"separated\", \"touching\", \"penetrating\", \"above_cutoff\", \"bounded\" or \"invalid_input\".")
      .def_readonly("distance", &DistanceResult::distance, "Signed distance, metres (< 0: minus the depth).")
      .def_readonly("lower_bound", &DistanceResult::lower_bound, "Proven lower bound, metres.")
      .def_readonly("upper_bound", &DistanceResult::upper_bound, "Proven upper bound, metres.")
      .def_property_readonly(
          "p_a", [](const DistanceResult& r) { return array_of(r.p_WA); }, "Witness point on A (world).")
      .def_property_readonly(
          "p_b", [](const DistanceResult& r) { return array_of(r.p_WB); }, "Witness point on B (world).")
      .def_property_readonly(
          "normal", [](const DistanceResult& r) { return array_of(r.normal_W); },
          "Unit normal (world): moving B along it increases the distance.")
      .def_readonly("iterations", &DistanceResult::iterations, "GJK iterations.")
      .def_readonly("penetration_iterations", &DistanceResult::penetration_iterations, "EPA support calls.")
      .def("__repr__", [](const DistanceResult& r) {
        return std::string("<veer.DistanceResult ") + geometry::to_string(r.status) +
               " distance=" + std::to_string(r.distance) + ">";
      });

  // Overloads, the common calls first: pybind11 tries them in order, and the defaults of the full signature
  // cost about a microsecond per call.
  m.def(
      "distance",
      [](const PlacedShape& a, const PlacedShape& b) {
        DistanceCache cold;
        static const DistanceOptions defaults;
        return geometry::distance(a, b, defaults, cold);
      },
      py::arg("a"), py::arg("b"),
      "Signed distance between two placed shapes (GJK, EPA when they overlap), with witness points, normal, "
      "status and iterations. `cache` (a DistanceCache) warm-starts the query from the last one of this pair; "
      "`options` (DistanceOptions) sets tolerances, cutoff and the iteration cap.");
  m.def(
      "distance",
      [](const PlacedShape& a, const PlacedShape& b, DistanceCache* cache) {
        static const DistanceOptions defaults;
        return geometry::distance(a, b, defaults, *cache);
      },
      // A pointer that refuses None (a reference would throw inside pybind11 for None, slowly, before the next
      // overload takes it).
      py::arg("a"), py::arg("b"), py::arg("cache").none(false));
  m.def(
      "distance",
      [](const PlacedShape& a, const PlacedShape& b, DistanceCache* cache, const DistanceOptions* options) {
        DistanceCache cold;
        static const DistanceOptions defaults;
        return geometry::distance(a, b, options ? *options : defaults, cache ? *cache : cold);
      },
      py::arg("a"), py::arg("b"), py::arg("cache") = nullptr, py::arg("options") = nullptr);

  m.def("distance_many", &distance_many, py::arg("a"), py::arg("b"), py::arg("poses_a"), py::arg("poses_b"),
        py::arg("margin_a") = 0.0, py::arg("margin_b") = 0.0, py::arg("options") = DistanceOptions{},
        py::arg("warm_start") = true, py::arg("out") = py::none(),
        "Distances between shape `a` at poses_a[i] and shape `b` at poses_b[i] for every i, in C++ with the GIL "
        "released. Poses: (N, 4, 4) or (N, 7) [x, y, z, qx, qy, qz, qw] float64 arrays, or one pose for every "
        "pair. Returns a dict of arrays: distance, lower_bound, upper_bound (N,), p_a, p_b, normal (N, 3), "
        "status (N,) uint8 (index into DISTANCE_STATUS), iterations and penetration_iterations (N,). With warm_start "
        "each "
        "query starts from the previous one's simplex (a sequence of nearby poses). `out`: the dict of an earlier "
        "call with as many pairs, whose arrays are written over and returned (no new arrays). Raises ValueError "
        "naming the pose for a non-finite or non-rigid pose, or the array of `out` that does not fit.");

  py::tuple names(6);
  for (int s = 0; s < 6; ++s) names[s] = geometry::to_string(static_cast<DistanceStatus>(s));
  m.attr("DISTANCE_STATUS") = names;
}

}  // namespace veer::python
