#include "arguments.h"

namespace deltaseek::python {

namespace {

std::string type_name(py::handle object) {
    return py::str(py::type::handle_of(object).attr("__name__"));
}

}  // namespace

std::string shape_of(const py::array& array) {
    std::string text = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i) {
        if (i > 0) text += ", ";
        text += std::to_string(array.shape(i));
    }
    return text + (array.ndim() == 1 ? ",)" : ")");
}

DoubleArray real_array(py::handle object, const std::string& argument) {
    py::array array;
    if (py::isinstance<py::array>(object)) {
        array = py::reinterpret_borrow<py::array>(object);
    } else {
        try {
            array = py::module_::import("numpy").attr("asarray")(object);
        } catch (const py::error_already_set&) {
            throw ArgumentError(argument,
                                "a " + type_name(object) + ", not an array of numbers");
        }
    }
    const char kind = array.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
        throw ArgumentError(argument, "dtype " + std::string(py::str(array.dtype())) +
                                          " is not a real number type (float64, "
                                          "float32 or integer)");
    }
    DoubleArray converted = DoubleArray::ensure(array);
    if (!converted) {
        PyErr_Clear();
        throw ArgumentError(argument, "cannot be read as float64");
    }
    return converted;
}

PoseArray pose_array(const DoubleArray& array, std::optional<PoseLayout> layout,
                     CameraFrame frame, const std::string& argument) {
    const std::span<const double> values(array.data(),
                                         static_cast<std::size_t>(array.size()));
    if (layout) return {values, *layout, frame};
    const auto dim = [&](int i) { return array.shape(i); };
    if ((array.ndim() == 3 && dim(1) == 4 && dim(2) == 4) ||
        (array.ndim() == 2 && dim(0) == 4 && dim(1) == 4)) {
        return {values, PoseLayout::kMatrix4x4, frame};
    }
    if ((array.ndim() == 2 && dim(1) == 7) || (array.ndim() == 1 && dim(0) == 7)) {
        return {values, PoseLayout::kPositionQuaternion, frame};
    }
    throw ArgumentError(argument, "shape " + shape_of(array) +
                                      " is not (N, 4, 4), (N, 7), (4, 4) or (7,)");
}

std::optional<PoseLayout> layout_arg(py::handle object) {
    if (object.is_none()) return std::nullopt;
    return cast_arg<PoseLayout>(object, "layout", "a PoseLayout or None");
}

CameraFrame frame_arg(py::handle object) {
    if (py::isinstance<py::str>(object)) {
        return camera_frame_from_string(object.cast<std::string>());
    }
    return cast_arg<CameraFrame>(object, "frame", "'link', 'optical' or a CameraFrame");
}

Eigen::Vector2d xy_point(py::handle object, const std::string& argument) {
    const DoubleArray array = real_array(object, argument);
    if (array.ndim() != 1 || array.shape(0) != 2) {
        throw ArgumentError(argument, "shape " + shape_of(array) + " is not (2,)");
    }
    return {array.data()[0], array.data()[1]};
}

std::vector<Eigen::Vector2d> xy_points(py::handle object, const std::string& argument) {
    const DoubleArray array = real_array(object, argument);
    const bool one = array.ndim() == 1 && array.shape(0) == 2;
    if (!one && !(array.ndim() == 2 && array.shape(1) == 2)) {
        throw ArgumentError(argument, "shape " + shape_of(array) + " is not (N, 2)");
    }
    std::vector<Eigen::Vector2d> points(static_cast<std::size_t>(array.size() / 2));
    for (std::size_t i = 0; i < points.size(); ++i) {
        points[i] = {array.data()[2 * i], array.data()[2 * i + 1]};
    }
    return points;
}

Eigen::MatrixXd real_matrix(py::handle object, const std::string& argument) {
    const DoubleArray array = real_array(object, argument);
    if (array.ndim() != 2) {
        throw ArgumentError(argument,
                            "shape " + shape_of(array) + " is not (rows, cols)");
    }
    const auto rows = array.shape(0);
    const auto cols = array.shape(1);
    Eigen::MatrixXd matrix(rows, cols);
    for (py::ssize_t r = 0; r < rows; ++r) {
        for (py::ssize_t c = 0; c < cols; ++c) matrix(r, c) = array.data()[r * cols + c];
    }
    return matrix;
}

std::vector<std::string> id_list(py::handle object, const std::string& argument) {
    if (py::isinstance<py::str>(object) || py::isinstance<py::bytes>(object)) {
        throw ArgumentError(argument, "a " + type_name(object) +
                                          ", expected a sequence of ids (a list of str)");
    }
    if (!py::isinstance<py::sequence>(object) && !py::isinstance<py::array>(object)) {
        throw ArgumentError(argument, "a " + type_name(object) +
                                          ", expected a sequence of ids (a list of str)");
    }
    std::vector<std::string> ids;
    std::int64_t index = 0;
    for (const py::handle item : object) {
        if (!py::isinstance<py::str>(item)) {
            throw ArgumentError(argument, index,
                                "a " + type_name(item) + ", expected a str");
        }
        ids.push_back(item.cast<std::string>());
        ++index;
    }
    return ids;
}

}  // namespace deltaseek::python
