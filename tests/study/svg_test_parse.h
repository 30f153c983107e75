#pragma once

// Reads back what svg::Document wrote, for layout tests: text elements with their
// measured boxes (svg::text_width, the writer's own measure), and attributes.

#include <regex>
#include <string>
#include <vector>

#include "study/svg_writer.h"

namespace deltaseek::test {

inline std::string attribute_of(const std::string& element, const std::string& name) {
    const std::regex re(" " + name + "=\"([^\"]*)\"");
    std::smatch m;
    return std::regex_search(element, m, re) ? m[1].str() : std::string();
}

struct SvgText {
    double x0, y0, x1, y1;  // px box, by svg::text_width
    std::string content, fill;
    bool rotated;
};

// Every <text> of `svg` (halo copies, fill #ffffff, left out) with its box.
inline std::vector<SvgText> svg_texts(const std::string& svg) {
    std::vector<SvgText> out;
    const std::regex re("<text([^>]*)>([^<]*)</text>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re);
         it != std::sregex_iterator(); ++it) {
        const std::string attrs = (*it)[1].str();
        const std::string fill = attribute_of(attrs, "fill");
        if (fill == "#ffffff") continue;
        std::string content = (*it)[2].str();
        // Entities count as one character each.
        content = std::regex_replace(content, std::regex("&[a-z]+;"), "_");
        const double x = std::stod(attribute_of(attrs, "x"));
        const double y = std::stod(attribute_of(attrs, "y"));
        const double size = std::stod(attribute_of(attrs, "font-size"));
        const bool bold = attribute_of(attrs, "font-weight") == "bold";
        const std::string anchor = attribute_of(attrs, "text-anchor");
        const double w = svg::text_width(content, size, bold);
        const double x0 = anchor == "middle" ? x - w / 2.0 : anchor == "end" ? x - w : x;
        out.push_back({x0, y - 0.8 * size, x0 + w, y + 0.25 * size, (*it)[2].str(), fill,
                       !attribute_of(attrs, "transform").empty()});
    }
    return out;
}

inline double svg_width(const std::string& svg) {
    return std::stod(attribute_of(svg.substr(0, svg.find('>')), "width"));
}

// The part of `svg` inside <g data-label="label"> up to its first </g>.
inline std::string svg_group(const std::string& svg, const std::string& label) {
    const std::size_t begin = svg.find("<g data-label=\"" + label + "\">");
    if (begin == std::string::npos) return {};
    return svg.substr(begin, svg.find("</g>", begin) - begin);
}

}  // namespace deltaseek::test
