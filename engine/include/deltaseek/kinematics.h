#pragma once

#include <Eigen/Geometry>

#include "deltaseek/robot.h"

namespace deltaseek {

// One standard-DH link transform: Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dh_link(double theta, double d, double a, double alpha);

// Forward kinematics hand-coded from the DH table: dh_base_from_flange.
Eigen::Isometry3d dh_base_from_flange(const DhTable& dh, const JointVector& q);

// base_from_camera = platform_from_arm_base * arm_base_from_dh_base
//                    * dh_base_from_flange(q) * flange_from_camera.
Eigen::Isometry3d base_from_wrist_camera(const Robot& robot, const JointVector& q);

// world_from_base for a base pose on the floor: translation (x, y, 0), yaw about z.
Eigen::Isometry3d world_from_base(double x, double y, double yaw);

}  // namespace deltaseek
