#pragma once

#include <string>

#include "deltaseek/atomic_file.h"
#include "deltaseek/comparison.h"

namespace deltaseek {

// The comparison's figures (docs/compare.md), SVG 1.1, bytes depending on the result
// alone. Curves: one panel per distance model, the detection curve of every planner
// (arm `all` when run, else the first arm) with a mean +- SD band. Arm: the final
// rate mean +- SD of every planner with all postures and with the arm frozen, on the
// first distance model (grid when run); empty when only one arm setting was run.
std::string comparison_curves_svg(const ComparisonResult& result);
std::string comparison_arm_svg(const ComparisonResult& result);

// What `compare --out DIR` writes: compare.json, compare.csv, compare.md,
// compare_curves.svg and (with both arm settings) compare_arm.svg.
FileSet comparison_files(const ComparisonResult& result);

}  // namespace deltaseek
