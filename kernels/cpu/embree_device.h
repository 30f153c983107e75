#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "cpu/segment_batch.h"
#include "deltaseek/kernels/types.h"

// The Embree adapter: the one file pair that talks to Embree (the .cpp includes
// <embree3/rtcore.h>; this header does not, so an Embree 4 port is one .cpp). See the
// note at the top of embree_device.cpp for what Embree 4 changes.
namespace deltaseek::kernels::cpu {

enum class RayMode {
    kPackets,  // rtcOccluded4/8/16 at the device's widest native width
    kSingle,   // plain rtcOccluded1 loop: the benchmark baseline
};

// How a segment's own geometry is kept from blocking it, on the one shared BVH.
enum class Exclusion {
    kAuto,    // ray masks with at most 32 geometries, else the occlusion filter
    kFilter,  // always the occlusion filter (any geometry count; slower packets)
};

// One device and one committed scene: every box as 12 triangles (geometry id = box
// index), then every mesh (id = boxes + mesh index). Exclusion of a segment's own
// geometry: with at most 32 geometries, geometry g has mask bit g and a ray clears its
// excluded geometry's bit; otherwise an occlusion filter rejects hits whose geomID
// equals the ray's id field. Boxes are solids, as in the scalar backend
// (cpu/solid_boxes.h).
class EmbreeScene {
  public:
    // threads goes to the device config ("threads=N"). Inputs must be valid. Returns
    // kDeviceError / kOutOfMemory with the first error Embree reported; *error, when
    // given, then receives its text as first_error_message() words it.
    [[nodiscard]] static KernelStatus create(const OccluderScene& scene, int threads,
                                             std::unique_ptr<EmbreeScene>* out,
                                             Exclusion exclusion = Exclusion::kAuto,
                                             std::string* error = nullptr) noexcept;
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // occluded[i] = 1 when the segment origin -> (x[i], y[i], z[i]), trimmed by clearance
    // at both ends, meets geometry other than excluded[i] (a box's volume, a mesh's
    // triangles); else 0. A segment shorter than 2 * clearance is empty and never
    // occluded. const and thread-safe.
    void occluded(const SegmentBatch& batch, double clearance, RayMode mode,
                  std::uint8_t* occluded) const noexcept;

    int packet_width() const noexcept;  // 16, 8, 4, or 1 without native packets
    bool excludes_by_mask() const noexcept;
    // kOk, or the status of the first error Embree reported (at build or in a query).
    KernelStatus first_error() const noexcept;
    // That error as "CALL: RTC_ERROR_NAME: Embree's text", CALL the Embree call the
    // adapter was making (rtcCommitScene, ...; rtcOccluded for any query); "" when none.
    const char* first_error_message() const noexcept;

    // Test hook (tests/kernels/embree_device_test.cpp): when set, create() calls it with
    // each new device (an RTCDevice), its error callback installed, just before its
    // rtcGetDeviceProperty queries, so a test can make Embree report a real error there.
    // nullptr (the default): none. Not thread-safe; for tests only.
    using DeviceHook = void (*)(void* device);
    static void set_device_hook_for_testing(DeviceHook hook) noexcept;

  private:
    struct Impl;
    explicit EmbreeScene(std::unique_ptr<Impl> impl) noexcept;
    std::unique_ptr<Impl> impl_;
};

}  // namespace deltaseek::kernels::cpu
