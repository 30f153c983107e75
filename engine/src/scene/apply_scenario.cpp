#include <algorithm>

#include <Eigen/Geometry>

#include "deltaseek/scenario.h"

namespace deltaseek {
namespace {

// world <- world: the linear map `linear` applied about `centre` (x -> c + L (x - c)).
Eigen::Matrix4d about(const Eigen::Vector3d& centre, const Eigen::Matrix3d& linear) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.topLeftCorner<3, 3>() = linear;
    m.topRightCorner<3, 1>() = centre - linear * centre;
    return m;
}

}  // namespace

const char* to_string(ChangeType type) {
    switch (type) {
        case ChangeType::kUnexpected:
            return "unexpected";
        case ChangeType::kMissing:
            return "missing";
        case ChangeType::kDisplaced:
            return "displaced";
        case ChangeType::kRotated:
            return "rotated";
        case ChangeType::kResized:
            return "resized";
    }
    return "unknown";
}

Scene apply_scenario(const Scene& nominal, const Scenario& scenario) {
    Scene actual = nominal;
    actual.path.clear();
    for (const Change& change : scenario.changes) {
        if (change.type == ChangeType::kUnexpected) {
            actual.elements.push_back(*change.element);
            continue;
        }
        Element* element = actual.find(change.target);
        if (element == nullptr) continue;  // load_scenario has checked every target
        switch (change.type) {
            case ChangeType::kMissing:
                break;  // removed below, keeping the others in order
            // The mesh (world_from_file) moves with the box: its pose is the box centre.
            case ChangeType::kDisplaced: {
                element->pose.xyz += change.translation;
                Eigen::Matrix4d shift = Eigen::Matrix4d::Identity();
                shift.topRightCorner<3, 1>() = change.translation;
                element->geometry.world_from_file =
                    shift * element->geometry.world_from_file;
                break;
            }
            case ChangeType::kRotated: {
                const Eigen::Matrix3d before = rotation_from_rpy(element->pose.rpy);
                element->pose.rpy += change.rotation;
                const Eigen::Matrix3d after = rotation_from_rpy(element->pose.rpy);
                element->geometry.world_from_file =
                    about(element->pose.xyz, after * before.transpose()) *
                    element->geometry.world_from_file;
                break;
            }
            case ChangeType::kResized: {
                element->geometry.size =
                    element->geometry.size.cwiseProduct(change.scale_factors);
                // reference-pipeline §1: a cylinder's radius by the mean of fx and fy,
                // its length by fz; a sphere's radius by the mean of the three, summed
                // left to right as Python's sum() does.
                const Eigen::Vector3d& f = change.scale_factors;
                if (element->geometry.type == GeometryType::kCylinder) {
                    element->geometry.radius *= (f.x() + f.y()) / 2.0;
                    element->geometry.length *= f.z();
                } else if (element->geometry.type == GeometryType::kSphere) {
                    element->geometry.radius *= (f.x() + f.y() + f.z()) / 3.0;
                }
                // Along the element's own axes, about its centre.
                const Eigen::Matrix3d r = rotation_from_rpy(element->pose.rpy);
                const Eigen::Matrix3d scale =
                    r * change.scale_factors.asDiagonal() * r.transpose();
                element->geometry.world_from_file =
                    about(element->pose.xyz, scale) * element->geometry.world_from_file;
                break;
            }
            case ChangeType::kUnexpected:
                break;
        }
    }
    std::erase_if(actual.elements, [&](const Element& e) {
        return std::any_of(scenario.changes.begin(), scenario.changes.end(),
                           [&](const Change& c) {
                               return c.type == ChangeType::kMissing && c.target == e.id;
                           });
    });
    return actual;
}

}  // namespace deltaseek
