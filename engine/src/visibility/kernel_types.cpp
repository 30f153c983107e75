#include "visibility/kernel_types.h"

#include <type_traits>

#include "io/enum_names.h"

namespace deltaseek {

// visible_samples hands its CountMatrix to the kernel as it is.
static_assert(std::is_same_v<CountMatrix, kernels::CountMatrix>);

VisibilityStats& VisibilityStats::operator+=(const VisibilityStats& other) {
    candidate_samples += other.candidate_samples;
    surviving_samples += other.surviving_samples;
    rays += other.rays;
    rejected_targets += other.rejected_targets;
    return *this;
}

const char* to_string(VisibilityBackend backend) {
    return backend == VisibilityBackend::kScalar ? "scalar" : "embree";
}

template <>
VisibilityBackend from_string<VisibilityBackend>(std::string_view text) {
    return enum_from_string("VisibilityBackend", text,
                            {VisibilityBackend::kEmbree, VisibilityBackend::kScalar});
}

kernels::OrientedBox kernel_box(const OrientedBox& box) {
    return {box.center, box.rotation, box.half_extents};
}

kernels::TargetSamples kernel_samples(const SurfaceSamples& samples) {
    return {samples.points, samples.normals, samples.excluded_geometry};
}

kernels::CameraModel kernel_camera(const CameraModel& camera) {
    return {camera.tan_half_hfov, camera.tan_half_vfov, camera.near, camera.far,
            camera.min_cos_incidence};
}

kernels::Backend kernel_backend(VisibilityBackend backend) {
    return backend == VisibilityBackend::kScalar ? kernels::Backend::kScalar
                                                 : kernels::Backend::kEmbree;
}

VisibilityStats visibility_stats(const kernels::KernelStats& stats) {
    return {stats.candidate_samples, stats.surviving_samples, stats.rays,
            stats.rejected_targets};
}

void append_kernel_samples(std::span<const SurfaceSamples> targets,
                           std::vector<kernels::TargetSamples>& out) {
    out.reserve(out.size() + targets.size());
    for (const SurfaceSamples& target : targets) out.push_back(kernel_samples(target));
}

}  // namespace deltaseek
