#include "deltaseek/kinematics.h"

#include <cmath>

namespace deltaseek {

Eigen::Isometry3d dh_link(double theta, double d, double a, double alpha) {
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(alpha), sa = std::sin(alpha);
    Eigen::Isometry3d link = Eigen::Isometry3d::Identity();
    link.linear() << ct, -st * ca, st * sa,  //
        st, ct * ca, -ct * sa,               //
        0.0, sa, ca;
    link.translation() << a * ct, a * st, d;
    return link;
}

Eigen::Isometry3d dh_base_from_flange(const DhTable& dh, const JointVector& q) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    for (int j = 0; j < 6; ++j)
        transform = transform * dh_link(q[j], dh.d[j], dh.a[j], dh.alpha[j]);
    return transform;
}

Eigen::Isometry3d base_from_wrist_camera(const Robot& robot, const JointVector& q) {
    const ArmDescription& arm = robot.arm;
    return arm.platform_from_arm_base * arm.arm_base_from_dh_base *
           dh_base_from_flange(arm.dh, q) * arm.flange_from_camera;
}

Eigen::Isometry3d world_from_base(double x, double y, double yaw) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear() =
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    transform.translation() << x, y, 0.0;
    return transform;
}

}  // namespace deltaseek
