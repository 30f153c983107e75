#pragma once

// Which body frame a camera pose (world_from_camera) is given in (docs/frames.md).
// The engine scores poses in the link frame; every pose-taking call of core.h takes a
// CameraFrame and converts optical-frame poses on the way in.
//
//   kLink     ROS `*_link` (REP 103 body frame): +x along the optical axis (forward),
//             +y left, +z up. What the engine computes in and what PoseSet returns.
//   kOptical  ROS `*_optical_frame`, OpenCV, Open3D: +z along the optical axis,
//             +x right (image columns), +y down (image rows).
//
// The two share the camera centre; only the axes differ:
//   world_from_optical = world_from_link * link_from_optical()
//   link_from_optical() = [ 0  0  1 ]   (columns: the optical x, y, z axes
//                         [-1  0  0 ]    in link coordinates)
//                         [ 0 -1  0 ]

#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace deltaseek {

enum class CameraFrame { kLink, kOptical };

const char* to_string(CameraFrame frame);  // "link", "optical"
// "link" or "optical"; ArgumentError "frame: unknown 'x' (known: link, optical)".
CameraFrame camera_frame_from_string(const std::string& name);

// The rotation above as an isometry (no translation).
Eigen::Isometry3d link_from_optical();

// world_from_optical of a world_from_link pose, and back.
Eigen::Isometry3d to_optical(const Eigen::Isometry3d& world_from_link);
Eigen::Isometry3d to_link(const Eigen::Isometry3d& world_from_optical);
std::vector<Eigen::Isometry3d> to_optical(std::span<const Eigen::Isometry3d> poses);
std::vector<Eigen::Isometry3d> to_link(std::span<const Eigen::Isometry3d> poses);

// world_from_link of a pose given in `frame`: the pose itself for kLink.
Eigen::Isometry3d link_pose(const Eigen::Isometry3d& pose, CameraFrame frame);

}  // namespace deltaseek
