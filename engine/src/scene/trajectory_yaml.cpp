#include "deltaseek/trajectory.h"
#include "deltaseek/error.h"

#include "io/yaml_fields_yaml.h"

namespace deltaseek {
namespace {

Pose read_pose(const yaml::Fields& fields) {
    Pose pose;
    pose.xyz = fields.vector3_in("xyz", yaml::kCoordinate);
    pose.rpy = fields.vector3_in_or("rpy", yaml::kAngle, Eigen::Vector3d::Zero());
    return pose;
}

// reference-pipeline §1: a non-empty `sensors` mapping replaces `camera` for scoring,
// in the mapping's order (the reference iterates the dict as parsed; yaml-cpp keeps
// a mapping's order).
std::vector<TrajectoryCamera> read_sensors(const yaml::Fields& viewpoint,
                                           const std::string& context) {
    std::vector<TrajectoryCamera> cameras;
    if (!viewpoint.has("sensors")) return cameras;
    const YAML::Node sensors = viewpoint.required("sensors");
    if (!sensors.IsMap()) viewpoint.fail_at(sensors, "'sensors' must be a map");
    for (const auto& entry : sensors) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        TrajectoryCamera camera;
        if (name == "wrist") {
            camera.sensor = Sensor::kWrist;
        } else if (name == "chassis") {
            camera.sensor = Sensor::kChassis;
        } else {
            viewpoint.fail_at(
                entry.first, "unknown sensor '" + name + "' (expected wrist or chassis)");
        }
        if (!entry.second.IsMap()) {
            viewpoint.fail_at(entry.second.IsNull() ? entry.first : entry.second,
                              "sensor '" + name + "' must be a map with xyz and rpy");
        }
        const yaml::Fields fields(viewpoint.file(), entry.second,
                                  context + ": sensor " + quote_value(name));
        camera.world_from_camera = isometry_from_pose(read_pose(fields));
        cameras.push_back(camera);
    }
    return cameras;
}

TrajectoryViewpoint read_viewpoint(const yaml::Fields& item, int index) {
    const std::string context = "viewpoint " + std::to_string(index);
    const yaml::Fields fields(item.file(), item.node(), context);
    TrajectoryViewpoint viewpoint;
    viewpoint.line = fields.line();
    viewpoint.camera = read_pose(fields.map("camera"));
    viewpoint.base_xyz = viewpoint.camera.xyz;
    if (const std::optional<yaml::Fields> base = fields.optional_map("base")) {
        viewpoint.base_xyz =
            base->vector3_in_or("xyz", yaml::kCoordinate, viewpoint.camera.xyz);
        viewpoint.base_yaw = base->number_in_or("yaw", yaml::kAngle, 0.0);
    }
    if (fields.has("posture")) {
        const Eigen::VectorXd q = fields.numbers_in("posture", 6, yaml::kAngle);
        JointVector posture{};
        for (int j = 0; j < 6; ++j) posture[j] = q[j];
        viewpoint.posture = posture;
    }
    viewpoint.cameras = read_sensors(fields, context);
    if (viewpoint.cameras.empty()) {
        viewpoint.cameras.push_back(
            {Sensor::kWrist, isometry_from_pose(viewpoint.camera)});
    }
    return viewpoint;
}

}  // namespace

Trajectory load_trajectory(const std::string& path) {
    const yaml::Fields root(path, yaml::load_file(path), "");
    root.schema_version(/*required=*/false);
    Trajectory trajectory;
    trajectory.path = path;
    if (const std::optional<yaml::Fields> header = root.optional_map("trajectory")) {
        trajectory.id = header->string_or("id", "run");
        trajectory.frame_id = header->string_or("frame_id", "world");
        trajectory.description = header->string_or("description", "");
    }
    const std::vector<yaml::Fields> items = root.list_of_maps("viewpoints");
    if (items.empty()) {
        root.fail_at(root.required("viewpoints"),
                     "'viewpoints' is empty: a trajectory needs at least one viewpoint");
    }
    for (const yaml::Fields& item : items) {
        trajectory.viewpoints.push_back(
            read_viewpoint(item, static_cast<int>(trajectory.viewpoints.size())));
    }
    return trajectory;
}

TrajectoryViewpoint viewpoint_at(const Eigen::Vector2d& base_xy, double base_yaw,
                                 std::vector<TrajectoryCamera> cameras) {
    TrajectoryViewpoint viewpoint;
    viewpoint.base_xyz = {base_xy.x(), base_xy.y(), 0.0};
    viewpoint.base_yaw = base_yaw;
    if (!cameras.empty())
        viewpoint.camera = pose_from_isometry(cameras[0].world_from_camera);
    viewpoint.cameras = std::move(cameras);
    return viewpoint;
}

}  // namespace deltaseek
