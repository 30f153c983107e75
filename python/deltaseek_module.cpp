// deltaseek's Python module, deltaseek._core: the core.h facade (class Engine and its
// value types) with numpy arrays in and out (docs/python.md). Poses that are already
// C-contiguous float64 are read in place; results are moved into the arrays that
// return them or viewed where they lie, read-only, kept alive by their owner. The GIL is
// released around every engine call that does work.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <deltaseek/core.h>

#include "arguments.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace deltaseek::python {
namespace {

using Release = py::call_guard<py::gil_scoped_release>;

void make_read_only(py::array& array) {
    py::detail::array_proxy(array.ptr())->flags &=
        ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

// A read-only array over memory `owner` keeps alive (no copy).
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides, py::handle owner) {
    if (data == nullptr) {  // an empty vector: numpy would allocate for a null pointer
        py::array empty(py::dtype::of<T>(), std::move(shape));
        make_read_only(empty);
        return empty;
    }
    py::array array(py::dtype::of<T>(), std::move(shape), std::move(strides), data,
                    owner);
    make_read_only(array);
    return array;
}

// A column-major Eigen matrix viewed as (rows, cols), owned by `owner`.
template <class Matrix>
py::array matrix_view(const Matrix& matrix, py::handle owner) {
    using T = typename Matrix::Scalar;
    const auto t = static_cast<py::ssize_t>(sizeof(T));
    return view(matrix.data(), {matrix.rows(), matrix.cols()}, {t, t * matrix.rows()},
                owner);
}

// Moves `value` onto the heap and returns an array over it that frees it (no copy).
template <class Matrix>
py::array matrix_to_numpy(Matrix&& matrix) {
    using Owned = std::decay_t<Matrix>;
    using T = typename Owned::Scalar;
    auto* owned = new Owned(std::forward<Matrix>(matrix));
    const py::capsule free(owned, [](void* p) { delete static_cast<Owned*>(p); });
    const auto t = static_cast<py::ssize_t>(sizeof(T));
    return py::array(py::dtype::of<T>(), {owned->rows(), owned->cols()},
                     {t, t * owned->rows()}, owned->data(), free);
}

// (N, 2) over a vector of Eigen::Vector2d (two doubles each, no padding), owned by
// `owner`.
py::array xy_view(const std::vector<Eigen::Vector2d>& points, py::handle owner) {
    static_assert(sizeof(Eigen::Vector2d) == 2 * sizeof(double));
    return view(points.empty() ? nullptr : points.front().data(),
                {static_cast<py::ssize_t>(points.size()), 2},
                {sizeof(Eigen::Vector2d), sizeof(double)}, owner);
}

py::array_t<double> xy_array(const std::vector<Eigen::Vector2d>& points) {
    py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
    auto o = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < points.size(); ++i) {
        o(i, 0) = points[i].x();
        o(i, 1) = points[i].y();
    }
    return out;
}

// world_from_camera of each pose as (N, 4, 4), C order.
py::array_t<double> matrices_array(const std::vector<Eigen::Isometry3d>& poses) {
    const auto n = static_cast<py::ssize_t>(poses.size());
    py::array_t<double> out({n, py::ssize_t{4}, py::ssize_t{4}});
    double* o = out.mutable_data();
    for (const Eigen::Isometry3d& pose : poses) {
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) *o++ = pose.matrix()(r, c);
        }
    }
    return out;
}

py::array_t<double> camera_array(const std::vector<SensorPose>& poses) {
    std::vector<Eigen::Isometry3d> matrices;
    matrices.reserve(poses.size());
    for (const SensorPose& pose : poses) matrices.push_back(pose.world_from_camera);
    return matrices_array(matrices);
}

// `poses` written in `layout`, in an array of `shape` (the shape they came in).
py::array_t<double> poses_in_layout(const std::vector<Eigen::Isometry3d>& poses,
                                    PoseLayout layout, std::vector<py::ssize_t> shape) {
    py::array_t<double> out(shape);
    double* o = out.mutable_data();
    for (const Eigen::Isometry3d& pose : poses) {
        if (layout == PoseLayout::kMatrix4x4) {
            for (int r = 0; r < 4; ++r) {
                for (int c = 0; c < 4; ++c) *o++ = pose.matrix()(r, c);
            }
            continue;
        }
        const Eigen::Quaterniond q(pose.linear());
        const Eigen::Vector3d t = pose.translation();
        for (const double v : {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()}) *o++ = v;
    }
    return out;
}

// The poses `object` holds (read as read_poses() reads them, in `from`), converted by
// `convert` and returned in the layout and shape they came in.
template <class Convert>
py::array_t<double> convert_poses(py::handle object, py::handle layout_object,
                                  CameraFrame from, Convert convert) {
    const DoubleArray array = real_array(object, "poses");
    const PoseArray poses = pose_array(array, layout_arg(layout_object), from, "poses");
    std::vector<Eigen::Isometry3d> read;
    {
        py::gil_scoped_release release;
        read = convert(deltaseek::read_poses(poses, "poses"));
    }
    return poses_in_layout(
        read, poses.layout,
        std::vector<py::ssize_t>(array.shape(), array.shape() + array.ndim()));
}

template <class T, class F>
py::array_t<T> column_of(std::size_t size, F value) {
    py::array_t<T> out(static_cast<py::ssize_t>(size));
    T* o = out.mutable_data();
    for (std::size_t i = 0; i < size; ++i) o[i] = value(i);
    return out;
}

// The candidate poses as numpy arrays, built once per candidate_poses() call.
struct PoseSetArrays {
    py::array_t<double> chassis, wrist, positions, base_poses, viewpoint_xy;
    py::object start = py::none();
    py::array_t<int> chassis_base_pose, wrist_base_pose, wrist_posture, viewpoints,
        wrist_column;
    int start_position = -1;

    const py::array_t<double>& poses(Sensor sensor) const {
        return sensor == Sensor::kChassis ? chassis : wrist;
    }
};

// world_from_optical of (N, 4, 4) world_from_link matrices (exact: a signed
// permutation of the rotation's columns).
py::array_t<double> optical_array(const py::array_t<double>& link) {
    std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(link.shape(0)));
    for (std::size_t i = 0; i < poses.size(); ++i) {
        Eigen::Matrix4d m;
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) m(r, c) = link.at(i, r, c);
        }
        poses[i] = to_optical(Eigen::Isometry3d(m));
    }
    return matrices_array(poses);
}

PoseSetArrays pose_set_arrays(const PoseSet& set) {
    PoseSetArrays out;
    out.chassis = camera_array(set.chassis);
    out.wrist = camera_array(set.wrist);
    out.positions = xy_array(set.candidates.positions);
    const CandidateSet& candidates = set.candidates;
    out.base_poses = py::array_t<double>(
        {static_cast<py::ssize_t>(candidates.base_pose_count()), py::ssize_t{3}});
    auto b = out.base_poses.mutable_unchecked<2>();
    for (std::int64_t i = 0; i < candidates.base_pose_count(); ++i) {
        const BasePose base = candidates.base_pose(i);
        b(i, 0) = base.xy.x();
        b(i, 1) = base.xy.y();
        b(i, 2) = base.yaw;
    }
    out.viewpoint_xy = xy_array(set.viewpoint_xy());
    out.chassis_base_pose = column_of<int>(
        set.chassis.size(), [&](std::size_t i) { return set.chassis[i].base_pose; });
    out.wrist_base_pose = column_of<int>(
        set.wrist.size(), [&](std::size_t i) { return set.wrist[i].base_pose; });
    out.wrist_posture = column_of<int>(
        set.wrist.size(), [&](std::size_t i) { return set.wrist[i].posture; });
    out.viewpoints = py::array_t<int>(
        {static_cast<py::ssize_t>(set.viewpoints.size()), py::ssize_t{2}});
    auto v = out.viewpoints.mutable_unchecked<2>();
    for (std::size_t i = 0; i < set.viewpoints.size(); ++i) {
        v(i, 0) = set.viewpoints[i].base_pose;
        v(i, 1) = set.viewpoints[i].posture;
    }
    out.wrist_column = column_of<int>(set.wrist_column.size(),
                                      [&](std::size_t i) { return set.wrist_column[i]; });
    out.start_position = set.candidates.start_position;
    if (out.start_position >= 0) {
        const Eigen::Vector2d start = set.candidates.start();
        py::array_t<double> xy(2);
        xy.mutable_at(0) = start.x();
        xy.mutable_at(1) = start.y();
        out.start = std::move(xy);
    }
    return out;
}

void bind_errors(py::module_& m) {
    static py::exception<ArgumentError> argument_error(m, "ArgumentError",
                                                       PyExc_ValueError);
    static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
    argument_error.doc() =
        "A bad argument of a call (subclass of ValueError). str() reads "
        "'poses[17]: non-finite translation'; .argument is the argument's name, .index "
        "the element's index (None for a whole argument), .message the rest.";
    input_error.doc() =
        "Bad input in a file (a scene, manifest, scenario or robot; subclass of "
        "ValueError). str() reads 'FILE:LINE: message'; .file, .line (0 when unknown) "
        "and .message hold its parts.";
    py::register_exception_translator([](std::exception_ptr error) {
        try {
            if (error) std::rethrow_exception(error);
        } catch (const ArgumentError& e) {
            py::object value = py::handle(argument_error.ptr())(e.what());
            value.attr("argument") = e.argument();
            value.attr("index") =
                e.index() < 0 ? py::object(py::none()) : py::int_(e.index());
            value.attr("message") = e.message();
            PyErr_SetObject(argument_error.ptr(), value.ptr());
        } catch (const InputError& e) {
            py::object value = py::handle(input_error.ptr())(e.what());
            value.attr("file") = e.file();
            value.attr("line") = e.line();
            value.attr("message") = e.message();
            PyErr_SetObject(input_error.ptr(), value.ptr());
        }
    });
}

void bind_enums(py::module_& m) {
    py::enum_<PoseLayout>(m, "PoseLayout",
                          "How an array holds camera poses (world_from_camera, metres).")
        .value("MATRIX_4X4", PoseLayout::kMatrix4x4,
               "16 values a pose: a 4 x 4 homogeneous matrix, row-major ((N, 4, 4) in C "
               "order); last row 0 0 0 1, rotation orthonormal")
        .value("POSITION_QUATERNION", PoseLayout::kPositionQuaternion,
               "7 values a pose: x y z qx qy qz qw (scalar last, as ROS and SciPy); "
               "unit quaternion within UNIT_QUATERNION_TOLERANCE, normalised");
    py::enum_<CameraFrame>(m, "CameraFrame",
                           "The camera body frame of a pose (docs/frames.md); every "
                           "frame= argument also takes 'link' or 'optical'.")
        .value("LINK", CameraFrame::kLink,
               "ROS *_link (REP 103): +x optical axis (forward), +y left, +z up; the "
               "engine's own frame")
        .value("OPTICAL", CameraFrame::kOptical,
               "ROS *_optical_frame, OpenCV, Open3D: +z optical axis, +x right, +y "
               "down");
    py::enum_<Sensor>(m, "Sensor", "A camera of the robot.")
        .value("CHASSIS", Sensor::kChassis, "the fixed chassis camera")
        .value("WRIST", Sensor::kWrist, "the eye-in-hand camera on the arm's flange");
    py::enum_<TravelModel>(m, "TravelModel",
                           "How a planner measures travel between base positions.")
        .value("GRID", TravelModel::kGrid,
               "drivable distance around the nominal obstacles (occupancy grid)")
        .value("EUCLIDEAN", TravelModel::kEuclidean, "straight line");
    py::enum_<PlanStatus>(
        m, "PlanStatus",
        "Why a route has the stations it has (an outcome, not an error).")
        .value("PLANNED", PlanStatus::kPlanned, "at least one station")
        .value("START_UNREACHABLE", PlanStatus::kStartUnreachable,
               "no site can be reached from the start")
        .value("NOTHING_AFFORDABLE", PlanStatus::kNothingAffordable,
               "sites are reachable, none within the budget")
        .value("NOTHING_TO_GAIN", PlanStatus::kNothingToGain,
               "affordable sites exist, none adds anything");
    py::enum_<Configuration>(m, "Configuration",
                             "Which cameras a route may use (docs/model.md section 7).")
        .value("CHASSIS", Configuration::kChassis, "the chassis camera only")
        .value("WRIST", Configuration::kWrist, "the wrist camera only")
        .value("BOTH", Configuration::kBoth, "both cameras at every station");
}

void bind_options(py::module_& m) {
    const OccupancyGridOptions grid;
    py::class_<OccupancyGridOptions>(
        m, "OccupancyGridOptions",
        "The drivable-distance grid (docs/model.md section 6). Metres.")
        .def(py::init([](double resolution, double margin, double inflation) {
                 return OccupancyGridOptions{resolution, margin, inflation};
             }),
             py::kw_only(), "resolution"_a = grid.resolution, "margin"_a = grid.margin,
             "inflation"_a = grid.inflation)
        .def_readwrite("resolution", &OccupancyGridOptions::resolution,
                       "cell pitch, metres")
        .def_readwrite("margin", &OccupancyGridOptions::margin,
                       "grown around the elements' floor extents, metres")
        .def_readwrite("inflation", &OccupancyGridOptions::inflation,
                       "obstacle inflation, metres (the engine uses the robot's "
                       "circumscribed radius)");

    const DrivableDistanceOptions distance;
    py::class_<DrivableDistanceOptions>(
        m, "DrivableDistanceOptions", "Locating points on the grid, and the field cache.")
        .def(py::init([](double snap_radius, std::size_t cache_bytes) {
                 return DrivableDistanceOptions{snap_radius, cache_bytes};
             }),
             py::kw_only(), "snap_radius"_a = distance.snap_radius,
             "cache_bytes"_a = distance.cache_bytes)
        .def_readwrite("snap_radius", &DrivableDistanceOptions::snap_radius,
                       "metres from a point to the free cell it may snap to")
        .def_readwrite("cache_bytes", &DrivableDistanceOptions::cache_bytes,
                       "bytes of distance fields kept; the oldest go first");

    const EngineOptions engine;
    py::class_<EngineOptions>(
        m, "EngineOptions",
        "How an Engine is built. The defaults give the paper's model (docs/model.md).")
        .def(py::init([](int threads, std::string camera, double spacing, int yaws,
                         std::optional<OccupancyGridOptions> grid,
                         std::optional<DrivableDistanceOptions> distance) {
                 EngineOptions options;
                 options.threads = threads;
                 options.camera = std::move(camera);
                 options.spacing = spacing;
                 options.yaws = yaws;
                 if (grid) options.grid = *grid;
                 if (distance) options.distance = *distance;
                 return options;
             }),
             py::kw_only(), "threads"_a = engine.threads, "camera"_a = engine.camera,
             "spacing"_a = engine.spacing, "yaws"_a = engine.yaws, "grid"_a = py::none(),
             "distance"_a = py::none())
        .def_readwrite("threads", &EngineOptions::threads,
                       "kernel threads per scoring call (>= 1)")
        .def_readwrite("camera", &EngineOptions::camera, "a camera preset of the robot")
        .def_readwrite("spacing", &EngineOptions::spacing, "candidate grid step, metres")
        .def_readwrite("yaws", &EngineOptions::yaws, "candidate headings per position")
        .def_readwrite("grid", &EngineOptions::grid, "the drivable-distance grid")
        .def_readwrite("distance", &EngineOptions::distance,
                       "snap radius and distance-field cache");

    const RouteOptions route;
    py::class_<RouteOptions>(m, "RouteOptions",
                             "The greedy planner's model (docs/model.md section 7).")
        .def(py::init([](double budget, double min_gain, double min_step, double prior,
                         double v_min, double v_span) {
                 return RouteOptions{budget, min_gain, min_step, prior, v_min, v_span};
             }),
             py::kw_only(), "budget"_a = route.budget, "min_gain"_a = route.min_gain,
             "min_step"_a = route.min_step, "prior"_a = route.prior,
             "v_min"_a = route.v_min, "v_span"_a = route.v_span)
        .def_readwrite("budget", &RouteOptions::budget,
                       "metres of driving (PlanOptions.budget overrides it)")
        .def_readwrite("min_gain", &RouteOptions::min_gain,
                       "bits; a viewpoint below this is not eligible")
        .def_readwrite("min_step", &RouteOptions::min_step,
                       "metres; floor of the step in gain / step")
        .def_readwrite("prior", &RouteOptions::prior, "change prior per element")
        .def_readwrite("v_min", &RouteOptions::v_min,
                       "resolution = clip((V - v_min) / v_span, 0, 1)")
        .def_readwrite("v_span", &RouteOptions::v_span, "see v_min");

    const PlanOptions plan;
    py::class_<PlanOptions>(m, "PlanOptions", "What Engine.plan_route() plans.")
        .def(py::init([](std::string planner, Configuration configuration,
                         TravelModel distance, py::object start,
                         std::optional<double> budget, std::optional<RouteOptions> route,
                         std::map<std::string, double> parameters) {
                 PlanOptions options;
                 options.planner = std::move(planner);
                 options.configuration = configuration;
                 options.distance = distance;
                 if (!start.is_none()) options.start = xy_point(start, "start");
                 options.budget = budget;
                 if (route) options.route = *route;
                 options.parameters = std::move(parameters);
                 return options;
             }),
             py::kw_only(), "planner"_a = plan.planner,
             "configuration"_a = plan.configuration, "distance"_a = plan.distance,
             "start"_a = py::none(), "budget"_a = py::none(), "route"_a = py::none(),
             "parameters"_a = std::map<std::string, double>{})
        .def_readwrite("planner", &PlanOptions::planner, "a name of Engine.planners()")
        .def_readwrite("configuration", &PlanOptions::configuration,
                       "the cameras the route may use")
        .def_readwrite("distance", &PlanOptions::distance,
                       "drivable (GRID) or straight-line (EUCLIDEAN) travel")
        .def_readwrite(
            "parameters", &PlanOptions::parameters,
            "any planner's parameters by name (applied last), dict[str, float]")
        .def_property(
            "start", [](const PlanOptions& options) { return options.start; },
            [](PlanOptions& options, py::object start) {
                if (start.is_none()) {
                    options.start.reset();
                } else {
                    options.start = xy_point(start, "start");
                }
            },
            "start xy (2,), world frame, metres; None: the scene's start")
        .def_readwrite("budget", &PlanOptions::budget,
                       "metres of driving; None: the scene's budget")
        .def_readwrite("route", &PlanOptions::route,
                       "prior, gain floor, ramp (its budget is not read)");
}

void bind_results(py::module_& m) {
    py::class_<EvidenceCounts>(
        m, "EvidenceCounts",
        "Exact evidence of each change or element (rows) from each pose (columns): "
        "visible samples and samples in all. V = visible / total; admissible when "
        "20 * visible >= total (docs/model.md section 5).")
        .def_property_readonly(
            "visible",
            [](py::object self) {
                return matrix_view(self.cast<const EvidenceCounts&>().visible, self);
            },
            "visible samples, int32 (changes, poses), read-only view")
        .def_property_readonly(
            "total",
            [](py::object self) {
                return matrix_view(self.cast<const EvidenceCounts&>().total, self);
            },
            "samples in all, int32 (changes, poses), read-only view; 0 only for a "
            "change with no target")
        .def_property_readonly("changes", &EvidenceCounts::changes, "rows")
        .def_property_readonly("poses", &EvidenceCounts::poses, "columns")
        .def(
            "visibility",
            [](const EvidenceCounts& counts) {
                return matrix_to_numpy(counts.visibility());
            },
            "V = visible / total (0 where total is 0), float64 (changes, poses)")
        .def(
            "visibility",
            [](const EvidenceCounts& counts, std::int64_t change, std::int64_t pose) {
                return counts.visibility(change, pose);
            },
            "change"_a, "pose"_a,
            "V of one change from one pose; ArgumentError 'pose: 99999 is out of range "
            "[0, 240)' for an index outside the matrix")
        .def(
            "admissible",
            [](const EvidenceCounts& counts) {
                Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic> out(counts.changes(),
                                                                        counts.poses());
                for (int p = 0; p < counts.poses(); ++p) {
                    for (int c = 0; c < counts.changes(); ++c)
                        out(c, p) = counts.admissible(c, p);
                }
                return matrix_to_numpy(std::move(out));
            },
            "20 * visible >= total and total > 0, bool (changes, poses)")
        .def(
            "admissible",
            [](const EvidenceCounts& counts, std::int64_t change, std::int64_t pose) {
                return counts.admissible(change, pose);
            },
            "change"_a, "pose"_a,
            "whether one change is admissibly seen from one pose; ArgumentError for an "
            "index outside the matrix")
        .def("__repr__", [](const EvidenceCounts& counts) {
            return "<deltaseek.EvidenceCounts " + std::to_string(counts.changes()) +
                   " x " + std::to_string(counts.poses()) + ">";
        });

    py::class_<PoseSetArrays>(
        m, "PoseSet",
        "The candidate sensor poses of a scene (docs/model.md sections 4 and 7). Camera "
        "poses are world_from_camera, (N, 4, 4) float64, C order, metres; camera body "
        "frame: the link frame, +x optical axis, +y left, +z up (poses(sensor, "
        "frame='optical') for the optical frame, docs/frames.md).")
        .def_readonly("chassis", &PoseSetArrays::chassis,
                      "chassis camera poses, (B, 4, 4): column b is base pose b")
        .def_readonly("wrist", &PoseSetArrays::wrist,
                      "wrist camera poses, (W, 4, 4): base pose x posture, too-low "
                      "cameras left out")
        .def_readonly("chassis_base_pose", &PoseSetArrays::chassis_base_pose,
                      "base pose of each chassis pose, int32 (B,)")
        .def_readonly("wrist_base_pose", &PoseSetArrays::wrist_base_pose,
                      "base pose of each wrist pose, int32 (W,)")
        .def_readonly("wrist_posture", &PoseSetArrays::wrist_posture,
                      "posture (Engine.postures) of each wrist pose, int32 (W,)")
        .def_readonly("positions", &PoseSetArrays::positions,
                      "candidate base positions xy, (P, 2), metres")
        .def_readonly("base_poses", &PoseSetArrays::base_poses,
                      "candidate base poses x y yaw, (B, 3), metres and radians")
        .def_readonly("viewpoints", &PoseSetArrays::viewpoints,
                      "route viewpoints (base pose, posture), int32 (V, 2)")
        .def_readonly("viewpoint_xy", &PoseSetArrays::viewpoint_xy,
                      "base position of each viewpoint, (V, 2), metres")
        .def_readonly("wrist_column", &PoseSetArrays::wrist_column,
                      "per viewpoint its row of `wrist`, or -1, int32 (V,)")
        .def_readonly("start_position", &PoseSetArrays::start_position,
                      "index into positions of the start; -1 when none")
        .def_readonly("start", &PoseSetArrays::start,
                      "the start xy, (2,), metres; None when none")
        .def(
            "poses",
            [](const PoseSetArrays& set, py::object sensor, py::object frame) {
                const auto which = cast_arg<Sensor>(sensor, "sensor", "a Sensor");
                if (frame_arg(frame) == CameraFrame::kLink) return set.poses(which);
                return optical_array(set.poses(which));
            },
            "sensor"_a, "frame"_a = "link",
            "chassis or wrist camera poses, world_from_camera (N, 4, 4) float64, in the "
            "link frame (the arrays `chassis` and `wrist`) or, for frame='optical', a "
            "new array of world_from_optical (docs/frames.md)")
        .def(
            "column",
            [](const PoseSetArrays& set, Sensor sensor, std::int64_t viewpoint) {
                check_index("viewpoint", viewpoint, set.viewpoints.shape(0));
                const int base = set.viewpoints.at(viewpoint, 0);
                return sensor == Sensor::kChassis ? base : set.wrist_column.at(viewpoint);
            },
            "sensor"_a, "viewpoint"_a,
            "the row of poses(sensor) viewpoint uses; -1 when it has none. "
            "ArgumentError 'viewpoint: 960 is out of range [0, 960)'");

    py::class_<CameraIntrinsics>(m, "CameraIntrinsics",
                                 "A pinhole camera (docs/model.md section 3): radians, "
                                 "metres; far is the axial cutoff along +x.")
        .def_readonly("hfov", &CameraIntrinsics::hfov,
                      "horizontal field of view, radians")
        .def_readonly("aspect", &CameraIntrinsics::aspect, "width / height")
        .def_readonly("near", &CameraIntrinsics::near, "near plane, metres")
        .def_readonly("far", &CameraIntrinsics::far, "axial far cutoff, metres")
        .def("tan_half_hfov", &CameraIntrinsics::tan_half_hfov, "tan(hfov / 2)")
        .def("tan_half_vfov", &CameraIntrinsics::tan_half_vfov,
             "tan_half_hfov() / aspect");

    py::class_<CameraEnvelope>(m, "CameraEnvelope",
                               "The highest world z a camera sees at its far cutoff.")
        .def_readonly("name", &CameraEnvelope::name, "'chassis' or the wrist posture")
        .def_readonly("height", &CameraEnvelope::height,
                      "camera centre above the floor, m")
        .def_readonly("pitch", &CameraEnvelope::pitch,
                      "optical axis below the horizon, rad")
        .def_readonly("tan_half", &CameraEnvelope::tan_half,
                      "half-angle tangent of the image axis nearest vertical")
        .def_readonly("reach", &CameraEnvelope::reach, "closed-form reach, metres")
        .def_readonly("numeric_reach", &CameraEnvelope::numeric_reach,
                      "max z over samples of the far-plane edges, metres");
    py::class_<HeightChange>(m, "HeightChange", "A change by the height of its element.")
        .def_readonly("id", &HeightChange::id, "the change id")
        .def_readonly("bottom", &HeightChange::bottom, "lowest z of its box, metres")
        .def_readonly("above_chassis", &HeightChange::above_chassis,
                      "bottom - chassis reach, metres");
    py::class_<EnvelopeReport>(m, "EnvelopeReport",
                               "The vertical envelope of both cameras (docs/model.md "
                               "section 8). Metres.")
        .def_readonly("far", &EnvelopeReport::far,
                      "the camera's axial far cutoff, metres")
        .def_readonly("ceiling", &EnvelopeReport::ceiling,
                      "lowest underside of the ceiling elements; None when none")
        .def_readonly("chassis", &EnvelopeReport::chassis, "the chassis camera")
        .def_readonly("wrist", &EnvelopeReport::wrist, "one per posture")
        .def_readonly("wrist_reach", &EnvelopeReport::wrist_reach, "max over postures")
        .def_readonly(
            "band", &EnvelopeReport::band,
            "ceiling - chassis reach: seen by the wrist only; None without ceiling")
        .def_readonly("numeric_max_error", &EnvelopeReport::numeric_max_error,
                      "max |reach - numeric_reach|")
        .def_readonly("height_changes", &EnvelopeReport::height_changes,
                      "the height-class changes of the scenario");

    py::class_<DistanceField>(m, "DistanceField",
                              "The drivable distance from a source to every grid cell.")
        .def_readonly("origin", &DistanceField::origin, "centre of cell (0, 0), (2,)")
        .def_readonly("resolution", &DistanceField::resolution, "cell pitch, metres")
        .def_readonly("rows", &DistanceField::rows, "cells along world y")
        .def_readonly("cols", &DistanceField::cols, "cells along world x")
        .def_readonly("source", &DistanceField::source, "the query point, (2,)")
        .def_readonly("snap", &DistanceField::snap,
                      "metres from the query point to the cell driving starts in")
        .def_property_readonly(
            "metres",
            [](py::object self) {
                const auto& field = self.cast<const DistanceField&>();
                return view(field.metres ? field.metres->data() : nullptr,
                            {field.rows, field.cols},
                            {static_cast<py::ssize_t>(sizeof(double)) * field.cols,
                             sizeof(double)},
                            self);
            },
            "float64 (rows, cols), read-only view (of the engine's field cache): metres "
            "from the cell driving starts in (add snap for the query point), +inf at "
            "occupied and unreachable cells. Cell (row, col) has its centre at origin + "
            "(col, row) * resolution");

    py::class_<DrivenPath>(m, "DrivenPath",
                           "The shortest drivable path between two points "
                           "(docs/paths.md, 'The driven path').")
        .def_property_readonly(
            "points",
            [](py::object self) {
                return xy_view(self.cast<const DrivenPath&>().points, self);
            },
            "(N, 2) float64, world xy, metres: from, the cell centres, to")
        .def_property_readonly(
            "charged",
            [](py::object self) {
                const auto& path = self.cast<const DrivenPath&>();
                return view(path.charged.data(),
                            {static_cast<py::ssize_t>(path.charged.size())},
                            {sizeof(double)}, self);
            },
            "(N,) float64: charged metres from points[0] to points[i]")
        .def_readonly("length", &DrivenPath::length,
                      "the drivable distance Engine.distance() gives, metres")
        .def_readonly("unpaid_offsets", &DrivenPath::unpaid_offsets,
                      "in-cell offsets of the raw endpoints that length does not pay")
        .def("geometric_length", &DrivenPath::geometric_length,
             "sum of |points[i + 1] - points[i]|, metres");

    py::class_<RouteStation>(m, "RouteStation", "A stop of a planned route.")
        .def_readonly("viewpoint", &RouteStation::viewpoint,
                      "column of the planner's visibility (a viewpoint index)")
        .def_readonly("step", &RouteStation::step,
                      "drivable metres from the previous station (first: the start)")
        .def_readonly("cumulative", &RouteStation::cumulative,
                      "drivable metres from the first station")
        .def_readonly("gain", &RouteStation::gain, "bits of expected information");
    py::class_<RouteResult>(m, "RouteResult", "Stations and the budget they use.")
        .def_readonly("stations", &RouteResult::stations, "in visiting order")
        .def_readonly("budget_used", &RouteResult::budget_used,
                      "metres, the drive from the start included")
        .def_readonly("unreachable_viewpoints", &RouteResult::unreachable_viewpoints,
                      "viewpoints with no drivable distance from the start, ascending");
    py::class_<PlannedRoute>(m, "PlannedRoute", "A planned route and what it cost.")
        .def_readonly("planner", &PlannedRoute::planner, "the planner's name")
        .def_readonly("configuration", &PlannedRoute::configuration,
                      "the cameras the route uses")
        .def_readonly("distance", &PlannedRoute::distance, "the travel model used")
        .def_readonly("status", &PlannedRoute::status,
                      "PLANNED, or why there is no station")
        .def_readonly("info", &PlannedRoute::info,
                      "planner-specific figures, dict[str, float] (a copy)")
        .def_readonly("route", &PlannedRoute::route,
                      "stations (viewpoint indices) and budget used")
        .def_readonly("legs", &PlannedRoute::legs,
                      "legs[i] ends at station i; empty for EUCLIDEAN")
        .def_property_readonly(
            "station_xy",
            [](py::object self) {
                return xy_view(self.cast<const PlannedRoute&>().station_xy, self);
            },
            "(K, 2) float64, metres: the base position of each station");

    py::class_<TravelCosts>(
        m, "TravelCosts",
        "Travel costs between the candidate positions (the sites) and "
        "from any point to them, metres, +inf where no path exists; "
        "rows built on first use and kept.")
        .def_property_readonly("model", &TravelCosts::model, "GRID or EUCLIDEAN")
        .def_property_readonly(
            "sites",
            [](py::object self) {
                return xy_view(self.cast<const TravelCosts&>().sites(), self);
            },
            "(S, 2) float64, metres, read-only view: the distinct base positions of the "
            "viewpoints in first-appearance order")
        .def_property_readonly("size", &TravelCosts::size, "S, the number of sites")
        .def(
            "from_site",
            [](const TravelCosts& costs, std::int64_t from) {
                check_index("from_site", from, costs.size());
                using Row = std::shared_ptr<const std::vector<double>>;
                Row row;
                {
                    py::gil_scoped_release release;
                    row = costs.from_site(from);
                }
                auto* owned = new Row(std::move(row));
                const py::capsule free(owned,
                                       [](void* p) { delete static_cast<Row*>(p); });
                py::array out(py::dtype::of<double>(),
                              {static_cast<py::ssize_t>((*owned)->size())},
                              {sizeof(double)}, (*owned)->data(), free);
                make_read_only(out);
                return out;
            },
            "from_site"_a,
            "costs from site `from_site` to every site, (S,) float64, read-only view of "
            "the kept row; ArgumentError 'from_site: 5 is out of range [0, 3)'")
        .def(
            "from_point",
            [](const TravelCosts& costs, py::object from_xy) {
                const Eigen::Vector2d from = xy_point(from_xy, "from_xy");
                if (!from.allFinite()) throw ArgumentError("from_xy", "not finite");
                std::vector<double> row;
                {
                    py::gil_scoped_release release;
                    row = costs.from_point(from);
                }
                return column_of<double>(row.size(),
                                         [&](std::size_t i) { return row[i]; });
            },
            "from_xy"_a, "costs from any point to every site, (S,) float64")
        .def("precompute", &TravelCosts::precompute, "threads"_a = 1, Release(),
             "builds every row now, with `threads` threads, instead of on first use");

    py::class_<OccupancyGrid>(
        m, "OccupancyGrid",
        "The 2-D occupancy grid of the nominal scene (docs/model.md "
        "section 6). Cell (row, col) has its centre at origin + "
        "(col, row) * resolution.")
        .def_property_readonly("rows", &OccupancyGrid::rows, "cells along world y")
        .def_property_readonly("cols", &OccupancyGrid::cols, "cells along world x")
        .def_property_readonly("resolution", &OccupancyGrid::resolution, "metres")
        .def_property_readonly("inflation", &OccupancyGrid::inflation, "metres")
        .def_property_readonly("origin", &OccupancyGrid::origin, "(2,), metres")
        .def_property_readonly(
            "occupied",
            [](const OccupancyGrid& grid) {
                py::array_t<bool> out({grid.rows(), grid.cols()});
                auto o = out.mutable_unchecked<2>();
                for (int r = 0; r < grid.rows(); ++r) {
                    for (int c = 0; c < grid.cols(); ++c)
                        o(r, c) = grid.is_occupied({r, c});
                }
                return out;
            },
            "bool (rows, cols), a copy")
        .def("occupied_count", &OccupancyGrid::occupied_count,
             "occupied cells in the grid")
        .def(
            "cell_centre",
            [](const OccupancyGrid& grid, std::int64_t row, std::int64_t col) {
                // origin + (col, row) * resolution, for any cell (outside the grid too).
                return Eigen::Vector2d(
                    grid.origin() +
                    Eigen::Vector2d(static_cast<double>(col), static_cast<double>(row)) *
                        grid.resolution());
            },
            "row"_a, "col"_a,
            "world xy of a cell's centre, (2,): origin + (col, row) * resolution, for "
            "any cell, inside the grid or not")
        .def(
            "nearest_cell",
            [](const OccupancyGrid& grid, py::object xy_object) {
                const Eigen::Vector2d xy = xy_point(xy_object, "xy");
                if (!xy.allFinite()) throw ArgumentError("xy", "not finite");
                const GridCell cell = grid.nearest_cell(xy);
                return py::make_tuple(cell.row, cell.col);
            },
            "xy"_a, "(row, col) of the cell whose centre is nearest; may lie outside")
        .def(
            "is_occupied",
            [](const OccupancyGrid& grid, std::int64_t row, std::int64_t col) {
                const bool inside =
                    row >= 0 && row < grid.rows() && col >= 0 && col < grid.cols();
                return !inside ||
                       grid.is_occupied({static_cast<int>(row), static_cast<int>(col)});
            },
            "row"_a, "col"_a, "cells outside the grid count as occupied");
}

void bind_engine(py::module_& m) {
    py::class_<Engine>(
        m, "Engine",
        "A scene with its changes and a robot, ready to score: build once, "
        "query often. Units: metres and radians, world frame. Every method "
        "is thread-safe and releases the GIL while it works.")
        .def_static(
            "from_scene_folder",
            [](const std::string& dir, const std::string& robot,
               const EngineOptions& options) {
                return Engine::from_scene_folder(dir, robot, options);
            },
            "dir"_a, "robot"_a = "", "options"_a = EngineOptions{}, Release(),
            "A scene folder (dir/scene.yaml) and its robot; `robot` (a robot YAML path) "
            "overrides the folder's. InputError on bad files.")
        .def_static(
            "from_files",
            [](const std::string& manifest, const std::string& scenario,
               const std::string& robot, const EngineOptions& options) {
                return Engine::from_files(manifest, scenario, robot, options);
            },
            "manifest"_a, "scenario"_a = "", "robot"_a = "",
            "options"_a = EngineOptions{}, Release(),
            "A manifest and a scenario ('' for none); robot '' is the shipped robot.")
        .def_property_readonly(
            "options", [](const Engine& e) { return e.options(); },
            "the EngineOptions it was built with (a copy)")
        .def_property_readonly(
            "camera", [](const Engine& e) { return e.camera(); },
            "the camera preset EngineOptions.camera names (a copy)")
        .def_property_readonly(
            "change_ids", &Engine::change_ids,
            "change ids in scenario order: the rows of score_changes()")
        .def_property_readonly("element_ids", &Engine::element_ids,
                               "element ids of the actual scene, scene order")
        .def_property_readonly(
            "scene_name", [](const Engine& e) { return e.bundle().name; },
            "the scene's name")
        .def_property_readonly(
            "start", [](const Engine& e) { return e.bundle().defaults.start; },
            "the scene's start xy, (2,), or None")
        .def_property_readonly(
            "budget", [](const Engine& e) { return e.bundle().defaults.budget; },
            "the scene's route budget, metres")
        .def_property_readonly(
            "robot_name", [](const Engine& e) { return e.robot().name; },
            "the robot's name")
        .def_property_readonly(
            "postures",
            [](const Engine& e) {
                std::vector<std::string> names;
                for (const Posture& posture : e.robot().postures)
                    names.push_back(posture.name);
                return names;
            },
            "the arm's inspection postures, in route order")
        .def(
            "score_changes",
            [](const Engine& e, py::object poses, py::object layout, py::object frame) {
                const DoubleArray values = real_array(poses, "poses");
                const PoseArray array =
                    pose_array(values, layout_arg(layout), frame_arg(frame), "poses");
                py::gil_scoped_release release;
                return e.score_changes(array);
            },
            "poses"_a, "layout"_a = py::none(), "frame"_a = "link",
            "Exact evidence of every change (rows, change_ids order) from every camera "
            "pose (columns). "
            "poses: world_from_camera as (N, 4, 4) or (4, 4), or x y z qx qy qz qw as "
            "(N, 7) or (7,), float64 or float32 (integers converted; bool, complex and "
            "object arrays refused); C-contiguous float64 is read without a copy. "
            "layout: read a flat array this way instead of by shape. frame: the camera "
            "body frame of the poses, 'link' (+x optical axis, +y left, +z up; the "
            "default) or 'optical' (+z optical axis, +x right, +y down: OpenCV, Open3D), "
            "docs/frames.md. "
            "ArgumentError naming the pose: 'poses[17]: non-finite translation'.")
        .def(
            "score_elements",
            [](const Engine& e, py::object elements, py::object poses, py::object layout,
               py::object frame) {
                const std::vector<std::string> ids = id_list(elements, "elements");
                const DoubleArray values = real_array(poses, "poses");
                const PoseArray array =
                    pose_array(values, layout_arg(layout), frame_arg(frame), "poses");
                py::gil_scoped_release release;
                return e.score_elements(ids, array);
            },
            "elements"_a, "poses"_a, "layout"_a = py::none(), "frame"_a = "link",
            "The same for elements of the actual scene by id (rows, in the order given), "
            "each as its own target, itself left out of the occluders. elements: a "
            "list of str; poses, layout and frame as for score_changes().")
        .def(
            "candidate_poses",
            [](const Engine& e) {
                const PoseSet* set = nullptr;
                {
                    py::gil_scoped_release release;
                    set = &e.candidate_poses();
                }
                return pose_set_arrays(*set);
            },
            "The candidate sensor poses of the scene (built once; arrays made at each "
            "call).")
        .def("envelope", &Engine::envelope, py::return_value_policy::reference_internal,
             Release(), "The vertical envelope of both cameras over this scene.")
        .def(
            "distance",
            [](const Engine& e, py::object from_xy, py::object to_xy) {
                const Eigen::Vector2d from = xy_point(from_xy, "from_xy");
                const Eigen::Vector2d to = xy_point(to_xy, "to_xy");
                py::gil_scoped_release release;
                return e.distance(from, to);
            },
            "from_xy"_a, "to_xy"_a,
            "Drivable distance around the nominal scene's obstacles, metres; None when "
            "no path exists or a point is farther than the snap radius from every free "
            "cell.")
        .def(
            "distances",
            [](const Engine& e, py::object from_xy, py::object to) {
                const Eigen::Vector2d from = xy_point(from_xy, "from_xy");
                const std::vector<Eigen::Vector2d> points = xy_points(to, "to_xy");
                std::vector<std::optional<double>> metres;
                {
                    py::gil_scoped_release release;
                    metres = e.distances(from, points);
                }
                return column_of<double>(metres.size(), [&](std::size_t i) {
                    return metres[i].value_or(std::numeric_limits<double>::infinity());
                });
            },
            "from_xy"_a, "to_xy"_a,
            "Drivable distances from one point to many (to_xy (N, 2)), one field: "
            "float64 (N,), metres, +inf where distance() gives None.")
        .def(
            "distance_field",
            [](const Engine& e, py::object from_xy) {
                const Eigen::Vector2d from = xy_point(from_xy, "from_xy");
                py::gil_scoped_release release;
                return e.distance_field(from);
            },
            "from_xy"_a,
            "The whole field from a point; None when it is off every free cell.")
        .def(
            "driven_path",
            [](const Engine& e, py::object from_xy, py::object to_xy) {
                const Eigen::Vector2d from = xy_point(from_xy, "from_xy");
                const Eigen::Vector2d to = xy_point(to_xy, "to_xy");
                py::gil_scoped_release release;
                return e.driven_path(from, to);
            },
            "from_xy"_a, "to_xy"_a,
            "The shortest drivable path; None exactly when distance() is None.")
        .def_property_readonly("grid", &Engine::grid,
                               py::return_value_policy::reference_internal,
                               "the occupancy grid of the drivable distances")
        .def(
            "plan_route",
            [](const Engine& e, py::object options_object) {
                const auto options =
                    cast_arg<PlanOptions>(options_object, "options", "a PlanOptions");
                py::gil_scoped_release release;
                return e.plan_route(options);
            },
            "options"_a = PlanOptions{},
            "Plans a route over candidate_poses() with the named planner, the nominal "
            "scene's elements as its model. ArgumentError for an unknown planner.")
        .def(
            "plan_route",
            [](const Engine& e, py::object visibility_object, py::object xy,
               py::object options_object) {
                const Eigen::MatrixXd visibility =
                    real_matrix(visibility_object, "visibility");
                const std::vector<Eigen::Vector2d> points = xy_points(xy, "viewpoint_xy");
                const auto options =
                    cast_arg<PlanOptions>(options_object, "options", "a PlanOptions");
                py::gil_scoped_release release;
                return e.plan_route(visibility, points, options);
            },
            "visibility"_a, "viewpoint_xy"_a, "options"_a = PlanOptions{},
            "The same over any viewpoints and planner model: visibility (E, V) float64 "
            "is "
            "the V the planner assumes of target e from viewpoint v, viewpoint_xy (V, 2) "
            "where v is (options.configuration is not read).")
        .def(
            "planner_visibility",
            [](py::object self, Configuration configuration) {
                const Eigen::MatrixXd* matrix = nullptr;
                {
                    py::gil_scoped_release release;
                    matrix =
                        &self.cast<const Engine&>().planner_visibility(configuration);
                }
                return matrix_view(*matrix, self);
            },
            "configuration"_a,
            "V of every nominal element (rows, scene order) from every candidate "
            "viewpoint (columns), float64 (E, V), read-only view: what plan_route() "
            "assumes.")
        .def("travel_costs", &Engine::travel_costs, "model"_a,
             py::return_value_policy::reference_internal, Release(),
             "The travel costs between the candidate positions as plan_route() uses "
             "them (kept by the engine).")
        .def_static("planners", &Engine::planners,
                    "the planners plan_route() knows, by name");
}

}  // namespace
}  // namespace deltaseek::python

PYBIND11_MODULE(_core, m) {
    using namespace deltaseek;
    using namespace deltaseek::python;
    m.doc() =
        "deltaseek: exact visibility of scene changes from camera poses, drivable "
        "distances and route planning for view planners (docs/python.md).";
    m.attr("__version__") = DELTASEEK_VERSION_STRING;
    m.attr("ORTHONORMAL_TOLERANCE") = kOrthonormalTolerance;
    m.attr("UNIT_QUATERNION_TOLERANCE") = kUnitQuaternionTolerance;
    bind_errors(m);
    bind_enums(m);
    bind_options(m);
    bind_results(m);
    bind_engine(m);

    m.def("values_per_pose", &values_per_pose, "layout"_a, "16 or 7");
    m.def(
        "read_poses",
        [](py::object poses, py::object layout, const std::string& argument,
           py::object frame) {
            const DoubleArray values = real_array(poses, argument);
            const PoseArray array =
                pose_array(values, layout_arg(layout), frame_arg(frame), argument);
            std::vector<Eigen::Isometry3d> read;
            {
                py::gil_scoped_release release;
                read = deltaseek::read_poses(array, argument);
            }
            return matrices_array(read);
        },
        "poses"_a, "layout"_a = py::none(), "argument"_a = "poses", "frame"_a = "link",
        "Reads and checks poses as score_changes() does and returns them as (N, 4, 4) "
        "world_from_link matrices, the engine's frame (quaternions normalised, "
        "frame='optical' poses converted). ArgumentError names `argument` and the "
        "index.");
    m.def(
        "link_from_optical",
        []() {
            return matrices_array({deltaseek::link_from_optical()}).attr("reshape")(4, 4);
        },
        "The (4, 4) rotation from the optical camera frame to the link camera frame "
        "(columns: the optical x, y, z axes in link coordinates): world_from_optical = "
        "world_from_link @ link_from_optical() (docs/frames.md).");
    m.def(
        "to_optical",
        [](py::object poses, py::object layout) {
            return convert_poses(poses, layout, CameraFrame::kLink,
                                 [](const std::vector<Eigen::Isometry3d>& link) {
                                     return deltaseek::to_optical(link);
                                 });
        },
        "poses"_a, "layout"_a = py::none(),
        "world_from_optical of world_from_link poses, in the layout and shape they came "
        "in ((N, 4, 4), (4, 4), (N, 7) or (7,), float64); the poses are checked as "
        "score_changes() checks them.");
    m.def(
        "to_link",
        [](py::object poses, py::object layout) {
            return convert_poses(
                poses, layout, CameraFrame::kOptical,
                [](std::vector<Eigen::Isometry3d> link) { return link; });
        },
        "poses"_a, "layout"_a = py::none(),
        "world_from_link of world_from_optical poses (OpenCV, Open3D, ROS "
        "*_optical_frame), in the layout and shape they came in; checked as "
        "score_changes() checks them.");
    m.def("shipped_scenes_dir", &shipped_scenes_dir,
          "The shipped data folder: $DELTASEEK_DATA_DIR, else the installed "
          "share/deltaseek, else the source tree's scenes/.");
    m.def("default_scene_dir", &default_scene_dir, "shipped_scenes_dir()/hall_b");
    m.def("default_robot_path", &default_robot_path,
          "shipped_scenes_dir()/robots/husky_a300_ur5e.yaml");
}
