#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace deltaseek::svg {

// Text and attribute values with & < > " ' as entities; control characters other
// than tab and newline (not allowed in XML 1.0) become '?'.
std::string escape(std::string_view text);

// `value` with `digits` decimals in the "C" format, trailing zeros and a trailing
// point dropped, -0 as 0: number(2.50) == "2.5", number(-0.001) == "0". Non-finite
// values print as 0, so a figure never holds "nan". The only way a figure prints a
// number, so its bytes depend on the inputs alone.
std::string number(double value, int digits = 2);

// `value` with exactly `digits` decimals, -0 as 0, non-finite as 0: labels that
// keep their trailing zeros ("2.240 m").
std::string fixed(double value, int digits);

struct Style {
    std::string fill = "none";
    std::string stroke = "none";
    double stroke_width = 1.0;
    double fill_opacity = 1.0;
    double stroke_opacity = 1.0;
    std::string dash;  // stroke-dasharray, e.g. "5 3"; empty for a solid line
};

struct TextStyle {
    double size = 12.0;  // px
    std::string fill = "#222222";
    std::string anchor = "start";  // start, middle or end
    bool bold = false;
    bool italic = false;
    double rotate = 0.0;  // degrees, clockwise about (x, y)
    double halo = 0.0;    // > 0: a white outline this wide drawn under the text
};

using Point = Eigen::Vector2d;

// A tiny SVG 1.1 builder: one element per line, pixel coordinates (y down), every
// number through number(), every text through escape(). Not thread-safe.
class Document {
  public:
    // A white background fills the canvas; `title` becomes the root <title>.
    Document(double width, double height, std::string_view title);

    double width() const { return width_; }
    double height() const { return height_; }

    void rect(double x, double y, double w, double h, const Style& style);
    void line(double x1, double y1, double x2, double y2, const Style& style);
    void polyline(std::span<const Point> points, const Style& style);
    void polygon(std::span<const Point> points, const Style& style);
    void circle(double cx, double cy, double r, const Style& style);
    void text(double x, double y, std::string_view content, const TextStyle& style = {});

    // <g data-label="label"> ... </g>; groups nest. An empty label writes a bare <g>.
    void begin_group(std::string_view label = {});
    void end_group();

    // The finished document. Throws std::logic_error while a group is open.
    std::string str() const;

  private:
    void indent();
    double width_;
    double height_;
    int depth_ = 0;
    std::string body_;
};

// Layout helpers the figures share.

// Width of `text` in px at font size `size`, estimated at 0.6 em per character
// (DejaVu Sans averages about 0.55): generous, so labels laid out with it do not
// overlap. UTF-8 aware.
double text_width(std::string_view text, double size);
// The same for bold text, at 0.66 em per character (DejaVu Sans Bold runs about 10 %
// wider than the regular face).
double text_width(std::string_view text, double size, bool bold);

// `text` broken at spaces into lines of at most `width` px (text_width); a word
// longer than that gets a line of its own.
std::vector<std::string> wrap(std::string_view text, double width, double size);
std::vector<std::string> wrap(std::string_view text, double width, double size,
                              bool bold);

// Draws `lines` with their first baseline at y, `line_height` apart; returns the
// baseline after the last one.
double text_lines(Document& doc, double x, double y,
                  const std::vector<std::string>& lines, double line_height,
                  const TextStyle& style = {});

// Round tick values covering [0, max]: steps of 1, 2 or 5 x 10^k, about `count`
// intervals, the last tick >= max. {0, 1} when max <= 0.
std::vector<double> ticks(double max, int count = 5);

// Bar-chart rows: change indices grouped by class, classes in order of first
// appearance, changes in their given order within a class. `classes` holds one
// class per change; an empty class is named "unclassified".
struct ClassGroup {
    std::string observability_class;
    std::vector<int> changes;
};
std::vector<ClassGroup> group_by_class(const std::vector<std::string>& classes);

enum class Swatch { kBox, kLine, kDashedLine, kDot };

struct LegendEntry {
    std::string label;
    Style style;  // of the swatch
    Swatch swatch = Swatch::kBox;
};

// A framed legend with its top-left corner at (x, y): an optional bold heading, then
// one row per entry. Returns its height in px.
double legend(Document& doc, double x, double y, double width, std::string_view heading,
              const std::vector<LegendEntry>& entries);

// legend()'s frame and bold heading alone, for a box whose rows are drawn by the
// caller; returns the top of the first row (rows are legend_height()'s 17 px apart).
double legend_frame(Document& doc, double x, double y, double width, double height,
                    std::string_view heading);

// The height legend() will take for `entries` rows.
double legend_height(std::string_view heading, std::size_t entries);

// Colours shared by the figures: observability classes and route configurations.
// A change without a class ("" or "unclassified") gets Okabe-Ito yellow, unlike any
// nominal element; other unknown names get grey.
std::string class_colour(std::string_view observability_class);
std::string configuration_colour(std::string_view configuration);

// The frame every figure shares: a bold title and a grey subtitle at the top left,
// a caption wrapped to the figure's width at the bottom.
void heading(Document& doc, std::string_view title, std::string_view subtitle);
std::vector<std::string> caption_lines(std::string_view caption, double figure_width);
// The canvas height for a caption of `lines` lines whose first baseline is at `top`.
double height_with_caption(double top, std::size_t lines);
void caption(Document& doc, double top, const std::vector<std::string>& lines);

// A bar chart's axes: the vertical at x = left from top to bottom and the horizontal
// along y = bottom from left to right.
void bar_axes(Document& doc, double left, double top, double right, double bottom);

// A horizontal bar chart's value axis, as group "axes": a light vertical grid line
// from top to bottom at each tick (x = left + tick / ticks.back() * width), the
// tick's value below it, and `label` centred under the ticks.
void value_axis(Document& doc, const std::vector<double>& ticks, double left,
                double width, double top, double bottom, std::string_view label);

// A bar chart's class header at y: a rule across from x = 20 to `right`, a swatch in
// the class's colour and "<class> class" in bold.
void class_header(Document& doc, double y, const std::string& observability_class,
                  double right);

// One entry of a legend row under the subtitle: a colour swatch and its label at x.
// Returns the x of the next entry, `gap` px after the label.
double legend_row_entry(Document& doc, double x, const std::string& colour,
                        const std::string& label, double gap);

}  // namespace deltaseek::svg
