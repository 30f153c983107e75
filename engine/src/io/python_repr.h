#pragma once

#include <string>

namespace deltaseek {

// `value` as CPython's repr(float) writes it: the shortest digits that read back to
// the same double, in fixed notation for decimal exponents -4..15 (always with a
// fraction: 1.0, 0.001) and as 1e-05 / 1.5e+16 otherwise; inf, -inf and nan as
// .inf, -.inf and .nan (YAML). For messages and the text the reference builds with
// str(float); a number in a YAML file is written by pyyaml_float (pyyaml_scalar.h),
// which also puts the ".0" PyYAML needs before a dotless exponent (4.0e-06).
std::string python_repr(double value);

// CPython's round(value, digits) for a float: the decimal with `digits` places nearest
// to the exact binary value (ties, which only exact binary halves can be, to even),
// read back as a double. glibc's "%.*f" rounds the exact value the same way.
double python_round(double value, int digits);

}  // namespace deltaseek
