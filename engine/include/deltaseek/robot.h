#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/footprint.h"

namespace deltaseek {

// Pinhole camera: horizontal field of view, image aspect (width / height), near
// plane and axial far cutoff along the optical axis (+x), docs/model.md §3.
struct CameraIntrinsics {
    double hfov = 1.25;
    double aspect = 4.0 / 3.0;
    double near = 0.3;
    double far = 5.0;

    double tan_half_hfov() const;
    double tan_half_vfov() const;  // tan_half_hfov() / aspect
};

// Standard Denavit-Hartenberg parameters of a six-joint arm, metres and radians.
struct DhTable {
    std::array<double, 6> d{};
    std::array<double, 6> a{};
    std::array<double, 6> alpha{};
};

using JointVector = std::array<double, 6>;

struct Posture {
    std::string name;
    JointVector q{};
};

struct ArmDescription {
    std::string model;  // "ur5e"
    DhTable dh;
    // platform_from_arm_base: the mount on the platform (ROS base_link of the arm).
    Eigen::Isometry3d platform_from_arm_base = Eigen::Isometry3d::Identity();
    // arm_base_from_dh_base: UR's base_link is the DH base turned by pi about z.
    Eigen::Isometry3d arm_base_from_dh_base = Eigen::Isometry3d::Identity();
    // flange_from_camera: tool0 to the camera body frame.
    Eigen::Isometry3d flange_from_camera = Eigen::Isometry3d::Identity();
    std::array<std::array<double, 2>, 6> joint_limits{};
    double min_camera_height = 0.25;  // viewpoints with the camera lower are dropped
};

// A mobile manipulator with a fixed chassis camera and an eye-in-hand camera.
struct Robot {
    std::string name;
    std::string path;
    Eigen::Vector2d footprint_half_extents{kDefaultFootprintHalfX,
                                           kDefaultFootprintHalfY};
    // The inflation of every obstacle: hypot of the half extents, unless the robot
    // file gives a larger `circumscribed_radius` (a safety margin).
    double circumscribed_radius = kDefaultInflation;
    CameraIntrinsics camera;                                 // both cameras, paper mode
    std::map<std::string, CameraIntrinsics> camera_presets;  // named alternatives
    Eigen::Isometry3d base_from_chassis_camera = Eigen::Isometry3d::Identity();
    ArmDescription arm;
    std::vector<Posture> postures;  // inspection postures, in route order

    const Posture& posture(const std::string& name) const;  // throws std::out_of_range
};

// Reads a robot description (scenes/robots/*.yaml). Throws InputError on bad input,
// including joint values outside the joint limits.
Robot load_robot(const std::string& path);

// The camera intrinsics of a named preset ("paper" = robot.camera), or InputError.
CameraIntrinsics camera_preset(const Robot& robot, const std::string& name);

}  // namespace deltaseek
