#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <Eigen/Geometry>

#include "deltaseek/kernels/types.h"

namespace deltaseek::kernels {

enum class Backend {
    kEmbree,  // one shared Embree BVH, packet rays (kernels/cpu/)
    kScalar,  // exact double-precision brute force, no BVH (kernels/reference/)
};

// Defaults are paper mode (docs/model.md §5).
struct KernelOptions {
    Backend backend = Backend::kEmbree;
    int threads = 1;              // OpenMP team for count_visible, and Embree "threads=N"
    double end_clearance = 1e-4;  // metres trimmed at both ends of each segment (§5.4)
};

// What one count_visible call did. Counts are over (target, camera) pairs and samples.
struct KernelStats {
    std::int64_t candidate_samples = 0;  // targets' samples x cameras
    std::int64_t surviving_samples = 0;  // passed incidence and frustum
    std::int64_t rays = 0;  // segments handed to the ray tracer, one per survivor
    std::int64_t rejected_targets = 0;  // pairs culled before any per-sample test
};

// Targets checked and laid out once (OcclusionKernel::prepare) for many count_visible
// calls: a planner that scores one camera pose at a time pays the preparation once, not
// per call. Immutable; share it between threads freely.
class PreparedTargetSet {
  public:
    ~PreparedTargetSet();
    PreparedTargetSet(const PreparedTargetSet&) = delete;
    PreparedTargetSet& operator=(const PreparedTargetSet&) = delete;

    std::size_t size() const noexcept;  // targets

  private:
    friend class OcclusionKernel;
    struct Impl;
    explicit PreparedTargetSet(std::unique_ptr<Impl> impl) noexcept;
    std::unique_ptr<Impl> impl_;
};

// Counts, for many targets and camera poses at once, the target samples that a pinhole
// camera sees: incidence, frustum, then an occlusion segment against one shared scene.
class OcclusionKernel {
  public:
    // Builds and commits the BVH once (Embree) or keeps the boxes and triangles (scalar).
    // Geometry ids: boxes first (0 .. boxes-1), then meshes. Returns kInvalidArgument for
    // a non-finite value, a negative half extent, a box rotation not orthonormal (1e-7),
    // a triangle index out of range, threads < 1 or a negative clearance; kDeviceError /
    // kOutOfMemory when Embree fails, and then *error, when given, receives Embree's
    // first error as "CALL: RTC_ERROR_NAME: Embree's text" (rtcCommitScene, ...). *out is
    // set only on kOk.
    [[nodiscard]] static KernelStatus create(const OccluderScene& scene,
                                             const KernelOptions& options,
                                             std::unique_ptr<OcclusionKernel>* out,
                                             std::string* error = nullptr) noexcept;
    ~OcclusionKernel();
    OcclusionKernel(const OcclusionKernel&) = delete;
    OcclusionKernel& operator=(const OcclusionKernel&) = delete;

    // Resizes *out to targets.size() x world_from_camera.size(); entry (t, p) is the
    // number of samples of targets[t] that, seen from camera p (world_from_camera, body
    // frame +x optical axis, +y left, +z up; metres), pass
    //   1. incidence: dot(n, unit(c - s)) >= camera.min_cos_incidence,
    //   2. frustum: (f, y, z) = R^T (s - c), near <= f <= far, |y| <= f tan_half_hfov,
    //      |z| <= f tan_half_vfov (far is an axial cutoff, not a range),
    //   3. occlusion: the segment c -> s, trimmed by end_clearance at both ends, meets no
    //      occluder geometry (a box's volume, a mesh's triangles) other than
    //      targets[t].excluded_geometry.
    // const and thread-safe; results are identical at any thread count. Returns
    // kInvalidArgument (out untouched) when points and normals differ in size, a point,
    // normal, pose or camera value is not finite, a pose rotation is not orthonormal
    // (1e-7), the camera has tan <= 0, near < 0 or far < near, or excluded_geometry is
    // not -1 or a geometry id. *stats, when given, is overwritten with this call's
    // figures.
    [[nodiscard]] KernelStatus count_visible(
        std::span<const TargetSamples> targets,
        std::span<const Eigen::Isometry3d> world_from_camera, const CameraModel& camera,
        CountMatrix* out, KernelStats* stats = nullptr) const noexcept;

    // The targets of count_visible, checked (the same rules) and prepared once. *out is
    // set only on kOk. A set is usable with any kernel whose geometry ids cover its
    // excluded_geometry values (kInvalidArgument otherwise).
    [[nodiscard]] KernelStatus prepare(
        std::span<const TargetSamples> targets,
        std::shared_ptr<const PreparedTargetSet>* out) const noexcept;

    // count_visible over prepared targets: the same counts, without preparing again.
    [[nodiscard]] KernelStatus count_visible(
        const PreparedTargetSet& targets,
        std::span<const Eigen::Isometry3d> world_from_camera, const CameraModel& camera,
        CountMatrix* out, KernelStats* stats = nullptr) const noexcept;

    const KernelOptions& options() const noexcept;
    int geometry_count() const noexcept;  // boxes + meshes
    // The first error the ray tracer reported in a query, for a count_visible that
    // returned kDeviceError / kOutOfMemory: "rtcOccluded: RTC_ERROR_NAME: Embree's text".
    // "" when there was none (and always with Backend::kScalar). Errors are sticky: the
    // first one stays.
    const char* error_message() const noexcept;

  private:
    struct Impl;
    explicit OcclusionKernel(std::unique_ptr<Impl> impl) noexcept;
    std::unique_ptr<Impl> impl_;
};

// The version of the ray tracer the kernels were built against ("3.13.5").
const char* ray_tracer_version() noexcept;

}  // namespace deltaseek::kernels
