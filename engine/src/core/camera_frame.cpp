#include "deltaseek/camera_frame.h"

#include "deltaseek/error.h"

namespace deltaseek {

const char* to_string(CameraFrame frame) {
    return frame == CameraFrame::kLink ? "link" : "optical";
}

CameraFrame camera_frame_from_string(const std::string& name) {
    if (name == "link") return CameraFrame::kLink;
    if (name == "optical") return CameraFrame::kOptical;
    throw ArgumentError("frame", "unknown '" + name + "' (known: link, optical)");
}

Eigen::Isometry3d link_from_optical() {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() << 0, 0, 1,  //
        -1, 0, 0,              //
        0, -1, 0;
    return pose;
}

Eigen::Isometry3d to_optical(const Eigen::Isometry3d& world_from_link) {
    return world_from_link * link_from_optical();
}

Eigen::Isometry3d to_link(const Eigen::Isometry3d& world_from_optical) {
    return world_from_optical * link_from_optical().inverse();
}

std::vector<Eigen::Isometry3d> to_optical(std::span<const Eigen::Isometry3d> poses) {
    std::vector<Eigen::Isometry3d> out;
    out.reserve(poses.size());
    for (const Eigen::Isometry3d& pose : poses) out.push_back(to_optical(pose));
    return out;
}

std::vector<Eigen::Isometry3d> to_link(std::span<const Eigen::Isometry3d> poses) {
    std::vector<Eigen::Isometry3d> out;
    out.reserve(poses.size());
    for (const Eigen::Isometry3d& pose : poses) out.push_back(to_link(pose));
    return out;
}

Eigen::Isometry3d link_pose(const Eigen::Isometry3d& pose, CameraFrame frame) {
    return frame == CameraFrame::kLink ? pose : to_link(pose);
}

}  // namespace deltaseek
