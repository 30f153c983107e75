#pragma once

#include <cmath>

namespace deltaseek {

// x rounded to `digits` decimals, so JSON prints 6.796055 and never
// 6.796055000000001; -0 comes back as 0.
inline double rounded_to(double x, int digits) {
    const double scale = std::pow(10.0, digits);
    const double r = std::round(x * scale) / scale;
    return r == 0.0 ? 0.0 : r;
}

}  // namespace deltaseek
