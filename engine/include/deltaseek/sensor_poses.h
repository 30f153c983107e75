#pragma once

#include <cstdint>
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
    std::int64_t base_pose = 0;  // CandidateSet::base_pose(base_pose)
    int posture = -1;            // index into Robot::postures; -1 for the chassis camera
    Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};

// One chassis pose per base pose: the distinct chassis camera poses.
std::vector<SensorPose> chassis_poses(const CandidateSet& candidates, const Robot& robot);

// Base pose x posture, in that order, without those whose camera would sit below
// the arm's min_camera_height (docs/model.md §3).
std::vector<SensorPose> wrist_poses(const CandidateSet& candidates, const Robot& robot);

// The sensor poses of base poses [first, end) only, in the order and with the values
// of chassis_poses() / wrist_poses() (which are this over every base pose): what a
// tiled sweep generates one tile at a time. Throws std::invalid_argument when the
// range is not within the candidates' base poses.
std::vector<SensorPose> sensor_poses(const CandidateSet& candidates, const Robot& robot,
                                     Sensor sensor, std::int64_t first, std::int64_t end);
// The same into `poses` (cleared first), whose storage a tiled sweep reuses tile
// after tile instead of allocating and faulting in fresh pages for each.
void sensor_poses(const CandidateSet& candidates, const Robot& robot, Sensor sensor,
                  std::int64_t first, std::int64_t end, std::vector<SensorPose>& poses);

// The postures whose wrist camera is at or above the arm's min_camera_height, in
// posture order: the same at every base pose.
std::vector<int> wrist_postures(const Robot& robot);

// Sensor poses per base pose: 1 for the chassis, wrist_postures().size() for the wrist.
std::int64_t sensor_poses_per_base(const Robot& robot, Sensor sensor);

// world_from_camera of one camera at one base pose (posture ignored for kChassis).
Eigen::Isometry3d world_from_camera(const BasePose& base, const Robot& robot,
                                    Sensor sensor, int posture);

}  // namespace deltaseek
