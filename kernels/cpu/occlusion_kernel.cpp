#include "deltaseek/kernels/occlusion_kernel.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <vector>

#include "cpu/embree_device.h"
#include "cpu/sample_culling.h"
#include "deltaseek/kernels/assert.h"
#include "reference/segment_occluders.h"

namespace deltaseek::kernels {
namespace {

// Rotations are used as R^T = R^-1 (frusta, slab tests); allow float-level noise only.
constexpr double kOrthonormalTolerance = 1e-7;

bool is_rotation(const Eigen::Matrix3d& r) {
    return r.allFinite() &&
           (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <=
               kOrthonormalTolerance;
}

bool is_valid_scene(const OccluderScene& scene) {
    for (const OrientedBox& box : scene.boxes) {
        if (!box.center.allFinite() || !box.half_extents.allFinite() ||
            (box.half_extents.array() < 0.0).any() || !is_rotation(box.rotation)) {
            return false;
        }
    }
    for (const TriangleMesh& mesh : scene.meshes) {
        for (const Eigen::Vector3f& v : mesh.vertices) {
            if (!v.allFinite()) return false;
        }
        for (const auto& t : mesh.triangles) {
            for (std::uint32_t index : t) {
                if (index >= mesh.vertices.size()) return false;
            }
        }
    }
    return scene.boxes.size() + scene.meshes.size() <
           static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
}

bool is_valid_camera_model(const CameraModel& c) {
    return std::isfinite(c.tan_half_hfov) && std::isfinite(c.tan_half_vfov) &&
           std::isfinite(c.near) && std::isfinite(c.far) &&
           std::isfinite(c.min_cos_incidence) && c.tan_half_hfov > 0.0 &&
           c.tan_half_vfov > 0.0 && c.near >= 0.0 && c.far >= c.near;
}

bool is_valid_target(const TargetSamples& t, int geometry_count) {
    if (t.points.size() != t.normals.size()) return false;
    if (t.excluded_geometry < -1 || t.excluded_geometry >= geometry_count) return false;
    if (t.points.size() >
        static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        return false;
    }
    for (std::size_t i = 0; i < t.points.size(); ++i) {
        if (!t.points[i].allFinite() || !t.normals[i].allFinite()) return false;
    }
    return true;
}

struct ThreadScratch {
    cpu::Survivors survivors;
    std::vector<std::uint8_t> occluded;
    cpu::CullCounters counters;
};

}  // namespace

struct PreparedTargetSet::Impl {
    cpu::PreparedTargets prepared;
    int max_excluded = -1;  // the largest excluded_geometry of the targets
};

PreparedTargetSet::PreparedTargetSet(std::unique_ptr<Impl> impl) noexcept
    : impl_(std::move(impl)) {}
PreparedTargetSet::~PreparedTargetSet() = default;
std::size_t PreparedTargetSet::size() const noexcept {
    return impl_->prepared.targets.size();
}

struct OcclusionKernel::Impl {
    KernelOptions options;
    int geometry_count = 0;
    std::unique_ptr<cpu::EmbreeScene> embree;             // Backend::kEmbree
    std::unique_ptr<reference::SegmentOccluders> scalar;  // Backend::kScalar

    // Marks survivor i occluded or not, for one camera.
    void trace(const Eigen::Vector3d& origin, const cpu::Survivors& s,
               std::uint8_t* occluded) const noexcept {
        if (embree) {
            cpu::SegmentBatch batch;
            batch.origin = origin;
            batch.x = s.x.data();
            batch.y = s.y.data();
            batch.z = s.z.data();
            batch.excluded = s.excluded.data();
            batch.count = s.count;
            embree->occluded(batch, options.end_clearance, cpu::RayMode::kPackets,
                             occluded);
            return;
        }
        for (std::int32_t i = 0; i < s.count; ++i) {
            occluded[i] =
                scalar->is_occluded(origin, Eigen::Vector3d(s.x[i], s.y[i], s.z[i]),
                                    s.excluded[i], options.end_clearance)
                    ? 1
                    : 0;
        }
    }
};

OcclusionKernel::OcclusionKernel(std::unique_ptr<Impl> impl) noexcept
    : impl_(std::move(impl)) {}
OcclusionKernel::~OcclusionKernel() = default;

const KernelOptions& OcclusionKernel::options() const noexcept { return impl_->options; }
int OcclusionKernel::geometry_count() const noexcept { return impl_->geometry_count; }
const char* OcclusionKernel::error_message() const noexcept {
    return impl_->embree ? impl_->embree->first_error_message() : "";
}

KernelStatus OcclusionKernel::create(const OccluderScene& scene,
                                     const KernelOptions& options,
                                     std::unique_ptr<OcclusionKernel>* out,
                                     std::string* error) noexcept {
    if (out == nullptr || options.threads < 1 || !std::isfinite(options.end_clearance) ||
        options.end_clearance < 0.0 || !is_valid_scene(scene)) {
        return KernelStatus::kInvalidArgument;
    }
    try {
        auto impl = std::make_unique<Impl>();
        impl->options = options;
        impl->geometry_count = static_cast<int>(scene.boxes.size() + scene.meshes.size());
        if (options.backend == Backend::kEmbree) {
            const KernelStatus status = cpu::EmbreeScene::create(
                scene, options.threads, &impl->embree, cpu::Exclusion::kAuto, error);
            if (status != KernelStatus::kOk) return status;
        } else {
            impl->scalar = std::make_unique<reference::SegmentOccluders>(scene);
        }
        out->reset(new OcclusionKernel(std::move(impl)));
        return KernelStatus::kOk;
    } catch (const std::bad_alloc&) {
        return KernelStatus::kOutOfMemory;
    }
}

KernelStatus OcclusionKernel::prepare(
    std::span<const TargetSamples> targets,
    std::shared_ptr<const PreparedTargetSet>* out) const noexcept {
    if (out == nullptr ||
        targets.size() >
            static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        return KernelStatus::kInvalidArgument;
    }
    int max_excluded = -1;
    for (const TargetSamples& t : targets) {
        if (!is_valid_target(t, impl_->geometry_count))
            return KernelStatus::kInvalidArgument;
        max_excluded = std::max(max_excluded, t.excluded_geometry);
    }
    try {
        auto impl = std::make_unique<PreparedTargetSet::Impl>();
        impl->prepared = cpu::prepare_targets(targets);
        impl->max_excluded = max_excluded;
        out->reset(new PreparedTargetSet(std::move(impl)));
        return KernelStatus::kOk;
    } catch (const std::bad_alloc&) {
        return KernelStatus::kOutOfMemory;
    }
}

KernelStatus OcclusionKernel::count_visible(
    std::span<const TargetSamples> targets,
    std::span<const Eigen::Isometry3d> world_from_camera, const CameraModel& camera,
    CountMatrix* out, KernelStats* stats) const noexcept {
    std::shared_ptr<const PreparedTargetSet> prepared;
    if (const KernelStatus status = prepare(targets, &prepared);
        status != KernelStatus::kOk)
        return status;
    return count_visible(*prepared, world_from_camera, camera, out, stats);
}

KernelStatus OcclusionKernel::count_visible(
    const PreparedTargetSet& targets,
    std::span<const Eigen::Isometry3d> world_from_camera, const CameraModel& camera,
    CountMatrix* out, KernelStats* stats) const noexcept {
    if (out == nullptr || !is_valid_camera_model(camera) ||
        targets.impl_->max_excluded >= impl_->geometry_count ||
        world_from_camera.size() >
            static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
        return KernelStatus::kInvalidArgument;
    }
    for (const Eigen::Isometry3d& pose : world_from_camera) {
        if (!pose.matrix().allFinite() || !is_rotation(pose.linear())) {
            return KernelStatus::kInvalidArgument;
        }
    }

    const auto camera_count = static_cast<std::int64_t>(world_from_camera.size());
    // One camera is one thread's work: no team to start for it.
    const int threads = camera_count > 1 ? impl_->options.threads : 1;
    const cpu::PreparedTargets& prepared = targets.impl_->prepared;
    CountMatrix counts;
    std::vector<ThreadScratch> scratch;
    try {
        counts = CountMatrix::Zero(static_cast<Eigen::Index>(prepared.targets.size()),
                                   static_cast<Eigen::Index>(camera_count));
        scratch.resize(threads);
        for (ThreadScratch& s : scratch) {
            s.survivors.reserve(prepared);
            s.occluded.resize(s.survivors.x.size());
        }
    } catch (const std::bad_alloc&) {
        return KernelStatus::kOutOfMemory;
    }

    // One writer per column: camera p's counts are written by the thread that owns p,
    // so the result does not depend on the thread count or schedule. Nothing in the
    // region allocates or throws.
    const Impl& impl = *impl_;
    const auto count_camera = [&](std::int64_t p, ThreadScratch& s) {
        const Eigen::Isometry3d& pose = world_from_camera[p];
        cpu::cull_camera(prepared, cpu::make_frustum(pose, camera), &s.survivors,
                         &s.counters);
        DS_ASSERT(static_cast<std::size_t>(s.survivors.count) <= s.occluded.size(),
                  "an occlusion flag per survivor");
        impl.trace(pose.translation(), s.survivors, s.occluded.data());
        for (std::int32_t i = 0; i < s.survivors.count; ++i) {
            DS_ASSERT(0 <= s.survivors.target[i] && s.survivors.target[i] < counts.rows(),
                      "a survivor's target is a row of the count matrix");
            counts(s.survivors.target[i], p) += s.occluded[i] == 0 ? 1 : 0;
        }
    };
    if (threads == 1) {
        // No OpenMP team at all: a one-pose call (a planner's loop) pays nothing for it.
        for (std::int64_t p = 0; p < camera_count; ++p) count_camera(p, scratch[0]);
    } else {
#pragma omp parallel num_threads(threads)
        {
            DS_ASSERT(omp_get_thread_num() < static_cast<int>(scratch.size()),
                      "one scratch per thread of the team");
            ThreadScratch& s = scratch[omp_get_thread_num()];
#pragma omp for schedule(dynamic, 16) nowait
            for (std::int64_t p = 0; p < camera_count; ++p) count_camera(p, s);
        }
    }

    if (impl_->embree) {
        const KernelStatus status = impl_->embree->first_error();
        if (status != KernelStatus::kOk) return status;
    }
    out->swap(counts);
    if (stats != nullptr) {
        *stats = KernelStats{};
        for (const ThreadScratch& s : scratch) {
            stats->candidate_samples += s.counters.candidate_samples;
            stats->surviving_samples += s.counters.surviving_samples;
            stats->rejected_targets += s.counters.rejected_targets;
        }
        stats->rays = stats->surviving_samples;
    }
    return KernelStatus::kOk;
}

}  // namespace deltaseek::kernels
