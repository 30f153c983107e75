#pragma once

// Camera poses as the flat arrays a facade user hands over (PoseArray's two layouts),
// and the admissible-pose count per change: what the core tests compare.
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/change_scoring.h"

namespace deltaseek::test {

// PoseLayout::kMatrix4x4: 16 values per pose, row-major.
inline std::vector<double> row_major(std::span<const Eigen::Isometry3d> poses) {
    std::vector<double> values;
    for (const Eigen::Isometry3d& pose : poses)
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) values.push_back(pose.matrix()(r, c));
    return values;
}

// PoseLayout::kPositionQuaternion: x y z qx qy qz qw per pose.
inline std::vector<double> position_quaternion(std::span<const Eigen::Isometry3d> poses) {
    std::vector<double> values;
    for (const Eigen::Isometry3d& pose : poses) {
        const Eigen::Quaterniond q(pose.linear());
        values.insert(values.end(), {pose.translation().x(), pose.translation().y(),
                                     pose.translation().z(), q.x(), q.y(), q.z(), q.w()});
    }
    return values;
}

// For each change (row), the poses from which it is admissible.
inline std::vector<int> admissible_counts(const EvidenceCounts& counts) {
    std::vector<int> result(counts.changes(), 0);
    for (int c = 0; c < counts.changes(); ++c)
        for (int p = 0; p < counts.poses(); ++p) result[c] += counts.admissible(c, p);
    return result;
}

}  // namespace deltaseek::test
