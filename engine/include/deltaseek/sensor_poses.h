#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/robot.h"

namespace deltaseek {

enum class Sensor { kChassis, kWrist };

const char* to_string(Sensor sensor);

// A camera pose of one embodiment: which base pose and posture it comes from, and
// world_from_camera (body frame: +x optical axis, +y left, +z up).
struct SensorPose {
    Sensor sensor = Sensor::kChassis;
    int base_pose = 0;  // index into CandidateSet::base_poses
    int posture = -1;   // index into Robot::postures; -1 for the chassis camera
    Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};

// One chassis pose per base pose: the distinct chassis camera poses.
std::vector<SensorPose> chassis_poses(const CandidateSet& candidates, const Robot& robot);

// Base pose x posture, in that order, without those whose camera would sit below
// the arm's min_camera_height (docs/model.md §3).
std::vector<SensorPose> wrist_poses(const CandidateSet& candidates, const Robot& robot);

// world_from_camera of one camera at one base pose (posture ignored for kChassis).
Eigen::Isometry3d world_from_camera(const BasePose& base, const Robot& robot,
                                    Sensor sensor, int posture);

}  // namespace deltaseek
