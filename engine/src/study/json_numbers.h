#pragma once

#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace deltaseek::jsonfmt {

// x rounded to `digits` decimals, so JSON prints 6.796055 and never
// 6.796055000000001; -0 prints as 0.
inline double rounded(double x, int digits = 6) {
    const double scale = std::pow(10.0, digits);
    const double r = std::round(x * scale) / scale;
    return r == 0.0 ? 0.0 : r;
}

template <typename Derived>
nlohmann::ordered_json rounded(const Eigen::MatrixBase<Derived>& v, int digits = 6) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(rounded(v(i), digits));
    return out;
}

}  // namespace deltaseek::jsonfmt
