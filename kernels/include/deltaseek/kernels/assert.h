#pragma once

#include <cstdio>
#include <cstdlib>

// DS_ASSERT(cond, msg): an invariant the code relies on inside its loops, where a public
// entry point has already checked its inputs (docs/style.md, "Invariants are asserted";
// pbrt-v4's DCHECK). On when DELTASEEK_ASSERTS is 1, which CMake defines in the sanitizer
// builds (DELTASEEK_SANITIZE=ON, the asan preset); otherwise, as in Release, the macro
// compiles to nothing and `cond` is not evaluated (it stays behind a constant `false &&`,
// so names used only by an assert are not "unused"). A failed assert prints
// "FILE:LINE: DS_ASSERT(cond) failed: msg" on stderr and aborts: no exception and no
// allocation, so it is safe in noexcept kernels and inside OpenMP regions.
//
// In kernels/include so that kernels and engine can both include it (kernels never
// include engine/, docs/architecture.md "Who includes whom"); not installed, as it is no
// part of the library's API. `msg` is a string literal saying what should hold.
namespace deltaseek::detail {

[[noreturn]] inline void assert_failed(const char* file, int line, const char* condition,
                                       const char* message) noexcept {
    std::fprintf(stderr, "%s:%d: DS_ASSERT(%s) failed: %s\n", file, line, condition,
                 message);
    std::fflush(stderr);
    std::abort();
}

}  // namespace deltaseek::detail

#if defined(DELTASEEK_ASSERTS) && DELTASEEK_ASSERTS
#define DS_ASSERT(cond, msg)       \
    ((cond) ? static_cast<void>(0) \
            : ::deltaseek::detail::assert_failed(__FILE__, __LINE__, #cond, msg))
#else
#define DS_ASSERT(cond, msg) static_cast<void>(false && (cond))
#endif
