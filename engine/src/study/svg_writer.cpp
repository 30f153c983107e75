#include "study/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace deltaseek::svg {
namespace {

constexpr double kLegendPadding = 8.0;
constexpr double kLegendHeading = 18.0;
constexpr double kLegendRow = 17.0;
constexpr double kLegendText = 11.0;

std::string attribute(std::string_view name, std::string_view value) {
    return " " + std::string(name) + "=\"" + escape(value) + "\"";
}

std::string style_attributes(const Style& style) {
    std::string out = attribute("fill", style.fill.empty() ? "none" : style.fill);
    if (style.fill_opacity < 1.0 && style.fill != "none") {
        out += attribute("fill-opacity", number(style.fill_opacity, 3));
    }
    out += attribute("stroke", style.stroke.empty() ? "none" : style.stroke);
    if (!style.stroke.empty() && style.stroke != "none") {
        out += attribute("stroke-width", number(style.stroke_width, 2));
        if (style.stroke_opacity < 1.0) {
            out += attribute("stroke-opacity", number(style.stroke_opacity, 3));
        }
        if (!style.dash.empty()) out += attribute("stroke-dasharray", style.dash);
    }
    return out;
}

std::string points_attribute(std::span<const Point> points) {
    std::string out;
    for (const Point& p : points) {
        if (!out.empty()) out += ' ';
        out += number(p.x()) + "," + number(p.y());
    }
    return attribute("points", out);
}

}  // namespace

std::string escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&apos;";
                break;
            default:
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') {
                    out += '?';
                } else {
                    out += c;
                }
        }
    }
    return out;
}

std::string number(double value, int digits) {
    if (!std::isfinite(value)) return "0";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    std::string out = buffer;
    if (out.find('.') != std::string::npos) {
        while (out.back() == '0') out.pop_back();
        if (out.back() == '.') out.pop_back();
    }
    if (out == "-0") out = "0";
    return out;
}

std::string fixed(double value, int digits) {
    if (!std::isfinite(value)) value = 0.0;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
    std::string out = buffer;
    if (out[0] == '-' && out.find_first_not_of("-0.") == std::string::npos)
        out.erase(0, 1);
    return out;
}

Document::Document(double width, double height, std::string_view title)
    : width_(width), height_(height) {
    body_ = "<svg xmlns=\"http://www.w3.org/2000/svg\"" +
            attribute("width", number(width)) + attribute("height", number(height)) +
            attribute("viewBox", "0 0 " + number(width) + " " + number(height)) +
            attribute("font-family", "DejaVu Sans, Verdana, Arial, sans-serif") + ">\n";
    depth_ = 1;
    indent();
    body_ += "<title>" + escape(title) + "</title>\n";
    Style background;
    background.fill = "#ffffff";
    rect(0.0, 0.0, width, height, background);
}

void Document::indent() { body_.append(2 * depth_, ' '); }

void Document::rect(double x, double y, double w, double h, const Style& style) {
    indent();
    body_ += "<rect" + attribute("x", number(x)) + attribute("y", number(y)) +
             attribute("width", number(std::max(w, 0.0))) +
             attribute("height", number(std::max(h, 0.0))) + style_attributes(style) +
             "/>\n";
}

void Document::line(double x1, double y1, double x2, double y2, const Style& style) {
    indent();
    body_ += "<line" + attribute("x1", number(x1)) + attribute("y1", number(y1)) +
             attribute("x2", number(x2)) + attribute("y2", number(y2)) +
             style_attributes(style) + "/>\n";
}

void Document::polyline(std::span<const Point> points, const Style& style) {
    indent();
    body_ += "<polyline" + points_attribute(points) + style_attributes(style) +
             attribute("stroke-linejoin", "round") + "/>\n";
}

void Document::polygon(std::span<const Point> points, const Style& style) {
    indent();
    body_ += "<polygon" + points_attribute(points) + style_attributes(style) + "/>\n";
}

void Document::circle(double cx, double cy, double r, const Style& style) {
    indent();
    body_ += "<circle" + attribute("cx", number(cx)) + attribute("cy", number(cy)) +
             attribute("r", number(r)) + style_attributes(style) + "/>\n";
}

void Document::text(double x, double y, std::string_view content,
                    const TextStyle& style) {
    std::string attributes = attribute("x", number(x)) + attribute("y", number(y)) +
                             attribute("font-size", number(style.size));
    if (style.anchor != "start") attributes += attribute("text-anchor", style.anchor);
    if (style.bold) attributes += attribute("font-weight", "bold");
    if (style.italic) attributes += attribute("font-style", "italic");
    if (style.rotate != 0.0) {
        attributes += attribute("transform", "rotate(" + number(style.rotate) + " " +
                                                 number(x) + " " + number(y) + ")");
    }
    // The halo is a second element, not paint-order, which older renderers ignore.
    if (style.halo > 0.0) {
        indent();
        body_ += "<text" + attributes + attribute("fill", "#ffffff") +
                 attribute("stroke", "#ffffff") +
                 attribute("stroke-width", number(style.halo)) +
                 attribute("stroke-linejoin", "round") + ">" + escape(content) +
                 "</text>\n";
    }
    indent();
    body_ += "<text" + attributes + attribute("fill", style.fill) + ">" +
             escape(content) + "</text>\n";
}

void Document::begin_group(std::string_view label) {
    indent();
    body_ += label.empty() ? "<g>\n" : "<g" + attribute("data-label", label) + ">\n";
    ++depth_;
}

void Document::end_group() {
    if (depth_ <= 1) throw std::logic_error("svg::Document::end_group: no open group");
    --depth_;
    indent();
    body_ += "</g>\n";
}

std::string Document::str() const {
    if (depth_ != 1) {
        throw std::logic_error("svg::Document::str: " + std::to_string(depth_ - 1) +
                               " group(s) still open");
    }
    return body_ + "</svg>\n";
}

double text_width(std::string_view text, double size, bool bold) {
    int characters = 0;
    for (const char c : text) {
        if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++characters;
    }
    return (bold ? 0.66 : 0.6) * size * characters;
}

double text_width(std::string_view text, double size) {
    return text_width(text, size, false);
}

std::vector<std::string> wrap(std::string_view text, double width, double size) {
    return wrap(text, width, size, false);
}

std::vector<std::string> wrap(std::string_view text, double width, double size,
                              bool bold) {
    std::vector<std::string> lines;
    std::string current;
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.find(' ', begin);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view word = text.substr(begin, end - begin);
        begin = end + 1;
        if (word.empty()) continue;
        const std::string candidate =
            current.empty() ? std::string(word) : current + " " + std::string(word);
        if (!current.empty() && text_width(candidate, size, bold) > width) {
            lines.push_back(current);
            current = std::string(word);
        } else {
            current = candidate;
        }
    }
    if (!current.empty()) lines.push_back(current);
    return lines;
}

double text_lines(Document& doc, double x, double y,
                  const std::vector<std::string>& lines, double line_height,
                  const TextStyle& style) {
    for (const std::string& line : lines) {
        doc.text(x, y, line, style);
        y += line_height;
    }
    return y;
}

std::vector<double> ticks(double max, int count) {
    if (!(max > 0.0) || !std::isfinite(max)) return {0.0, 1.0};
    const double raw = max / std::max(count, 1);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double norm = raw / magnitude;
    const double step = (norm <= 1.0   ? 1.0
                         : norm <= 2.0 ? 2.0
                         : norm <= 5.0 ? 5.0
                                       : 10.0) *
                        magnitude;
    std::vector<double> out{0.0};
    for (int i = 1; out.back() < max - 1e-9 * step; ++i) out.push_back(i * step);
    return out;
}

std::vector<ClassGroup> group_by_class(const std::vector<std::string>& classes) {
    std::vector<ClassGroup> groups;
    for (int i = 0; i < static_cast<int>(classes.size()); ++i) {
        const std::string name = classes[i].empty() ? "unclassified" : classes[i];
        auto it = std::find_if(groups.begin(), groups.end(), [&](const ClassGroup& g) {
            return g.observability_class == name;
        });
        if (it == groups.end()) it = groups.insert(groups.end(), ClassGroup{name, {}});
        it->changes.push_back(i);
    }
    return groups;
}

double legend_height(std::string_view heading, std::size_t entries) {
    return 2.0 * kLegendPadding + (heading.empty() ? 0.0 : kLegendHeading) +
           kLegendRow * static_cast<double>(entries);
}

double legend_frame(Document& doc, double x, double y, double width, double height,
                    std::string_view heading) {
    Style frame;
    frame.fill = "#ffffff";
    frame.fill_opacity = 0.92;
    frame.stroke = "#888888";
    frame.stroke_width = 0.8;
    doc.rect(x, y, width, height, frame);
    double row = y + kLegendPadding;
    if (!heading.empty()) {
        TextStyle bold;
        bold.size = kLegendText + 1.0;
        bold.bold = true;
        doc.text(x + kLegendPadding, row + 12.0, heading, bold);
        row += kLegendHeading;
    }
    return row;
}

double legend(Document& doc, double x, double y, double width, std::string_view heading,
              const std::vector<LegendEntry>& entries) {
    const double height = legend_height(heading, entries.size());
    doc.begin_group("legend");
    double row = legend_frame(doc, x, y, width, height, heading);
    TextStyle label;
    label.size = kLegendText;
    for (const LegendEntry& entry : entries) {
        const double sx = x + kLegendPadding;
        const double cy = row + kLegendRow / 2.0;
        switch (entry.swatch) {
            case Swatch::kBox:
                doc.rect(sx, cy - 5.0, 18.0, 10.0, entry.style);
                break;
            case Swatch::kLine:
                doc.line(sx, cy, sx + 18.0, cy, entry.style);
                break;
            case Swatch::kDashedLine: {
                Style dashed = entry.style;
                if (dashed.dash.empty()) dashed.dash = "4 3";
                doc.line(sx, cy, sx + 18.0, cy, dashed);
                break;
            }
            case Swatch::kDot:
                doc.circle(sx + 9.0, cy, 4.0, entry.style);
                break;
        }
        doc.text(sx + 26.0, cy + 4.0, entry.label, label);
        row += kLegendRow;
    }
    doc.end_group();
    return height;
}

std::string class_colour(std::string_view observability_class) {
    // Okabe-Ito colours, told apart with colour-blindness too.
    if (observability_class == "trivial") return "#009e73";
    if (observability_class == "height") return "#e69f00";
    if (observability_class == "incidence") return "#cc79a7";
    if (observability_class == "occluded") return "#56b4e9";
    // Not the nominal model's greys: a change without a class still stands out.
    if (observability_class.empty() || observability_class == "unclassified")
        return "#f0e442";
    return "#999999";
}

std::string configuration_colour(std::string_view configuration) {
    if (configuration == "chassis") return "#d55e00";
    if (configuration == "wrist") return "#0072b2";
    if (configuration == "both") return "#332288";
    return "#666666";
}

namespace {
constexpr double kCaptionSize = 11.5;
constexpr double kCaptionLineHeight = 16.0;
constexpr double kMargin = 20.0;
}  // namespace

void heading(Document& doc, std::string_view title, std::string_view subtitle) {
    TextStyle title_style;
    title_style.size = 17.0;
    title_style.bold = true;
    doc.text(kMargin, 28.0, title, title_style);
    TextStyle subtitle_style;
    subtitle_style.size = 12.0;
    subtitle_style.fill = "#444444";
    doc.text(kMargin, 48.0, subtitle, subtitle_style);
}

std::vector<std::string> caption_lines(std::string_view caption, double figure_width) {
    return wrap(caption, figure_width - 2.0 * kMargin, kCaptionSize);
}

double height_with_caption(double top, std::size_t lines) {
    return top + kCaptionLineHeight * static_cast<double>(lines) + 10.0;
}

void caption(Document& doc, double top, const std::vector<std::string>& lines) {
    TextStyle style;
    style.size = kCaptionSize;
    style.fill = "#333333";
    text_lines(doc, kMargin, top, lines, kCaptionLineHeight, style);
}

void bar_axes(Document& doc, double left, double top, double right, double bottom) {
    Style axis;
    axis.stroke = "#555555";
    axis.stroke_width = 1.0;
    doc.line(left, top, left, bottom, axis);
    doc.line(left, bottom, right, bottom, axis);
}

void value_axis(Document& doc, const std::vector<double>& ticks, double left,
                double width, double top, double bottom, std::string_view label) {
    const double max = ticks.back();
    doc.begin_group("axes");
    Style grid;
    grid.stroke = "#e4e4e4";
    grid.stroke_width = 0.8;
    TextStyle tick;
    tick.size = 11.0;
    tick.anchor = "middle";
    for (const double t : ticks) {
        const double x = left + t / max * width;
        doc.line(x, top, x, bottom, grid);
        doc.text(x, bottom + 16.0, number(t, 1), tick);
    }
    TextStyle axis_label;
    axis_label.size = 12.5;
    axis_label.anchor = "middle";
    doc.text(left + width / 2.0, bottom + 36.0, label, axis_label);
    doc.end_group();
}

void class_header(Document& doc, double y, const std::string& observability_class,
                  double right) {
    Style swatch;
    swatch.fill = class_colour(observability_class);
    doc.rect(20.0, y + 6.0, 12.0, 12.0, swatch);
    TextStyle header;
    header.size = 12.5;
    header.bold = true;
    doc.text(38.0, y + 16.0, observability_class + " class", header);
    Style rule;
    rule.stroke = "#cccccc";
    rule.stroke_width = 0.8;
    doc.line(20.0, y + 1.0, right, y + 1.0, rule);
}

double legend_row_entry(Document& doc, double x, const std::string& colour,
                        const std::string& label, double gap) {
    constexpr double kSize = 11.5;
    Style swatch;
    swatch.fill = colour;
    doc.rect(x, 62.0, 18.0, 11.0, swatch);
    TextStyle text;
    text.size = kSize;
    doc.text(x + 24.0, 72.0, label, text);
    return x + 24.0 + text_width(label, kSize) + gap;
}

}  // namespace deltaseek::svg
