#include "deltaseek/pose_set.h"

#include "deltaseek/error.h"

namespace deltaseek {

PoseSet build_pose_set(CandidateSet candidates, const Robot& robot) {
    PoseSet set;
    set.candidates = std::move(candidates);
    set.chassis = chassis_poses(set.candidates, robot);
    set.wrist = wrist_poses(set.candidates, robot);
    // wrist_poses() walks base poses, then postures, as the viewpoints do, leaving out
    // the too-low cameras: one pass pairs them.
    std::size_t next = 0;
    const int bases = static_cast<int>(set.candidates.base_pose_count());
    for (int b = 0; b < bases; ++b) {
        for (int k = 0; k < static_cast<int>(robot.postures.size()); ++k) {
            set.viewpoints.push_back({b, k});
            const bool present = next < set.wrist.size() &&
                                 set.wrist[next].base_pose == b &&
                                 set.wrist[next].posture == k;
            set.wrist_column.push_back(present ? static_cast<int>(next++) : -1);
        }
    }
    return set;
}

const std::vector<SensorPose>& PoseSet::poses(Sensor sensor) const {
    return sensor == Sensor::kChassis ? chassis : wrist;
}

int PoseSet::column(Sensor sensor, std::int64_t viewpoint) const {
    check_index("viewpoint", viewpoint, static_cast<std::int64_t>(viewpoints.size()));
    const auto v = static_cast<std::size_t>(viewpoint);
    return sensor == Sensor::kChassis ? viewpoints[v].base_pose : wrist_column[v];
}

std::vector<Eigen::Isometry3d> PoseSet::cameras(Sensor sensor, CameraFrame frame) const {
    std::vector<Eigen::Isometry3d> out;
    out.reserve(poses(sensor).size());
    for (const SensorPose& pose : poses(sensor)) {
        out.push_back(frame == CameraFrame::kLink ? pose.world_from_camera
                                                  : to_optical(pose.world_from_camera));
    }
    return out;
}

std::vector<Eigen::Vector2d> PoseSet::viewpoint_xy() const {
    std::vector<Eigen::Vector2d> xy;
    xy.reserve(viewpoints.size());
    for (const Viewpoint& v : viewpoints)
        xy.push_back(candidates.base_pose(v.base_pose).xy);
    return xy;
}

}  // namespace deltaseek
