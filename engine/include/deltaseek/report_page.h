#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "deltaseek/provenance.h"

namespace deltaseek {

// What every report folder (study, compare, replay --out DIR) shares: its figures,
// the provenance block of its Markdown report and index.html. Pure functions: the
// bytes depend on the arguments alone.

// One SVG figure: file name inside the output folder ("figure_envelope.svg"; every
// figure is named figure_<what>.svg), the human title, and the complete SVG document.
struct Figure {
    std::string file_name;
    std::string title;
    std::string svg;
};

// The "## Provenance" section every Markdown report ends with: the deltaseek version
// and commit, the command, each input file with its role, path and the first 12 hex
// digits of its SHA-256, and the options that changed results (the JSON header's
// inputs, docs/schemas/provenance.schema.json).
std::string provenance_markdown(const Provenance& provenance);

// A Markdown report as one self-contained HTML5 page (index.html): `title` in <title>,
// the report's headings, paragraphs, two-level lists and pipe tables, and each image
// line ![alt](file) as a figure: inline SVG when `figures` holds that file, else an
// <img> link. No external assets, no JavaScript.
std::string report_html(std::string_view title, const std::string& markdown,
                        const std::vector<Figure>& figures);

}  // namespace deltaseek
