#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/camera_frame.h"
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
    // wrist camera below the arm's minimum height). ArgumentError "viewpoint: 960 is
    // out of range [0, 960)" for an index outside `viewpoints`.
    int column(Sensor sensor, std::int64_t viewpoint) const;
    // world_from_camera of poses(sensor), in column order, in the camera body frame
    // `frame` (SensorPose holds the link frame; docs/frames.md).
    std::vector<Eigen::Isometry3d> cameras(Sensor sensor,
                                           CameraFrame frame = CameraFrame::kLink) const;
    // The base position of every viewpoint.
    std::vector<Eigen::Vector2d> viewpoint_xy() const;
};

PoseSet build_pose_set(CandidateSet candidates, const Robot& robot);

}  // namespace deltaseek
