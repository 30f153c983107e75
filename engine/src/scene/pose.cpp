#include "deltaseek/pose.h"

#include <algorithm>
#include <cmath>

namespace deltaseek {

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy) {
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& r) {
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    if (std::abs(r(2, 0)) > 1.0 - 1e-12) {
        // Gimbal lock: put the whole turn about z into yaw.
        return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
    }
    return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Isometry3d isometry_from_pose(const Pose& pose) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear() = rotation_from_rpy(pose.rpy);
    transform.translation() = pose.xyz;
    return transform;
}

Pose pose_from_isometry(const Eigen::Isometry3d& transform) {
    return {transform.translation(), rpy_from_rotation(transform.linear())};
}

}  // namespace deltaseek
