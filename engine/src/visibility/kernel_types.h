#pragma once

#include <memory>
#include <span>
#include <vector>

#include <Eigen/Geometry>

#include "deltaseek/kernels/occlusion_kernel.h"
#include "deltaseek/kernels/types.h"
#include "deltaseek/visibility.h"

namespace deltaseek {

// The engine's value types (visibility_types.h) in the kernels' terms, and back: the
// one place the engine converts, once per kernel call.
kernels::OrientedBox kernel_box(const OrientedBox& box);
kernels::TargetSamples kernel_samples(const SurfaceSamples& samples);
kernels::CameraModel kernel_camera(const CameraModel& camera);
kernels::Backend kernel_backend(VisibilityBackend backend);
VisibilityStats visibility_stats(const kernels::KernelStats& stats);

// Appends every target of `targets` in the kernels' layout.
void append_kernel_samples(std::span<const SurfaceSamples> targets,
                           std::vector<kernels::TargetSamples>& out);

// The engine's kernel, for engine code that has its targets in the kernels' layout
// already (score_evidence): one count_visible call, as VisibilityEngine::visible_samples.
struct VisibilityKernelAccess {
    static CountMatrix visible_samples(const VisibilityEngine& engine,
                                       std::span<const kernels::TargetSamples> targets,
                                       std::span<const Eigen::Isometry3d> cameras,
                                       const CameraModel& camera, VisibilityStats* stats);
    // Targets checked and laid out for the engine's kernel once, for many calls below
    // (a planner scoring one pose at a time).
    static std::shared_ptr<const kernels::PreparedTargetSet> prepare(
        const VisibilityEngine& engine, std::span<const kernels::TargetSamples> targets);
    static CountMatrix visible_samples(const VisibilityEngine& engine,
                                       const kernels::PreparedTargetSet& targets,
                                       std::span<const Eigen::Isometry3d> cameras,
                                       const CameraModel& camera, VisibilityStats* stats);
};

}  // namespace deltaseek
