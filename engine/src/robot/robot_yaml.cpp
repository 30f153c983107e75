#include <cmath>
#include "deltaseek/error.h"
#include <numbers>
#include <stdexcept>

#include "deltaseek/pose.h"
#include "deltaseek/robot.h"
#include "io/yaml_fields_yaml.h"

namespace deltaseek {
namespace {

Eigen::Isometry3d parse_transform(const yaml::Fields& fields) {
    Pose pose;
    pose.xyz = fields.vector3_in("xyz", yaml::kCoordinate);
    pose.rpy = fields.vector3_in_or("rpy", yaml::kAngle, Eigen::Vector3d::Zero());
    return isometry_from_pose(pose);
}

std::array<double, 6> six(const yaml::Fields& fields, const std::string& key,
                          const yaml::Range& range) {
    const Eigen::VectorXd values = fields.numbers_in(key, 6, range);
    return {values[0], values[1], values[2], values[3], values[4], values[5]};
}

CameraIntrinsics parse_intrinsics(const yaml::Fields& fields) {
    CameraIntrinsics camera;
    camera.hfov = fields.positive("hfov");
    camera.aspect = fields.positive("aspect");
    camera.near = fields.number_in("near", yaml::kLength);
    camera.far = fields.number_in("far", yaml::kLength);
    if (camera.hfov >= std::numbers::pi) fields.fail("hfov must be below pi rad");
    if (camera.aspect > 1e6) fields.fail("aspect must be at most 1e6");
    if (camera.far <= camera.near) fields.fail("far must be beyond near");
    return camera;
}

// A preset given in degrees: aspect follows from the two fields of view.
CameraIntrinsics parse_preset(const yaml::Fields& fields) {
    CameraIntrinsics camera;
    const double to_rad = std::numbers::pi / 180.0;
    camera.hfov = fields.positive("hfov_deg") * to_rad;
    const double vfov = fields.positive("vfov_deg") * to_rad;
    if (camera.hfov >= std::numbers::pi || vfov >= std::numbers::pi) {
        fields.fail("hfov_deg and vfov_deg must be below 180");
    }
    camera.aspect = std::tan(0.5 * camera.hfov) / std::tan(0.5 * vfov);
    camera.near = fields.number_in("near", yaml::kLength);
    camera.far = fields.number_in("far", yaml::kLength);
    if (camera.far <= camera.near) fields.fail("far must be beyond near");
    return camera;
}

ArmDescription parse_arm(const yaml::Fields& fields) {
    ArmDescription arm;
    arm.model = fields.string("model");
    const yaml::Fields dh = fields.map("dh");
    arm.dh.d = six(dh, "d", yaml::kCoordinate);
    arm.dh.a = six(dh, "a", yaml::kCoordinate);
    arm.dh.alpha = six(dh, "alpha", yaml::kAngle);
    arm.platform_from_arm_base = parse_transform(fields.map("base_mount"));
    if (fields.has("base_link_from_dh_base")) {
        arm.arm_base_from_dh_base = parse_transform(fields.map("base_link_from_dh_base"));
    }
    arm.flange_from_camera = parse_transform(fields.map("tool0_to_camera"));
    const YAML::Node limits = fields.required("joint_limits");
    if (!limits.IsSequence() || limits.size() != 6) {
        fields.fail_at(limits, "joint_limits needs 6 [lower, upper] pairs");
    }
    for (int j = 0; j < 6; ++j) {
        const Eigen::VectorXd lu = fields.numbers_of(
            limits[j], 2, "joint_limits[" + std::to_string(j) + "]", yaml::kAngle);
        if (lu[0] >= lu[1]) fields.fail_at(limits[j], "joint limit needs lower < upper");
        arm.joint_limits[j] = {lu[0], lu[1]};
    }
    arm.min_camera_height =
        fields.number_in_or("min_camera_height", yaml::kCoordinate, 0.25);
    return arm;
}

}  // namespace

double CameraIntrinsics::tan_half_hfov() const { return std::tan(0.5 * hfov); }
double CameraIntrinsics::tan_half_vfov() const { return tan_half_hfov() / aspect; }

const Posture& Robot::posture(const std::string& name) const {
    for (const Posture& p : postures) {
        if (p.name == name) return p;
    }
    throw std::out_of_range("robot '" + this->name + "' has no posture '" + name + "'");
}

CameraIntrinsics camera_preset(const Robot& robot, const std::string& name) {
    if (name.empty() || name == "paper") return robot.camera;
    const auto it = robot.camera_presets.find(name);
    if (it == robot.camera_presets.end()) {
        std::string known = "paper";
        for (const auto& [preset, _] : robot.camera_presets) known += ", " + preset;
        throw InputError(robot.path,
                         "unknown camera preset '" + name + "' (known: " + known + ")");
    }
    return it->second;
}

Robot load_robot(const std::string& path) {
    const yaml::Fields root(path, yaml::load_file(path), "");
    root.schema_version();
    Robot robot;
    robot.path = path;
    robot.name = root.string("name");
    const yaml::Fields platform = root.map("platform");
    robot.footprint_half_extents = platform.numbers("footprint_half_extents", 2);
    if ((robot.footprint_half_extents.array() <= 0.0).any()) {
        platform.fail_at(platform.required("footprint_half_extents"),
                         "footprint_half_extents must be > 0");
    }
    robot.footprint_half_extents =
        platform.numbers_in("footprint_half_extents", 2, yaml::kLength);
    const double corner =
        std::hypot(robot.footprint_half_extents.x(), robot.footprint_half_extents.y());
    robot.circumscribed_radius =
        platform.has("circumscribed_radius")
            ? platform.number_in("circumscribed_radius", yaml::kLength)
            : corner;
    if (robot.circumscribed_radius < corner - 1e-3) {
        platform.fail_at(platform.required("circumscribed_radius"),
                         "circumscribed_radius is smaller than the footprint's corner "
                         "distance " +
                             std::to_string(corner));
    }
    const yaml::Fields camera = root.map("camera");
    robot.camera = parse_intrinsics(camera);
    if (const auto presets = camera.optional_map("presets")) {
        for (const auto& entry : presets->node()) {
            if (!entry.first.IsScalar())
                presets->fail_at(entry.first, "a preset's name must be text");
            const std::string name = entry.first.Scalar();
            if (!entry.second.IsMap())
                presets->fail_at(entry.second, "preset '" + name + "' must be a map");
            robot.camera_presets[name] = parse_preset(
                yaml::Fields(path, entry.second, "camera preset " + quote_value(name)));
        }
    }
    robot.base_from_chassis_camera =
        parse_transform(root.map("chassis_camera").map("mount"));
    robot.arm = parse_arm(root.map("arm"));
    for (const yaml::Fields& item : root.list_of_maps("postures")) {
        Posture posture;
        posture.name = item.string("name");
        posture.q = six(item, "q", yaml::kAngle);
        for (int j = 0; j < 6; ++j) {
            const auto [lower, upper] = robot.arm.joint_limits[j];
            if (posture.q[j] < lower || posture.q[j] > upper) {
                item.fail("posture '" + posture.name + "': joint " +
                          std::to_string(j + 1) + " = " + std::to_string(posture.q[j]) +
                          " is outside its limits");
            }
        }
        robot.postures.push_back(posture);
    }
    if (robot.postures.empty()) root.fail("needs at least one posture");
    return robot;
}

}  // namespace deltaseek
