#include <map>
#include <mutex>
#include <stdexcept>
#include <string>

#include "deltaseek/error.h"
#include "deltaseek/visibility.h"
#include "visibility/kernel_types.h"

namespace deltaseek {

struct VisibilityEngine::Impl {
    std::vector<Element> elements;           // the scene's, in scene order
    std::vector<int> geometry_ids;           // element i -> kernel geometry id
    std::vector<const TriangleMesh*> files;  // element i -> its mesh file, or nullptr
    int mesh_count = 0;
    std::unique_ptr<kernels::OcclusionKernel> kernel;

    // Each mesh file read once, by path. Nodes are never erased, so references stay
    // valid.
    mutable std::mutex files_mutex;
    mutable std::map<std::string, std::unique_ptr<const TriangleMesh>> files_by_path;

    const TriangleMesh& file(const std::string& path) const {
        const std::lock_guard<std::mutex> lock(files_mutex);
        auto it = files_by_path.find(path);
        if (it == files_by_path.end()) {
            it = files_by_path
                     .emplace(path, std::make_unique<const TriangleMesh>(read_ply(path)))
                     .first;
        }
        return *it->second;
    }
};

namespace {

// "OcclusionKernel::create failed: device error: rtcCommitScene:
// RTC_ERROR_OUT_OF_MEMORY: <Embree's text>": the call, the status and, when the ray
// tracer reported one, its first error.
[[noreturn]] void fail(const char* call, kernels::KernelStatus status,
                       const std::string& detail = {}) {
    std::string message = std::string(call) + " failed: " + kernels::to_string(status);
    if (!detail.empty()) message += ": " + detail;
    throw std::runtime_error(message);
}

kernels::TriangleMesh kernel_mesh(const TriangleMesh& mesh) {
    kernels::TriangleMesh out;
    out.vertices.reserve(mesh.vertices.size());
    for (const Eigen::Vector3d& v : mesh.vertices)
        out.vertices.push_back(v.cast<float>());
    out.triangles.reserve(mesh.triangles.size());
    for (const Eigen::Vector3i& t : mesh.triangles) {
        out.triangles.push_back({static_cast<std::uint32_t>(t[0]),
                                 static_cast<std::uint32_t>(t[1]),
                                 static_cast<std::uint32_t>(t[2])});
    }
    return out;
}

// One count_visible call, raw or prepared targets alike, its status turned into an
// exception and its figures into the engine's.
template <typename Targets>
CountMatrix count_visible(const kernels::OcclusionKernel& kernel, const Targets& targets,
                          std::span<const Eigen::Isometry3d> cameras,
                          const CameraModel& camera, VisibilityStats* stats) {
    CountMatrix counts;
    kernels::KernelStats kernel_stats;
    if (const auto status =
            kernel.count_visible(targets, cameras, kernel_camera(camera), &counts,
                                 stats != nullptr ? &kernel_stats : nullptr);
        status != kernels::KernelStatus::kOk) {
        fail("OcclusionKernel::count_visible", status, kernel.error_message());
    }
    if (stats != nullptr) *stats = visibility_stats(kernel_stats);
    return counts;
}

}  // namespace

VisibilityEngine::VisibilityEngine(const Scene& scene, VisibilityOptions options)
    : VisibilityEngine(scene, {}, options) {}

VisibilityEngine::VisibilityEngine(const Scene& scene,
                                   std::map<std::string, TriangleMesh> mesh_files,
                                   VisibilityOptions options)
    : impl_(std::make_unique<Impl>()) {
    for (auto& [path, mesh] : mesh_files) {
        impl_->files_by_path.emplace(
            path, std::make_unique<const TriangleMesh>(std::move(mesh)));
    }
    impl_->elements = scene.elements;
    const int n = static_cast<int>(scene.elements.size());
    impl_->geometry_ids.assign(n, -1);
    impl_->files.assign(n, nullptr);
    kernels::OccluderScene occluders;
    // types.h: boxes take ids 0 .. boxes-1, meshes follow.
    for (int i = 0; i < n; ++i) {
        const Element& element = scene.elements[i];
        if (element.geometry.type == GeometryType::kMesh) continue;
        impl_->geometry_ids[i] = static_cast<int>(occluders.boxes.size());
        occluders.boxes.push_back(kernel_box(oriented_box(element)));
    }
    for (int i = 0; i < n; ++i) {
        const Element& element = scene.elements[i];
        if (element.geometry.type != GeometryType::kMesh) continue;
        const TriangleMesh& file = impl_->file(element.geometry.mesh_file);
        if (!(file.area() > 0.0)) {
            throw InputError(
                element.geometry.mesh_file,
                "element '" + element.id + "': the mesh has no triangle of any area");
        }
        impl_->files[i] = &file;
        impl_->geometry_ids[i] =
            static_cast<int>(occluders.boxes.size() + occluders.meshes.size());
        occluders.meshes.push_back(kernel_mesh(world_mesh(element, file)));
    }
    impl_->mesh_count = static_cast<int>(occluders.meshes.size());
    kernels::KernelOptions kernel_options;
    kernel_options.backend = kernel_backend(options.backend);
    kernel_options.threads = options.threads;
    std::string kernel_error;
    if (const auto status = kernels::OcclusionKernel::create(
            occluders, kernel_options, &impl_->kernel, &kernel_error);
        status != kernels::KernelStatus::kOk) {
        fail("OcclusionKernel::create", status, kernel_error);
    }
}

VisibilityEngine::~VisibilityEngine() = default;
VisibilityEngine::VisibilityEngine(VisibilityEngine&&) noexcept = default;
VisibilityEngine& VisibilityEngine::operator=(VisibilityEngine&&) noexcept = default;

CountMatrix VisibilityKernelAccess::visible_samples(
    const VisibilityEngine& engine, std::span<const kernels::TargetSamples> targets,
    std::span<const Eigen::Isometry3d> cameras, const CameraModel& camera,
    VisibilityStats* stats) {
    return count_visible(*engine.impl_->kernel, targets, cameras, camera, stats);
}

std::shared_ptr<const kernels::PreparedTargetSet> VisibilityKernelAccess::prepare(
    const VisibilityEngine& engine, std::span<const kernels::TargetSamples> targets) {
    std::shared_ptr<const kernels::PreparedTargetSet> prepared;
    if (const auto status = engine.impl_->kernel->prepare(targets, &prepared);
        status != kernels::KernelStatus::kOk) {
        fail("OcclusionKernel::prepare", status);
    }
    return prepared;
}

CountMatrix VisibilityKernelAccess::visible_samples(
    const VisibilityEngine& engine, const kernels::PreparedTargetSet& targets,
    std::span<const Eigen::Isometry3d> cameras, const CameraModel& camera,
    VisibilityStats* stats) {
    return count_visible(*engine.impl_->kernel, targets, cameras, camera, stats);
}

CountMatrix VisibilityEngine::visible_samples(std::span<const SurfaceSamples> targets,
                                              std::span<const Eigen::Isometry3d> cameras,
                                              const CameraModel& camera,
                                              VisibilityStats* stats) const {
    std::vector<kernels::TargetSamples> kernel_targets;
    append_kernel_samples(targets, kernel_targets);
    return VisibilityKernelAccess::visible_samples(*this, kernel_targets, cameras, camera,
                                                   stats);
}

SurfaceSamples VisibilityEngine::element_samples(std::int64_t element) const {
    check_index("element", element, element_count());
    return element_target_samples(impl_->elements[element], impl_->geometry_ids[element],
                                  impl_->files[element]);
}

const TriangleMesh& VisibilityEngine::mesh_file(const std::string& path) const {
    return impl_->file(path);
}

int VisibilityEngine::geometry_id(std::int64_t element) const {
    check_index("element", element, element_count());
    return impl_->geometry_ids[element];
}

int VisibilityEngine::element_count() const {
    return static_cast<int>(impl_->elements.size());
}

int VisibilityEngine::mesh_count() const { return impl_->mesh_count; }

}  // namespace deltaseek
