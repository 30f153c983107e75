#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/kernels/types.h"

// Incidence and frustum culling shared by both backends (docs/model.md §3, §5.2-3).
// The per-sample rule is sample_passes(); the whole-target and whole-group tests before
// it are conservative (they only reject what sample_passes would reject), so results
// equal the per-sample rule applied to every sample.
namespace deltaseek::kernels::cpu {

// Samples of one target that share one normal (a box face), contiguous in the
// PreparedTargets arrays.
struct SampleGroup {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double min_offset = 0.0;  // min over the group of normal.dot(point)
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  // bounding sphere of the points
    double radius = 0.0;
    double normal_norm = 0.0;
    std::int32_t begin = 0;
    std::int32_t end = 0;
};

struct PreparedTarget {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();  // bounding sphere of all samples
    double radius = 0.0;
    std::int32_t group_begin = 0;
    std::int32_t group_end = 0;
    std::int32_t sample_count = 0;
    std::int32_t excluded_geometry = -1;
};

// Targets in structure-of-arrays form, samples ordered by group.
struct PreparedTargets {
    std::vector<PreparedTarget> targets;
    std::vector<SampleGroup> groups;
    std::vector<double> x, y, z;
    std::int64_t total_samples = 0;
};

// Inputs must already be valid (equal sizes, finite). Throws std::bad_alloc only.
PreparedTargets prepare_targets(std::span<const TargetSamples> targets);

// One camera, flattened: origin, body axes in world (columns of world_from_camera's
// rotation) and the model's limits.
struct CameraFrustum {
    double ox = 0, oy = 0, oz = 0;
    double fx = 1, fy = 0, fz = 0;  // +x, optical axis
    double lx = 0, ly = 1, lz = 0;  // +y, left
    double ux = 0, uy = 0, uz = 1;  // +z, up
    double tan_half_hfov = 0, tan_half_vfov = 0;
    double near = 0, far = 0;
    double min_cos_incidence = 0;
    double inv_side_h = 1, inv_side_v = 1;  // 1 / sqrt(1 + tan^2): side-plane normalisers
};

CameraFrustum make_frustum(const Eigen::Isometry3d& world_from_camera,
                           const CameraModel& camera) noexcept;

// The exact rule for one sample (point p, normal n). Branch-free, so loops vectorise.
inline bool sample_passes(const CameraFrustum& f, double px, double py, double pz,
                          double nx, double ny, double nz) noexcept {
    const double dx = px - f.ox;
    const double dy = py - f.oy;
    const double dz = pz - f.oz;
    // docs/model.md §3: camera coordinates (forward, left, up) = R^T (s - c)
    const double forward = f.fx * dx + f.fy * dy + f.fz * dz;
    const double left = f.lx * dx + f.ly * dy + f.lz * dz;
    const double up = f.ux * dx + f.uy * dy + f.uz * dz;
    // docs/model.md §5.2: dot(n, unit(c - s)) >= cos(75 deg)
    const double range = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double cos_incidence = -(nx * dx + ny * dy + nz * dz) / range;
    // Bitwise & of 0/1 ints on purpose: no branches in the culling loop.
    const int inside = int{cos_incidence >= f.min_cos_incidence} &
                       int{forward >= f.near} & int{forward <= f.far} &
                       int{std::abs(left) <= forward * f.tan_half_hfov} &
                       int{std::abs(up) <= forward * f.tan_half_vfov};
    return inside != 0;
}

// False only when no point of the sphere can lie inside the frustum.
bool sphere_may_touch_frustum(const CameraFrustum& f, const Eigen::Vector3d& center,
                              double radius) noexcept;

// False only when no sample of the group can pass the incidence test.
bool group_may_pass_incidence(const CameraFrustum& f, const SampleGroup& group) noexcept;

// Survivors of one camera, structure of arrays; per-thread scratch, allocated once.
struct Survivors {
    std::vector<double> x, y, z;
    std::vector<std::int32_t> target;    // index into PreparedTargets::targets
    std::vector<std::int32_t> excluded;  // that target's excluded geometry id, or -1
    std::int32_t count = 0;

    void reserve(const PreparedTargets& prepared);  // throws std::bad_alloc only
};

struct CullCounters {
    std::int64_t candidate_samples = 0;
    std::int64_t surviving_samples = 0;
    std::int64_t rejected_targets = 0;  // no sample reached sample_passes
};

// Replaces *out's contents with the samples of every target that pass incidence and
// frustum for this camera. *out must have been reserved for `prepared`.
void cull_camera(const PreparedTargets& prepared, const CameraFrustum& frustum,
                 Survivors* out, CullCounters* counters) noexcept;

}  // namespace deltaseek::kernels::cpu
