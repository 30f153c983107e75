#pragma once

// Helpers for the commands' text output. Header-only so that the unit tests check
// them without the command-line program.
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>

namespace deltaseek::cli {

// `value`, or +0.0 when it would print as zero with `decimals` digits, so that a
// printf never writes "-0.000" (negative zero, or -0.0001 at three decimals).
inline double clean_zero(double value, int decimals) {
    if (!std::isfinite(value) || !std::signbit(value)) return value;
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    for (const char* c = buffer; *c != '\0'; ++c) {
        if (*c >= '1' && *c <= '9') return value;
    }
    return 0.0;
}

// printf onto the end of `out`.
#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
inline void
appendf(std::string& out, const char* format, ...) {
    va_list args;
    va_start(args, format);
    va_list copy;
    va_copy(copy, args);
    const int size = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (size > 0) {
        const std::size_t old = out.size();
        out.resize(old + static_cast<std::size_t>(size) + 1);
        std::vsnprintf(out.data() + old, static_cast<std::size_t>(size) + 1, format,
                       args);
        out.resize(old + static_cast<std::size_t>(size));
    }
    va_end(args);
}

}  // namespace deltaseek::cli
