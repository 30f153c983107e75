#pragma once

// The median of a set of figures (the mean of the two middle ones for an even count),
// as numpy.median and Python's statistics.median; nullopt for none. One rule for the
// study's medians and the comparison's tie spreads.
#include <algorithm>
#include <optional>
#include <vector>

namespace deltaseek {

inline std::optional<double> median(std::vector<double> values) {
    if (values.empty()) return std::nullopt;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace deltaseek
