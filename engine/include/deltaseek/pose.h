#pragma once

#include <Eigen/Geometry>

namespace deltaseek {

// A rigid pose as the manifests write it: position in metres, roll-pitch-yaw
// in radians applied as R = Rz(yaw) * Ry(pitch) * Rx(roll) (docs/model.md §1).
struct Pose {
    Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
};

Eigen::Matrix3d rotation_from_rpy(const Eigen::Vector3d& rpy);

// Inverse of rotation_from_rpy, with pitch in [-pi/2, pi/2].
Eigen::Vector3d rpy_from_rotation(const Eigen::Matrix3d& rotation);

Eigen::Isometry3d isometry_from_pose(const Pose& pose);
Pose pose_from_isometry(const Eigen::Isometry3d& transform);

}  // namespace deltaseek
