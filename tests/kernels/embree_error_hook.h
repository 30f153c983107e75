#pragma once

#include <embree3/rtcore.h>

#include "cpu/embree_device.h"

// A real Embree error on demand, through EmbreeScene's device hook: Embree rejects an
// unknown device property with RTC_ERROR_INVALID_ARGUMENT and its own text.
namespace deltaseek::kernels::kernel_testing {

inline constexpr const char* kEmbreeText = "unknown readable property";

inline void query_unknown_property(void* device) {
    rtcGetDeviceProperty(static_cast<RTCDevice>(device),
                         static_cast<RTCDeviceProperty>(123456));
}

// The device create() made last, to provoke an error after the build (in queries).
inline void* last_device = nullptr;
inline void remember_device(void* device) { last_device = device; }

// Installs a hook for one scope: a failing test does not leave it behind.
class ScopedDeviceHook {
  public:
    explicit ScopedDeviceHook(cpu::EmbreeScene::DeviceHook hook) {
        cpu::EmbreeScene::set_device_hook_for_testing(hook);
    }
    ~ScopedDeviceHook() {
        cpu::EmbreeScene::set_device_hook_for_testing(nullptr);
        last_device = nullptr;
    }
    ScopedDeviceHook(const ScopedDeviceHook&) = delete;
    ScopedDeviceHook& operator=(const ScopedDeviceHook&) = delete;
};

}  // namespace deltaseek::kernels::kernel_testing
