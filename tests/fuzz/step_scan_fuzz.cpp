// libFuzzer target: the step_scan loader (see fuzz_loaders.h). Built with
// -DDELTASEEK_FUZZ=ON.
#include <cstddef>
#include <cstdint>

#include "fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    deltaseek::fuzz::call_step_scan(data, size);
    return 0;
}
