// The extension module veer._veer: veer's errors as Python exceptions, the array checks every binding shares, and
// the registration of each layer's bindings.
#include <cmath>
#include <string>

#include "bindings.hpp"
#include "veer/error.hpp"
#include "veer/io/quaternion.hpp"
#include "veer/version.hpp"

namespace veer::python {

namespace {

std::string shape_text(const py::array& array) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) s += (i ? ", " : "") + std::to_string(array.shape(i));
  return s + (array.ndim() == 1 ? ",)" : ")");
}

}  // namespace

void require_dtype(const py::array& array, const py::dtype& dtype, const std::string& what) {
  if (!array.dtype().is(dtype) && !array.dtype().equal(dtype)) {
    throw InputError(what + ": dtype " + array.dtype().attr("name").cast<std::string>() + ", need " +
                     dtype.attr("name").cast<std::string>());
  }
}

DoubleArray as_double_array(const py::handle& object, const std::string& what) {
  if (!py::isinstance<py::array>(object)) {
    // Lists and tuples of numbers are read as float64; anything else is refused by numpy's own conversion.
    py::array converted;
    try {
      converted = py::array::ensure(object);
    } catch (const py::error_already_set&) {
    }
    if (!converted || converted.dtype().kind() == 'O' || converted.dtype().kind() == 'U') {
      throw InputError(what + ": expected an array of numbers");
    }
    if (converted.dtype().kind() == 'i' || converted.dtype().kind() == 'f') {
      return DoubleArray::ensure(converted);
    }
    throw InputError(what + ": expected an array of numbers");
  }
  const auto array = py::reinterpret_borrow<py::array>(object);
  require_dtype(array, py::dtype::of<double>(), what);
  return DoubleArray::ensure(array);
}

void require_finite(const double* values, py::ssize_t count, const std::string& what) {
  for (py::ssize_t i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) {
      throw InputError(what + ": element " + std::to_string(i) + " is not finite (" + std::to_string(values[i]) + ")");
    }
  }
}

Eigen::Vector3d vector3(const py::handle& object, const std::string& what) {
  const DoubleArray a = as_double_array(object, what);
  if (a.ndim() != 1 || a.shape(0) != 3) throw InputError(what + ": shape " + shape_text(a) + ", need (3,)");
  require_finite(a.data(), 3, what);
  return {a.data()[0], a.data()[1], a.data()[2]};
}

std::vector<double> vector_of(const py::handle& object, const std::string& what) {
  const DoubleArray a = as_double_array(object, what);
  if (a.ndim() != 1) throw InputError(what + ": shape " + shape_text(a) + ", need a 1-D array");
  require_finite(a.data(), a.size(), what);
  return {a.data(), a.data() + a.size()};
}

Eigen::Isometry3d pose_from(const py::handle& object, const std::string& what) {
  if (py::isinstance<Eigen::Isometry3d>(object)) return object.cast<const Eigen::Isometry3d&>();
  const DoubleArray a = as_double_array(object, what);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (a.ndim() == 1 && a.shape(0) == 7) {
    require_finite(a.data(), 7, what);
    const double* v = a.data();
    const auto q = io::unit_quaternion_xyzw(Eigen::Vector4d(v[3], v[4], v[5], v[6]));
    if (!q) {
      throw InputError(what + ": quaternion [qx, qy, qz, qw] has norm " +
                       std::to_string(Eigen::Vector4d(v[3], v[4], v[5], v[6]).norm()) + ", need 1");
    }
    X.linear() = q->toRotationMatrix();
    X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  } else if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    require_finite(a.data(), 16, what);
    X.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(a.data());
    if (X.matrix().row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
      throw InputError(what + ": the last row of a 4x4 pose must be [0, 0, 0, 1]");
    }
  } else {
    throw InputError(what + ": shape " + shape_text(a) + ", need (4, 4) or (7,) [x, y, z, qx, qy, qz, qw]");
  }
  // The library's rule for a rigid pose (finite, orthonormal within 1e-6).
  geometry::validate(geometry::PlacedShape{geometry::Sphere{1.0}, X, 0.0}, what);
  return X;
}

py::array_t<double> matrix_of(const Eigen::Isometry3d& pose) {
  py::array_t<double> out({4, 4});
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data()) = pose.matrix();
  return out;
}

py::array_t<double> array_of(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  std::copy(v.data(), v.data() + 3, out.mutable_data());
  return out;
}

}  // namespace veer::python

PYBIND11_MODULE(_veer, m) {
  namespace vp = veer::python;
  m.doc() = "veer: real-time obstacle avoidance for robot manipulators (the C++ library's Python bindings).";
  m.attr("__version__") = veer::kVersion;
  // veer's bad-input errors carry a message naming the source and the problem: ValueError with that message.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const veer::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  vp::bind_geometry(m);
  vp::bind_perception(m);
  vp::bind_robot(m);
  vp::bind_avoidance(m);
}
