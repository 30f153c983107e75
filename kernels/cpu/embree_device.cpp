// Embree 3 adapter. An Embree 4 port changes this file only:
//  - include <embree4/rtcore.h> and link embree4 (find_package(embree 4)).
//  - The default geometry mask becomes 0x1 (Embree 3: 0xFFFFFFFF). attach_triangles sets
//    every geometry's mask explicitly (bit g, or 0xFFFFFFFF in filter mode), so nothing
//    rests on the default; make_segment_ray never leaves a ray mask at zero.
//  - rtcOccluded1/4/8/16 take (scene, ray, RTCOccludedArguments*) instead of
//    (scene, RTCIntersectContext*, ray): init with rtcInitOccludedArguments, put
//    RTC_RAY_QUERY_FLAG_COHERENT in args.flags (was the context flag
//    RTC_INTERSECT_CONTEXT_FLAG_COHERENT); RTCIntersectContext becomes
//    RTCRayQueryContext (args.context), also in RTCFilterFunctionNArguments.
//  - Geometry filter functions still run on the CPU by default (args.feature_mask
//    defaults to all features); keep RTC_FEATURE_FLAG_FILTER_FUNCTION in it if a mask is
//    ever set.
//  - The stream calls (rtcOccluded1M, rtcOccludedNM) are gone; we do not use them.
#include "cpu/embree_device.h"

#include "deltaseek/kernels/occlusion_kernel.h"

#include "cpu/solid_boxes.h"
#include "deltaseek/kernels/assert.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace deltaseek::kernels::cpu {
namespace {

const char* error_name(int code) {
    switch (code) {
        case RTC_ERROR_NONE:
            return "RTC_ERROR_NONE";
        case RTC_ERROR_INVALID_ARGUMENT:
            return "RTC_ERROR_INVALID_ARGUMENT";
        case RTC_ERROR_INVALID_OPERATION:
            return "RTC_ERROR_INVALID_OPERATION";
        case RTC_ERROR_OUT_OF_MEMORY:
            return "RTC_ERROR_OUT_OF_MEMORY";
        case RTC_ERROR_UNSUPPORTED_CPU:
            return "RTC_ERROR_UNSUPPORTED_CPU";
        case RTC_ERROR_CANCELLED:
            return "RTC_ERROR_CANCELLED";
        default:
            return "RTC_ERROR_UNKNOWN";
    }
}

// Written by Embree's error callback from any thread: the first error wins. `call` is
// the Embree call the adapter is making (set by create, "rtcOccluded" once committed).
struct ErrorSink {
    std::atomic<int> code{RTC_ERROR_NONE};
    std::atomic<const char*> call{"rtcNewDevice"};
    std::atomic<bool> message_ready{false};
    std::array<char, 512> message{};
};

// Never throws through Embree's C frames: formats into a fixed buffer, no allocation.
void record_error(void* user, RTCError code, const char* text) noexcept {
    auto* sink = static_cast<ErrorSink*>(user);
    int expected = RTC_ERROR_NONE;
    if (sink->code.compare_exchange_strong(expected, static_cast<int>(code))) {
        std::snprintf(sink->message.data(), sink->message.size(), "%s: %s: %s",
                      sink->call.load(), error_name(code),
                      text != nullptr ? text : "(no text)");
        sink->message_ready.store(true, std::memory_order_release);
    }
}

// Copies the error text out of a scene that is about to be discarded.
void copy_error(const char* text, std::string* error) noexcept {
    if (error == nullptr) return;
    try {
        *error = text;
    } catch (...) {
        // No memory for the text: the status still says what failed.
    }
}

EmbreeScene::DeviceHook device_hook = nullptr;

KernelStatus status_from(int code) {
    if (code == RTC_ERROR_NONE) return KernelStatus::kOk;
    if (code == RTC_ERROR_OUT_OF_MEMORY) return KernelStatus::kOutOfMemory;
    return KernelStatus::kDeviceError;
}

// Filter mode: a hit on the ray's own excluded geometry is no occlusion; reject it and
// go on. The excluded id travels in ray.id (make_segment_ray), so one shared BVH serves
// every target.
void skip_excluded_geometry(const RTCFilterFunctionNArguments* args) {
    const unsigned n = args->N;
    for (unsigned i = 0; i < n; ++i) {
        if (args->valid[i] == 0) continue;
        if (RTCHitN_geomID(args->hit, n, i) == RTCRayN_id(args->ray, n, i)) {
            args->valid[i] = 0;
        }
    }
}

// Mask mode (at most 32 geometries): geometry g carries mask bit g.
constexpr int kMaskBits = 32;

// Every field of one segment ray, in one place. Debian's Embree has ray masks compiled
// in, and a zero mask hits nothing (Open3D's bug): the mask is 0xFFFFFFFF, or in mask
// mode every bit but the excluded geometry's. docs/model.md §5.4: the unit direction
// runs from tnear = clearance to tfar = length - clearance.
RTCRay make_segment_ray(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                        double clearance, std::int32_t excluded_geometry,
                        bool exclude_by_mask) {
    const Eigen::Vector3d delta = to - from;
    const double length = delta.norm();
    const Eigen::Vector3d direction =
        length > 0.0 ? Eigen::Vector3d(delta / length) : Eigen::Vector3d::UnitX();
    RTCRay ray;
    ray.org_x = static_cast<float>(from.x());
    ray.org_y = static_cast<float>(from.y());
    ray.org_z = static_cast<float>(from.z());
    ray.tnear = static_cast<float>(clearance);
    ray.dir_x = static_cast<float>(direction.x());
    ray.dir_y = static_cast<float>(direction.y());
    ray.dir_z = static_cast<float>(direction.z());
    ray.time = 0.0f;
    ray.tfar = static_cast<float>(length - clearance);
    ray.mask = exclude_by_mask && excluded_geometry >= 0 && excluded_geometry < kMaskBits
                   ? ~(1u << static_cast<unsigned>(excluded_geometry))
                   : 0xFFFFFFFFu;
    ray.id = static_cast<unsigned>(excluded_geometry);  // -1: 0xFFFFFFFF, never a geomID
    ray.flags = 0;
    return ray;
}

// What one batch is traced against.
struct Tracing {
    RTCScene scene;
    bool exclude_by_mask;
    double clearance;
    const SegmentBatch* batch;

    RTCRay ray(std::int32_t i) const {
        return make_segment_ray(batch->origin,
                                Eigen::Vector3d(batch->x[i], batch->y[i], batch->z[i]),
                                clearance, batch->excluded[i], exclude_by_mask);
    }
};

// A segment shorter than 2 * clearance is empty: not traced, not occluded.
bool is_traceable(const RTCRay& ray) { return ray.tnear <= ray.tfar; }
bool was_occluded(float tfar) { return tfar == -std::numeric_limits<float>::infinity(); }

template <typename Packet>
void set_lane(const RTCRay& ray, int lane, Packet* packet) {
    packet->org_x[lane] = ray.org_x;
    packet->org_y[lane] = ray.org_y;
    packet->org_z[lane] = ray.org_z;
    packet->tnear[lane] = ray.tnear;
    packet->dir_x[lane] = ray.dir_x;
    packet->dir_y[lane] = ray.dir_y;
    packet->dir_z[lane] = ray.dir_z;
    packet->time[lane] = ray.time;
    packet->tfar[lane] = ray.tfar;
    packet->mask[lane] = ray.mask;
    packet->id[lane] = ray.id;
    packet->flags[lane] = ray.flags;
}

void trace_singles(const Tracing& tracing, std::int32_t begin, std::int32_t end,
                   std::uint8_t* occluded) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::int32_t i = begin; i < end; ++i) {
        RTCRay ray = tracing.ray(i);
        if (!is_traceable(ray)) {
            occluded[i] = 0;
            continue;
        }
        rtcOccluded1(tracing.scene, &context, &ray);
        occluded[i] = was_occluded(ray.tfar) ? 1 : 0;
    }
}

// One packet of up to N segments starting at `begin`; inactive lanes are masked off.
template <int N, typename Packet>
void trace_packet(const Tracing& tracing, RTCIntersectContext* context,
                  void (*occluded_n)(const int*, RTCScene, RTCIntersectContext*, Packet*),
                  std::int32_t begin, std::uint8_t* occluded) {
    DS_ASSERT(0 <= begin && begin < tracing.batch->count,
              "a packet starts at a segment of the batch");
    const int lanes =
        static_cast<int>(std::min<std::int32_t>(N, tracing.batch->count - begin));
    Packet packet;
    alignas(4 * N) int valid[N];
    const RTCRay first = tracing.ray(begin);
    bool any = false;
    for (int lane = 0; lane < N; ++lane) {
        // Inactive lanes repeat the first ray: finite values, masked off.
        const RTCRay ray = lane > 0 && lane < lanes ? tracing.ray(begin + lane) : first;
        const bool active = lane < lanes && is_traceable(ray);
        valid[lane] = active ? -1 : 0;
        any = any || active;
        set_lane(ray, lane, &packet);
    }
    if (any) occluded_n(valid, tracing.scene, context, &packet);
    for (int lane = 0; lane < lanes; ++lane) {
        occluded[begin + lane] =
            valid[lane] != 0 && was_occluded(packet.tfar[lane]) ? 1 : 0;
    }
}

void trace_packets(const Tracing& tracing, int width, std::uint8_t* occluded) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    // All rays of a batch leave one camera: coherent.
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const std::int32_t count = tracing.batch->count;
    std::int32_t begin = 0;
    while (begin < count) {
        const std::int32_t left = count - begin;
        // Full packets at the native width; the tail takes the narrowest packet that
        // holds it, and a lone ray goes single.
        if (left == 1) {
            trace_singles(tracing, begin, begin + 1, occluded);
            return;
        }
        if (width >= 16 && left > 8) {
            trace_packet<16, RTCRay16>(tracing, &context, rtcOccluded16, begin, occluded);
            begin += 16;
        } else if (width >= 8 && left > 4) {
            trace_packet<8, RTCRay8>(tracing, &context, rtcOccluded8, begin, occluded);
            begin += 8;
        } else {
            trace_packet<4, RTCRay4>(tracing, &context, rtcOccluded4, begin, occluded);
            begin += 4;
        }
    }
}

}  // namespace

struct EmbreeScene::Impl {
    ErrorSink errors;  // declared first: outlives the device it listens to
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    int packet_width = 1;
    bool exclude_by_mask = false;
    SolidBoxes solid_boxes;

    ~Impl() {
        if (scene != nullptr) rtcReleaseScene(scene);
        if (device != nullptr) rtcReleaseDevice(device);
    }

    bool failed() const { return errors.code.load() != RTC_ERROR_NONE; }

    // One triangle geometry with id `id`, set up for exclusion, attached and committed.
    void calling(const char* call) { errors.call.store(call); }

    bool attach_triangles(unsigned id, const std::vector<float>& vertices,
                          const std::vector<unsigned>& indices) {
        DS_ASSERT(vertices.size() % 3 == 0 && indices.size() % 3 == 0,
                  "three floats per vertex, three indices per triangle");
        calling("rtcNewGeometry");
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        if (geometry == nullptr) return false;
        calling("rtcSetNewGeometryBuffer");
        auto* vertex_buffer = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
            vertices.size() / 3));
        auto* index_buffer = static_cast<unsigned*>(
            rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                    3 * sizeof(unsigned), indices.size() / 3));
        if (vertex_buffer != nullptr && index_buffer != nullptr) {
            std::copy(vertices.begin(), vertices.end(), vertex_buffer);
            std::copy(indices.begin(), indices.end(), index_buffer);
            calling("rtcSetGeometryBuildQuality");
            rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_HIGH);
            calling("rtcSetGeometryMask");
            if (exclude_by_mask) {
                rtcSetGeometryMask(geometry, 1u << id);
            } else {
                rtcSetGeometryMask(geometry, 0xFFFFFFFFu);
                calling("rtcSetGeometryOccludedFilterFunction");
                rtcSetGeometryOccludedFilterFunction(geometry, skip_excluded_geometry);
            }
            calling("rtcCommitGeometry");
            rtcCommitGeometry(geometry);
            calling("rtcAttachGeometryByID");
            rtcAttachGeometryByID(scene, geometry, id);
        }
        rtcReleaseGeometry(geometry);
        return !failed();
    }
};

EmbreeScene::EmbreeScene(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
EmbreeScene::~EmbreeScene() = default;

void EmbreeScene::set_device_hook_for_testing(DeviceHook hook) noexcept {
    device_hook = hook;
}

KernelStatus EmbreeScene::create(const OccluderScene& scene, int threads,
                                 std::unique_ptr<EmbreeScene>* out, Exclusion exclusion,
                                 std::string* error) noexcept {
    try {
        auto impl = std::make_unique<Impl>();
        // The first error Embree reported, its text carried out before impl goes.
        const auto failure = [&impl, error] {
            const int code = impl->errors.code.load();
            if (code == RTC_ERROR_NONE) {  // a null handle with no error reported
                copy_error((std::string(impl->errors.call.load()) +
                            ": failed, Embree reported no error")
                               .c_str(),
                           error);
                return KernelStatus::kDeviceError;
            }
            copy_error(impl->errors.message.data(), error);
            return status_from(code);
        };
        impl->solid_boxes = SolidBoxes(scene.boxes);
        // Masks skip excluded geometry inside traversal; the filter costs a callback per
        // candidate hit (packets about 13 % slower on Hall B).
        impl->exclude_by_mask =
            exclusion == Exclusion::kAuto && scene.boxes.size() + scene.meshes.size() <=
                                                 static_cast<std::size_t>(kMaskBits);
        // Open3D's rtcNewDevice(NULL) took every core (#5384): the count is ours.
        const std::string config = "threads=" + std::to_string(std::max(1, threads));
        impl->device = rtcNewDevice(config.c_str());
        if (impl->device == nullptr) {
            // No device, no callback: Embree gives the code alone.
            const int code = rtcGetDeviceError(nullptr);
            copy_error((std::string("rtcNewDevice: ") + error_name(code)).c_str(), error);
            return status_from(code == RTC_ERROR_NONE ? RTC_ERROR_UNKNOWN : code);
        }
        rtcSetDeviceErrorFunction(impl->device, record_error, &impl->errors);
        impl->calling("rtcGetDeviceProperty");
        if (device_hook != nullptr) device_hook(impl->device);
        const bool supported =
            impl->exclude_by_mask
                ? rtcGetDeviceProperty(impl->device,
                                       RTC_DEVICE_PROPERTY_RAY_MASK_SUPPORTED) != 0
                : rtcGetDeviceProperty(
                      impl->device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) != 0;
        if (impl->failed()) return failure();
        if (!supported) {  // no way to exclude geometry
            copy_error(impl->exclude_by_mask
                           ? "rtcGetDeviceProperty: the device has no ray masks"
                           : "rtcGetDeviceProperty: the device has no filter functions",
                       error);
            return KernelStatus::kDeviceError;
        }
        if (rtcGetDeviceProperty(impl->device,
                                 RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) {
            impl->packet_width = 16;
        } else if (rtcGetDeviceProperty(impl->device,
                                        RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) {
            impl->packet_width = 8;
        } else if (rtcGetDeviceProperty(impl->device,
                                        RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) {
            impl->packet_width = 4;
        }

        if (impl->failed()) return failure();
        impl->calling("rtcNewScene");
        impl->scene = rtcNewScene(impl->device);
        if (impl->scene == nullptr || impl->failed()) return failure();
        // Watertight triangle tests: a segment must not slip between a face's two
        // triangles.
        impl->calling("rtcSetSceneFlags");
        rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST);
        impl->calling("rtcSetSceneBuildQuality");
        rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_HIGH);

        // Boxes as 12 triangles over their 8 corners; corner bit 0/1/2 = +x/+y/+z half.
        static constexpr std::array<unsigned, 36> kBoxTriangles = {
            0, 2, 6, 0, 6, 4,  // -x
            1, 5, 7, 1, 7, 3,  // +x
            0, 4, 5, 0, 5, 1,  // -y
            2, 3, 7, 2, 7, 6,  // +y
            0, 1, 3, 0, 3, 2,  // -z
            4, 6, 7, 4, 7, 5,  // +z
        };
        const std::vector<unsigned> box_indices(kBoxTriangles.begin(),
                                                kBoxTriangles.end());
        std::vector<float> vertices;
        std::vector<unsigned> indices;
        unsigned id = 0;
        for (const OrientedBox& box : scene.boxes) {
            vertices.clear();
            for (int corner = 0; corner < 8; ++corner) {
                const Eigen::Vector3d local((corner & 1) ? 1.0 : -1.0,
                                            (corner & 2) ? 1.0 : -1.0,
                                            (corner & 4) ? 1.0 : -1.0);
                const Eigen::Vector3d p =
                    box.center + box.rotation * local.cwiseProduct(box.half_extents);
                vertices.push_back(static_cast<float>(p.x()));
                vertices.push_back(static_cast<float>(p.y()));
                vertices.push_back(static_cast<float>(p.z()));
            }
            if (!impl->attach_triangles(id++, vertices, box_indices)) return failure();
        }
        for (const TriangleMesh& mesh : scene.meshes) {
            const unsigned mesh_id = id++;
            if (mesh.triangles.empty())
                continue;  // nothing to hit; the id stays reserved
            vertices.clear();
            indices.clear();
            for (const Eigen::Vector3f& v : mesh.vertices) {
                vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
            }
            for (const auto& t : mesh.triangles)
                indices.insert(indices.end(), t.begin(), t.end());
            if (!impl->attach_triangles(mesh_id, vertices, indices)) return failure();
        }
        // Commit at build time: queries are const and never commit (Open3D #6050).
        impl->calling("rtcCommitScene");
        rtcCommitScene(impl->scene);
        if (impl->failed()) return failure();
        impl->calling("rtcOccluded");  // from here on, errors come from queries
        out->reset(new EmbreeScene(std::move(impl)));
        return KernelStatus::kOk;
    } catch (const std::bad_alloc&) {
        return KernelStatus::kOutOfMemory;
    } catch (...) {
        return KernelStatus::kDeviceError;
    }
}

void EmbreeScene::occluded(const SegmentBatch& batch, double clearance, RayMode mode,
                           std::uint8_t* occluded) const noexcept {
    if (batch.count <= 0) return;
    const Tracing tracing{impl_->scene, impl_->exclude_by_mask, clearance, &batch};
    if (mode == RayMode::kSingle || impl_->packet_width < 4) {
        trace_singles(tracing, 0, batch.count, occluded);
    } else {
        trace_packets(tracing, impl_->packet_width, occluded);
    }
    impl_->solid_boxes.mark_interior_segments(batch, clearance, occluded);
}

int EmbreeScene::packet_width() const noexcept { return impl_->packet_width; }
bool EmbreeScene::excludes_by_mask() const noexcept { return impl_->exclude_by_mask; }

KernelStatus EmbreeScene::first_error() const noexcept {
    return status_from(impl_->errors.code.load());
}

const char* EmbreeScene::first_error_message() const noexcept {
    return impl_->errors.message_ready.load(std::memory_order_acquire)
               ? impl_->errors.message.data()
               : "";
}

}  // namespace deltaseek::kernels::cpu

namespace deltaseek::kernels {

const char* ray_tracer_version() noexcept { return "Embree " RTC_VERSION_STRING; }

}  // namespace deltaseek::kernels
