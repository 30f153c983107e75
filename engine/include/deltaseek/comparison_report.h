#pragma once

#include <string>
#include <vector>

#include "deltaseek/comparison.h"
#include "deltaseek/file_set.h"
#include "deltaseek/provenance.h"
#include "deltaseek/report_page.h"

namespace deltaseek {

// The comparison's JSON (docs/compare.md, docs/schemas/compare.schema.json): the
// provenance header every JSON output starts with (schema_version, deltaseek, command,
// inputs), then scene, seeds, budget, runs and summary.
std::string comparison_json(const Provenance& provenance, const ComparisonResult& result);

// The comparison's figures (docs/compare.md), SVG 1.1, bytes depending on the result
// alone. Curves: one panel per distance model, the detection curve of every planner
// (arm `all` when run, else the first arm) with a mean ± SD band. Arm: the final
// rate mean ± SD of every planner with all postures and with the arm frozen, on the
// first distance model (grid when run); empty when only one arm setting was run.
std::string comparison_curves_svg(const ComparisonResult& result);
std::string comparison_arm_svg(const ComparisonResult& result);

// The figures compare --out writes: figure_compare_curves.svg and, with both arm
// settings, figure_compare_arm.svg.
std::vector<Figure> comparison_figures(const ComparisonResult& result);

// compare.md: the table (comparison_table()), the figures as image lines and the
// provenance block.
std::string comparison_markdown(const Provenance& provenance,
                                const ComparisonResult& result);

// What `compare --out DIR` writes: compare.json, compare.csv, compare.md, index.html
// (compare.md as a page, figures inline) and the figures.
FileSet comparison_files(const Provenance& provenance, const ComparisonResult& result);

}  // namespace deltaseek
