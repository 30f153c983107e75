// libFuzzer target: the manifest loader (see fuzz_loaders.h). Built with
// -DDELTASEEK_FUZZ=ON.
#include <cstddef>
#include <cstdint>

#include "fuzz_loaders.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    deltaseek::fuzz::call_manifest(data, size);
    return 0;
}
