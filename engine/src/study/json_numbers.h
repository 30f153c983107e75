#pragma once

#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "io/rounded.h"

namespace deltaseek::jsonfmt {

// x rounded to `digits` decimals (io/rounded.h).
inline double rounded(double x, int digits = 6) { return rounded_to(x, digits); }

template <typename Derived>
nlohmann::ordered_json rounded(const Eigen::MatrixBase<Derived>& v, int digits = 6) {
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(rounded(v(i), digits));
    return out;
}

}  // namespace deltaseek::jsonfmt
