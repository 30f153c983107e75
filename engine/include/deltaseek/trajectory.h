#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/pose.h"
#include "deltaseek/robot.h"
#include "deltaseek/sensor_poses.h"

namespace deltaseek {

// One camera of a viewpoint, as scoring uses it: world_from_camera, body frame +x
// optical axis, +y left, +z up (docs/model.md §1; the reference's convention too).
struct TrajectoryCamera {
    Sensor sensor = Sensor::kWrist;
    Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};

// A trajectory viewpoint (reference-pipeline §1): where the base stands and which
// cameras look from there.
struct TrajectoryViewpoint {
    Eigen::Vector3d base_xyz = Eigen::Vector3d::Zero();  // only x, y are driven
    double base_yaw = 0.0;
    Pose camera;                         // the `camera` pose as written
    std::optional<JointVector> posture;  // informational, never used
    // The cameras scored, in order: the `sensors` mapping in the file's order when it
    // is present and non-empty, else the `camera` pose read as the wrist camera (the
    // reference's `{wrist: pose}`).
    std::vector<TrajectoryCamera> cameras;
    int line = 0;  // 1-based line of the viewpoint in its file; 0 when built in code
};

// A replayable trajectory: a list of viewpoints driven in order.
struct Trajectory {
    std::string path;  // file it was read from, for messages; empty when built in code
    std::string id = "run";
    std::string frame_id = "world";
    std::string description;
    std::vector<TrajectoryViewpoint> viewpoints;
};

// Reads a trajectory in the reference schema (reference-pipeline §1, docs/replay.md):
// schema_version 1 (absent reads as 1), trajectory {id, frame_id, description}
// (optional; id defaults to "run"), viewpoints[] each with camera {xyz, rpy = 0}
// (required), base {xyz = camera.xyz, yaw = 0} (optional), posture [6] (optional,
// informational) and sensors {wrist|chassis: {xyz, rpy = 0}} (optional). Throws
// InputError "FILE:LINE: what" for no viewpoints, a missing camera, a list of the
// wrong length, a number that is not finite or out of range, an unknown sensor name,
// a duplicate key.
Trajectory load_trajectory(const std::string& path);

// A viewpoint from a base pose and a camera, as the study's stations are: the base
// at (xy, 0) with yaw, `cameras` given in order (world_from_camera).
TrajectoryViewpoint viewpoint_at(const Eigen::Vector2d& base_xy, double base_yaw,
                                 std::vector<TrajectoryCamera> cameras);

}  // namespace deltaseek
