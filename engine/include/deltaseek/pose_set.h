#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/robot.h"
#include "deltaseek/sensor_poses.h"

namespace deltaseek {

// A route viewpoint: a base pose and an arm posture (docs/model.md §7 order).
struct Viewpoint {
    int base_pose = 0;
    int posture = 0;
};

// Every sensor pose of a candidate set, built once, and the maps between viewpoints
// and pose columns: what the capability sweeps, the planner's visibility and the
// scoring of routes all read, so no part recomputes poses or joins them by an
// index convention of its own.
struct PoseSet {
    CandidateSet candidates;
    std::vector<Viewpoint> viewpoints;  // base pose x posture, in that order
    std::vector<SensorPose> chassis;    // chassis_poses(): column b is base pose b
    std::vector<SensorPose> wrist;      // wrist_poses(): too-low cameras left out
    std::vector<int> wrist_column;      // per viewpoint: its column of `wrist`, or -1

    const std::vector<SensorPose>& poses(Sensor sensor) const;
    // The column of `sensor`'s poses that viewpoint v uses; -1 when it has none (a
    // wrist camera below the arm's minimum height).
    int column(Sensor sensor, int viewpoint) const;
    // world_from_camera of poses(sensor), in column order.
    std::vector<Eigen::Isometry3d> cameras(Sensor sensor) const;
    // The base position of every viewpoint.
    std::vector<Eigen::Vector2d> viewpoint_xy() const;
};

PoseSet build_pose_set(CandidateSet candidates, const Robot& robot);

}  // namespace deltaseek
