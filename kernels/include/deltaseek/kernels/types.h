#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace deltaseek::kernels {

// A box as the kernels see it: world-frame centre, rotation (columns are the box's
// local axes in world), half extents along those axes. Metres.
struct OrientedBox {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// A triangle soup in world coordinates, metres.
struct TriangleMesh {
    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

// The occluding geometry of one scene. Geometry ids: boxes first (0 .. boxes-1),
// then meshes (boxes.size() + i).
struct OccluderScene {
    std::vector<OrientedBox> boxes;
    std::vector<TriangleMesh> meshes;
};

// Surface samples of one target, world frame, with unit outward normals.
// `excluded_geometry` is the occluder geometry id that never blocks these samples
// (the target's own geometry in the occluder scene), or -1 for none.
struct TargetSamples {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;
    int excluded_geometry = -1;
};

// Pinhole frustum in the camera body frame (+x optical axis, +y left, +z up) and
// the incidence limit, docs/model.md §3 and §5.
struct CameraModel {
    double tan_half_hfov = 0.7214844409909045;  // tan(1.25 / 2)
    double tan_half_vfov = 0.5411133307431784;  // tan_half_hfov / (4/3)
    double near = 0.3;                          // along +x
    double far = 5.0;                           // along +x: an axial cutoff, not a range
    double min_cos_incidence = 0.2588190451025208;  // cos(75 deg)
};

enum class KernelStatus : int {
    kOk = 0,
    kInvalidArgument,  // sizes disagree, non-finite input, bad geometry id
    kDeviceError,      // the ray tracer could not create its device or scene
    kOutOfMemory,
};

const char* to_string(KernelStatus status);

// Row t, column p: visible samples of targets[t] from cameras[p].
using CountMatrix = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic>;

}  // namespace deltaseek::kernels
