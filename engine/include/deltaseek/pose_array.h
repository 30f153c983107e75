#pragma once

// Camera poses from flat arrays of doubles (a numpy array, a ROS message's fields):
// the layouts, the frame and the checks every pose-taking call of core.h applies.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/camera_frame.h"

namespace deltaseek {

// How a flat array of doubles holds camera poses (world_from_camera).
enum class PoseLayout {
    // 16 doubles per pose: a 4 x 4 homogeneous matrix, row-major (numpy's (N, 4, 4)
    // C order). The last row must be 0 0 0 1, the rotation orthonormal.
    kMatrix4x4,
    // 7 doubles per pose: x y z qx qy qz qw (scalar last, as ROS and SciPy). The
    // quaternion must have unit norm within kUnitQuaternionTolerance; it is normalised.
    kPositionQuaternion,
};
const char* to_string(PoseLayout layout);
int values_per_pose(PoseLayout layout);  // 16 or 7

// A rotation is accepted when max |R^T R - I| <= this; a quaternion when
// | |q| - 1 | <= kUnitQuaternionTolerance.
inline constexpr double kOrthonormalTolerance = 1e-6;
inline constexpr double kUnitQuaternionTolerance = 1e-4;

// A non-owning view of camera poses (world_from_camera) in one of the layouts above,
// in the camera body frame `frame` (camera_frame.h). `values` holds
// count * values_per_pose(layout) doubles.
struct PoseArray {
    std::span<const double> values;
    PoseLayout layout = PoseLayout::kMatrix4x4;
    CameraFrame frame = CameraFrame::kLink;

    std::size_t count() const;  // values.size() / values_per_pose(layout)
};

// Reads and checks every pose of `poses` and returns them as world_from_link (an
// optical-frame pose converted, exactly). Throws ArgumentError naming `argument` and
// the pose index: "poses[17]: non-finite translation", "poses[3]: rotation is not
// orthonormal (max |R^T R - I| = 0.02)", "poses: 30 values is not a whole number of
// 7-value poses".
std::vector<Eigen::Isometry3d> read_poses(const PoseArray& poses,
                                          const std::string& argument = "poses");

// Checks camera poses given as isometries, as read_poses() does.
void check_poses(std::span<const Eigen::Isometry3d> poses,
                 const std::string& argument = "poses");

}  // namespace deltaseek
