#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/from_string.h"

namespace deltaseek {

// The engine's visibility value types. The engine converts them to the kernels' own
// types (the low-level batch API) inside each call, once per call.

// A box: world-frame centre, rotation (columns are the box's local axes in world), half
// extents along those axes. Metres.
struct OrientedBox {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// Surface samples of one target: points[i] is a point on its surface (metres),
// normals[i] the unit outward normal there (the kernels' layout, so a conversion is a
// plain copy). `excluded_geometry` is the occluder geometry id that never blocks these
// samples (a box target's own geometry, VisibilityEngine::geometry_id), or -1 for none.
// `triangle` is, for samples of a mesh (sample_mesh_surface), the triangle each lies
// on; empty for a box.
struct SurfaceSamples {
    std::vector<Eigen::Vector3d> points;
    std::vector<Eigen::Vector3d> normals;
    std::vector<int> triangle;
    int excluded_geometry = -1;

    int size() const { return static_cast<int>(points.size()); }
};

// Pinhole frustum in the camera body frame (+x optical axis, +y left, +z up) and the
// incidence limit, docs/model.md §3 and §5; camera_model() makes one from
// CameraIntrinsics.
struct CameraModel {
    double tan_half_hfov = 0.7214844409909045;  // tan(1.25 / 2)
    double tan_half_vfov = 0.5411133307431784;  // tan_half_hfov / (4/3)
    double near = 0.3;                          // along +x
    double far = 5.0;                           // along +x: an axial cutoff, not a range
    double min_cos_incidence = 0.2588190451025208;  // cos(75 deg)
};

// Row t, column p: visible samples of target t from camera p.
using CountMatrix = Eigen::Matrix<std::int32_t, Eigen::Dynamic, Eigen::Dynamic>;

// What one visibility call did. Counts are over (target, camera) pairs and samples.
struct VisibilityStats {
    std::int64_t candidate_samples = 0;  // targets' samples x cameras
    std::int64_t surviving_samples = 0;  // passed incidence and frustum
    std::int64_t rays = 0;  // segments handed to the ray tracer, one per survivor
    std::int64_t rejected_targets = 0;  // pairs culled before any per-sample test

    VisibilityStats& operator+=(const VisibilityStats& other);
};

// Which ray tracer answers the occlusion tests.
enum class VisibilityBackend {
    kEmbree,  // one shared Embree BVH, packet rays
    kScalar,  // exact double-precision brute force, no BVH (the reference)
};
const char* to_string(VisibilityBackend backend);  // "embree", "scalar"
template <>
VisibilityBackend from_string<VisibilityBackend>(std::string_view text);

}  // namespace deltaseek
