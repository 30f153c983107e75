#pragma once

#include <string>

namespace deltaseek {

// How PyYAML's safe_dump writes a scalar, for every file deltaseek writes in the
// reference's YAML schemas (the reference's tools write and read them with PyYAML,
// YAML 1.1), so that PyYAML reads back the same values.

// A float as representer.py's represent_float writes it: repr(value), with ".0" put
// before the exponent when it has no dot (4e-06 -> 4.0e-06, 1e+16 -> 1.0e+16: YAML
// 1.1's float needs a dot, and PyYAML reads a bare 4e-06 as a string), and .inf,
// -.inf, .nan. An integral value keeps its ".0" (2.0): still a float.
std::string pyyaml_float(double value);

// A string in block context: plain when PyYAML writes it plain (printable ASCII that
// its resolver reads back as a string: not 123, 1.5, yes, null, 2001-12-14, ...),
// else single-quoted, or double-quoted with PyYAML's escapes when not printable ASCII.
std::string pyyaml_string(const std::string& text);

// Whether PyYAML reads `text`, written plain, back as this string: false for what
// its resolver takes as a bool, int, float, null, timestamp or merge key (123, 1.5,
// yes, ~, 2001-12-14, <<) and for "". Emitters that quote for syntax only (yaml-cpp)
// must quote the rest themselves.
bool pyyaml_reads_as_string(const std::string& text);

}  // namespace deltaseek
