#pragma once

#include <string>

namespace deltaseek {

// `value` as CPython's repr(float) writes it: the shortest digits that read back to
// the same double, in fixed notation for decimal exponents -4..15 (always with a
// fraction: 1.0, 0.001) and as 1e-05 / 1.5e+16 otherwise; inf, -inf and nan as
// inf, -inf and nan. For messages and text the reference builds with str(float);
// numbers in YAML files go through pyyaml_float (pyyaml_scalar.h).
std::string python_repr(double value);

// CPython's round(value, digits) for a float: the decimal with `digits` places nearest
// to the exact binary value (ties, which only exact binary halves can be, to even),
// read back as a double. glibc's "%.*f" rounds the exact value the same way.
double python_round(double value, int digits);

}  // namespace deltaseek
