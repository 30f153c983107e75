#include "deltaseek/sensor_poses.h"

#include <stdexcept>
#include <string>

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

std::vector<int> wrist_postures(const Robot& robot) {
    std::vector<int> kept;
    for (int k = 0; k < static_cast<int>(robot.postures.size()); ++k) {
        // The floor is z = 0, so the camera height does not depend on the base pose.
        const Eigen::Isometry3d camera =
            base_from_wrist_camera(robot, robot.postures[k].q);
        if (camera.translation().z() >= robot.arm.min_camera_height) kept.push_back(k);
    }
    return kept;
}

std::int64_t sensor_poses_per_base(const Robot& robot, Sensor sensor) {
    return sensor == Sensor::kChassis
               ? 1
               : static_cast<std::int64_t>(wrist_postures(robot).size());
}

void sensor_poses(const CandidateSet& candidates, const Robot& robot, Sensor sensor,
                  std::int64_t first, std::int64_t end, std::vector<SensorPose>& poses) {
    const auto bases = candidates.base_pose_count();
    if (first < 0 || end < first || end > bases) {
        throw std::invalid_argument("sensor_poses: base pose range [" +
                                    std::to_string(first) + ", " + std::to_string(end) +
                                    ") is not within [0, " + std::to_string(bases) + ")");
    }
    poses.clear();
    if (sensor == Sensor::kChassis) {
        poses.reserve(static_cast<std::size_t>(end - first));
        for (std::int64_t b = first; b < end; ++b) {
            poses.push_back({Sensor::kChassis, b, -1,
                             world_from_camera(candidates.base_pose(b), robot,
                                               Sensor::kChassis, -1)});
        }
        return;
    }
    // The arm's postures do not depend on the base pose: solve them once.
    const std::vector<int> kept = wrist_postures(robot);
    std::vector<Eigen::Isometry3d> base_from_camera;
    for (const int k : kept)
        base_from_camera.push_back(base_from_wrist_camera(robot, robot.postures[k].q));
    poses.reserve(static_cast<std::size_t>(end - first) * kept.size());
    for (std::int64_t b = first; b < end; ++b) {
        const BasePose base = candidates.base_pose(b);
        const Eigen::Isometry3d world_from_platform =
            world_from_base(base.xy.x(), base.xy.y(), base.yaw);
        for (std::size_t i = 0; i < kept.size(); ++i) {
            poses.push_back(
                {Sensor::kWrist, b, kept[i], world_from_platform * base_from_camera[i]});
        }
    }
}

std::vector<SensorPose> sensor_poses(const CandidateSet& candidates, const Robot& robot,
                                     Sensor sensor, std::int64_t first,
                                     std::int64_t end) {
    std::vector<SensorPose> poses;
    sensor_poses(candidates, robot, sensor, first, end, poses);
    return poses;
}

std::vector<SensorPose> chassis_poses(const CandidateSet& candidates,
                                      const Robot& robot) {
    return sensor_poses(candidates, robot, Sensor::kChassis, 0,
                        candidates.base_pose_count());
}

std::vector<SensorPose> wrist_poses(const CandidateSet& candidates, const Robot& robot) {
    return sensor_poses(candidates, robot, Sensor::kWrist, 0,
                        candidates.base_pose_count());
}

}  // namespace deltaseek
