#include "deltaseek/kernels/types.h"

namespace deltaseek::kernels {

const char* to_string(KernelStatus status) {
    switch (status) {
        case KernelStatus::kOk:
            return "ok";
        case KernelStatus::kInvalidArgument:
            return "invalid argument";
        case KernelStatus::kDeviceError:
            return "device error";
        case KernelStatus::kOutOfMemory:
            return "out of memory";
    }
    return "unknown kernel status";
}

}  // namespace deltaseek::kernels
