// Shared pieces of the Python module veer: numpy checks that name the argument and the problem, and
// the registration functions of each layer's bindings (one translation unit per layer).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "veer/geometry/shape.hpp"

namespace veer::python {

namespace py = pybind11;

/// A numpy array of float64 values, C-contiguous: the form every array argument is read in.
using DoubleArray = py::array_t<double, py::array::c_style>;

/// Throws veer::InputError "`what`: ..." unless `array` has dtype `dtype_name` (e.g. "float64").
void require_dtype(const py::array& array, const py::dtype& dtype, const std::string& what);

/// `object` as a C-contiguous float64 array: refuses other dtypes (no silent conversion of, say, a float32 or an
/// integer array) with veer::InputError naming `what`; a non-contiguous float64 array is copied.
[[nodiscard]] DoubleArray as_double_array(const py::handle& object, const std::string& what);

/// Throws veer::InputError naming `what` and the first non-finite element's index.
void require_finite(const double* values, py::ssize_t count, const std::string& what);

/// A vector of exactly 3 finite float64 values (a position or a direction), else veer::InputError naming `what`.
[[nodiscard]] Eigen::Vector3d vector3(const py::handle& object, const std::string& what);

/// Any finite float64 values of a 1-D array (e.g. q), else veer::InputError naming `what`.
[[nodiscard]] std::vector<double> vector_of(const py::handle& object, const std::string& what);

/// A rigid pose from a Pose, a 4x4 array or a 7-vector [x, y, z, qx, qy, qz, qw]; refuses non-finite values, a
/// quaternion off unit length or a rotation that is not orthonormal (veer::InputError naming `what`).
[[nodiscard]] Eigen::Isometry3d pose_from(const py::handle& object, const std::string& what);

/// `pose` as a new 4x4 float64 array.
[[nodiscard]] py::array_t<double> matrix_of(const Eigen::Isometry3d& pose);

/// `v` as a new 1-D float64 array of 3 values.
[[nodiscard]] py::array_t<double> array_of(const Eigen::Vector3d& v);

/// A read-only numpy view of `rows` x `cols` values at `data`, kept valid by `owner`.
template <class T>
[[nodiscard]] py::array view_of(const T* data, py::ssize_t rows, py::ssize_t cols, const py::handle& owner) {
  py::array array(py::dtype::of<T>(), {rows, cols},
                  {static_cast<py::ssize_t>(sizeof(T)) * cols, static_cast<py::ssize_t>(sizeof(T))}, data, owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return array;
}

/// A shape of the Python API: the library's shape variant behind veer.Shape and its subclasses.
struct ShapeHandle {
  geometry::Shape shape;
};

void bind_geometry(py::module_& m);
void bind_perception(py::module_& m);
void bind_robot(py::module_& m);
void bind_avoidance(py::module_& m);

}  // namespace veer::python
