#pragma once

// The Python module's arguments, read by hand instead of by pybind11's casters, so that
// every bad argument is a deltaseek.ArgumentError with a short message naming it (a
// failed cast would raise a TypeError that prints every argument of the call, whole
// arrays included). Call with the GIL held.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <deltaseek/core.h>

namespace deltaseek::python {

namespace py = pybind11;

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// `object` as a C-contiguous float64 array (read in place when it already is one).
// Real dtypes only: any float (float64, float32, float16) or integer dtype is
// converted; bool, complex, object, str and the like are refused ("poses: dtype
// complex128 is not a real number type (float64, float32 or integer)"), and so is what
// numpy cannot make an array of.
DoubleArray real_array(py::handle object, const std::string& argument);

// "(3, 5)", "(7,)".
std::string shape_of(const py::array& array);

// The poses of `array` without a copy: its layout from `layout`, else from its shape
// ((N, 4, 4) or (4, 4): matrices; (N, 7) or (7,): position + quaternion).
PoseArray pose_array(const DoubleArray& array, std::optional<PoseLayout> layout,
                     CameraFrame frame, const std::string& argument);

// A PoseLayout or None.
std::optional<PoseLayout> layout_arg(py::handle object);
// "link", "optical" or a CameraFrame.
CameraFrame frame_arg(py::handle object);
// A member of a bound enum or class T, or ArgumentError "ARGUMENT: a str, expected a
// TYPE".
template <class T>
T cast_arg(py::handle object, const std::string& argument, const std::string& type) {
    try {
        return object.cast<T>();
    } catch (const py::cast_error&) {
        throw ArgumentError(
            argument,
            "a " + std::string(py::str(py::type::handle_of(object).attr("__name__"))) +
                ", expected " + type);
    }
}

// One point (2,) or a list of them (N, 2), metres.
Eigen::Vector2d xy_point(py::handle object, const std::string& argument);
std::vector<Eigen::Vector2d> xy_points(py::handle object, const std::string& argument);
// A 2-D array of real numbers.
Eigen::MatrixXd real_matrix(py::handle object, const std::string& argument);
// A sequence of str (not one str): "elements: a str, expected a sequence of ids".
std::vector<std::string> id_list(py::handle object, const std::string& argument);

}  // namespace deltaseek::python
