#include "deltaseek/envelope.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "deltaseek/footprint.h"
#include "deltaseek/kinematics.h"
#include "deltaseek/sensor_poses.h"

namespace deltaseek {
namespace {

// Independent check of the closed form: world z of points spread along the four
// edges of the far-plane rectangle, using the full camera rotation.
double numeric_reach(const Eigen::Isometry3d& world_from_camera,
                     const CameraIntrinsics& camera, int samples_per_edge) {
    const double far = camera.far;
    const double y_max = far * camera.tan_half_hfov();
    const double z_max = far * camera.tan_half_vfov();
    double best = -std::numeric_limits<double>::infinity();
    const auto visit = [&](double y, double z) {
        best = std::max(best, (world_from_camera * Eigen::Vector3d(far, y, z)).z());
    };
    for (int i = 0; i < samples_per_edge; ++i) {
        const double s = -1.0 + 2.0 * i / (samples_per_edge - 1);
        visit(s * y_max, z_max);
        visit(s * y_max, -z_max);
        visit(y_max, s * z_max);
        visit(-y_max, s * z_max);
    }
    return best;
}

CameraEnvelope envelope_of(const std::string& name,
                           const Eigen::Isometry3d& world_from_camera,
                           const CameraIntrinsics& camera, int samples_per_edge) {
    const Eigen::Matrix3d& r = world_from_camera.linear();
    CameraEnvelope e;
    e.name = name;
    e.height = world_from_camera.translation().z();
    e.pitch = -std::asin(std::clamp(r(2, 0), -1.0, 1.0));
    // A camera rolled a quarter turn spans its horizontal field vertically.
    const bool rolled = std::abs(r(2, 1)) > std::abs(r(2, 2));
    e.tan_half = rolled ? camera.tan_half_hfov() : camera.tan_half_vfov();
    e.reach = closed_form_reach(e.height, e.pitch, e.tan_half, camera.far);
    e.numeric_reach = numeric_reach(world_from_camera, camera, samples_per_edge);
    return e;
}

bool is_ceiling_class(const std::string& ifc_class) {
    return ifc_class == "IfcCovering" || ifc_class == "IfcSlab" || ifc_class == "IfcRoof";
}

}  // namespace

double closed_form_reach(double height, double pitch, double tan_half, double far) {
    return height + far * (std::cos(pitch) * tan_half - std::sin(pitch));
}

const char* higher_reach(const EnvelopeReport& report) {
    const double cap = report.ceiling.value_or(std::numeric_limits<double>::infinity());
    const double chassis = std::min(report.chassis.reach, cap);
    const double wrist = std::min(report.wrist_reach, cap);
    if (std::abs(wrist - chassis) <= 1e-9) return "equal";
    return wrist > chassis ? "wrist" : "chassis";
}

EnvelopeReport vertical_envelope(const Robot& robot, const CameraIntrinsics& camera,
                                 const Scene* nominal, const Scenario* scenario,
                                 int samples_per_edge) {
    EnvelopeReport report;
    report.far = camera.far;
    const BasePose origin;  // yaw-free: any base pose gives the same heights
    report.chassis =
        envelope_of("chassis", world_from_camera(origin, robot, Sensor::kChassis, -1),
                    camera, samples_per_edge);
    double highest_camera = report.chassis.height;
    for (int k = 0; k < static_cast<int>(robot.postures.size()); ++k) {
        report.wrist.push_back(envelope_of(
            robot.postures[k].name, world_from_camera(origin, robot, Sensor::kWrist, k),
            camera, samples_per_edge));
        report.wrist_reach = std::max(report.wrist_reach, report.wrist.back().reach);
        highest_camera = std::max(highest_camera, report.wrist.back().height);
    }
    report.numeric_max_error =
        std::abs(report.chassis.reach - report.chassis.numeric_reach);
    for (const CameraEnvelope& e : report.wrist) {
        report.numeric_max_error =
            std::max(report.numeric_max_error, std::abs(e.reach - e.numeric_reach));
    }
    if (nominal != nullptr) {
        for (const Element& e : nominal->elements) {
            const VerticalExtent z = vertical_extent(e);
            if (!is_ceiling_class(e.ifc_class) || z.bottom <= highest_camera) continue;
            report.ceiling = std::min(report.ceiling.value_or(z.bottom), z.bottom);
        }
    }
    if (report.ceiling) {
        // A chassis reaching as high as the wrist (or the ceiling) leaves no band.
        report.band = std::max(
            0.0, std::min(*report.ceiling, report.wrist_reach) - report.chassis.reach);
    }
    if (scenario != nullptr && nominal != nullptr) {
        for (const Change& change : scenario->changes) {
            if (change.observability_class != "height") continue;
            const Element* element =
                change.element ? &*change.element : nominal->find(change.target);
            if (element == nullptr) continue;
            const double bottom = vertical_extent(*element).bottom;
            report.height_changes.push_back(
                {change.id, bottom, bottom - report.chassis.reach});
        }
    }
    return report;
}

}  // namespace deltaseek
