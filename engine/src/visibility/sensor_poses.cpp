#include "deltaseek/sensor_poses.h"

#include "deltaseek/kinematics.h"

namespace deltaseek {

const char* to_string(Sensor sensor) {
    return sensor == Sensor::kChassis ? "chassis" : "wrist";
}

Eigen::Isometry3d world_from_camera(const BasePose& base, const Robot& robot,
                                    Sensor sensor, int posture) {
    const Eigen::Isometry3d world_from_platform =
        world_from_base(base.xy.x(), base.xy.y(), base.yaw);
    if (sensor == Sensor::kChassis)
        return world_from_platform * robot.base_from_chassis_camera;
    return world_from_platform *
           base_from_wrist_camera(robot, robot.postures.at(posture).q);
}

std::vector<SensorPose> chassis_poses(const CandidateSet& candidates,
                                      const Robot& robot) {
    std::vector<SensorPose> poses;
    poses.reserve(candidates.base_poses.size());
    for (int b = 0; b < static_cast<int>(candidates.base_poses.size()); ++b) {
        poses.push_back(
            {Sensor::kChassis, b, -1,
             world_from_camera(candidates.base_poses[b], robot, Sensor::kChassis, -1)});
    }
    return poses;
}

std::vector<SensorPose> wrist_poses(const CandidateSet& candidates, const Robot& robot) {
    // The arm's postures do not depend on the base pose: solve them once.
    std::vector<Eigen::Isometry3d> base_from_camera;
    for (const Posture& posture : robot.postures) {
        base_from_camera.push_back(base_from_wrist_camera(robot, posture.q));
    }
    std::vector<SensorPose> poses;
    poses.reserve(candidates.base_poses.size() * robot.postures.size());
    for (int b = 0; b < static_cast<int>(candidates.base_poses.size()); ++b) {
        const BasePose& base = candidates.base_poses[b];
        const Eigen::Isometry3d world_from_platform =
            world_from_base(base.xy.x(), base.xy.y(), base.yaw);
        for (int k = 0; k < static_cast<int>(base_from_camera.size()); ++k) {
            // The floor is z = 0, so the camera height does not depend on the base pose.
            if (base_from_camera[k].translation().z() < robot.arm.min_camera_height)
                continue;
            poses.push_back(
                {Sensor::kWrist, b, k, world_from_platform * base_from_camera[k]});
        }
    }
    return poses;
}

}  // namespace deltaseek
