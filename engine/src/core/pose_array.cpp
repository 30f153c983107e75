#include <cmath>
#include <cstdio>
#include <string>

#include "deltaseek/pose_array.h"

#include "deltaseek/error.h"

namespace deltaseek {
namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

bool all_finite(std::span<const double> values) {
    for (const double v : values)
        if (!std::isfinite(v)) return false;
    return true;
}

// max |R^T R - I| over the entries.
double orthonormality_error(const Eigen::Matrix3d& rotation) {
    return (rotation.transpose() * rotation - Eigen::Matrix3d::Identity())
        .cwiseAbs()
        .maxCoeff();
}

void check_rotation(const Eigen::Matrix3d& rotation, const std::string& argument,
                    std::int64_t index) {
    if (!rotation.allFinite())
        throw ArgumentError(argument, index, "non-finite rotation");
    const double error = orthonormality_error(rotation);
    if (error > kOrthonormalTolerance) {
        throw ArgumentError(
            argument, index,
            "rotation is not orthonormal (max |R^T R - I| = " + number(error) + ")");
    }
    if (rotation.determinant() < 0.0) {
        throw ArgumentError(argument, index, "rotation is a reflection (det R = -1)");
    }
}

Eigen::Isometry3d read_matrix(std::span<const double> v, const std::string& argument,
                              std::int64_t index) {
    if (!all_finite(v.subspan(3, 1)) || !all_finite(v.subspan(7, 1)) ||
        !all_finite(v.subspan(11, 1))) {
        throw ArgumentError(argument, index, "non-finite translation");
    }
    if (v[12] != 0.0 || v[13] != 0.0 || v[14] != 0.0 || v[15] != 1.0) {
        throw ArgumentError(argument, index, "last row is not 0 0 0 1");
    }
    Eigen::Matrix3d rotation;
    rotation << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
    check_rotation(rotation, argument, index);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation;
    pose.translation() = Eigen::Vector3d(v[3], v[7], v[11]);
    return pose;
}

Eigen::Isometry3d read_position_quaternion(std::span<const double> v,
                                           const std::string& argument,
                                           std::int64_t index) {
    if (!all_finite(v.subspan(0, 3))) {
        throw ArgumentError(argument, index, "non-finite translation");
    }
    if (!all_finite(v.subspan(3, 4))) {
        throw ArgumentError(argument, index, "non-finite quaternion");
    }
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // w, x, y, z
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > kUnitQuaternionTolerance) {
        throw ArgumentError(argument, index,
                            "quaternion is not a unit quaternion (|q| = " + number(norm) +
                                "; the layout is x y z qx qy qz qw)");
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = q.normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    return pose;
}

}  // namespace

const char* to_string(PoseLayout layout) {
    return layout == PoseLayout::kMatrix4x4 ? "matrix4x4" : "position_quaternion";
}

int values_per_pose(PoseLayout layout) {
    return layout == PoseLayout::kMatrix4x4 ? 16 : 7;
}

std::size_t PoseArray::count() const {
    return values.size() / static_cast<std::size_t>(values_per_pose(layout));
}

std::vector<Eigen::Isometry3d> read_poses(const PoseArray& poses,
                                          const std::string& argument) {
    const auto width = static_cast<std::size_t>(values_per_pose(poses.layout));
    if (poses.values.size() % width != 0) {
        throw ArgumentError(argument, std::to_string(poses.values.size()) +
                                          " values is not a whole number of " +
                                          std::to_string(width) + "-value poses");
    }
    std::vector<Eigen::Isometry3d> result;
    result.reserve(poses.count());
    for (std::size_t i = 0; i < poses.count(); ++i) {
        const std::span<const double> values = poses.values.subspan(i * width, width);
        const auto index = static_cast<std::int64_t>(i);
        const Eigen::Isometry3d pose =
            poses.layout == PoseLayout::kMatrix4x4
                ? read_matrix(values, argument, index)
                : read_position_quaternion(values, argument, index);
        result.push_back(link_pose(pose, poses.frame));
    }
    return result;
}

void check_poses(std::span<const Eigen::Isometry3d> poses, const std::string& argument) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const auto index = static_cast<std::int64_t>(i);
        if (!poses[i].translation().allFinite()) {
            throw ArgumentError(argument, index, "non-finite translation");
        }
        if (poses[i].matrix().row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
            throw ArgumentError(argument, index, "last row is not 0 0 0 1");
        }
        check_rotation(poses[i].linear(), argument, index);
    }
}

}  // namespace deltaseek
