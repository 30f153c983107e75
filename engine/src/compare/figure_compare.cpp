#include <algorithm>

#include "deltaseek/comparison_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

// Okabe-Ito, as the study's figures: told apart with colour-blindness too.
const char* kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                          "#e69f00", "#56b4e9", "#000000", "#f0e442"};
const char* kAllPostures = "#0072b2";
const char* kArmFrozen = "#e69f00";

constexpr double kTitleSize = 15.0;
constexpr double kTitleLine = 19.0;
constexpr double kSubtitleSize = 12.0;
constexpr double kSubtitleLine = 16.0;
constexpr double kMargin = 20.0;

std::string colour(int i) { return kColours[i % 8]; }

svg::Style stroke(const std::string& c, double width = 1.0) {
    svg::Style style;
    style.stroke = c;
    style.stroke_width = width;
    return style;
}

svg::Style fill(const std::string& c, double opacity = 1.0) {
    svg::Style style;
    style.fill = c;
    style.fill_opacity = opacity;
    return style;
}

svg::TextStyle text(double size, const std::string& anchor = "start", bool bold = false) {
    svg::TextStyle style;
    style.size = size;
    style.anchor = anchor;
    style.bold = bold;
    return style;
}

std::vector<std::string> planners_of(const ComparisonResult& result) {
    std::vector<std::string> names;
    for (const ComparisonSummary& s : result.summary) {
        if (std::find(names.begin(), names.end(), s.planner) == names.end())
            names.push_back(s.planner);
    }
    return names;
}

int planner_index(const std::vector<std::string>& names, const std::string& name) {
    return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

const char* distance_title(TravelModel model) {
    return model == TravelModel::kGrid ? "drivable distance (grid)"
                                       : "straight-line distance (euclidean)";
}

// The title (bold) and the subtitle wrapped to the canvas: at most `width` - 2 margins
// by svg::text_width, so no line runs past the edge. Returns the y below them.
struct Heading {
    std::vector<std::string> title, subtitle;
    double bottom = 0.0;
};

Heading heading_lines(const std::string& title, const std::string& subtitle,
                      double width) {
    Heading h;
    h.title = svg::wrap(title, width - 2.0 * kMargin, kTitleSize, true);
    h.subtitle = svg::wrap(subtitle, width - 2.0 * kMargin, kSubtitleSize);
    h.bottom = 10.0 + kTitleLine * h.title.size() + kSubtitleLine * h.subtitle.size();
    return h;
}

void draw_heading(svg::Document& doc, const Heading& h) {
    double y = 10.0 + kTitleSize;
    svg::TextStyle title = text(kTitleSize, "start", true);
    for (const std::string& line : h.title) {
        doc.text(kMargin, y, line, title);
        y += kTitleLine;
    }
    svg::TextStyle subtitle = text(kSubtitleSize);
    subtitle.fill = "#444444";
    y += kSubtitleLine - kTitleLine + 2.0;
    for (const std::string& line : h.subtitle) {
        doc.text(kMargin, y, line, subtitle);
        y += kSubtitleLine;
    }
}

// The share axis of both figures: "0 %" to "100 %" every 20, grid lines across, and
// its label turned along the axis at the left edge.
void share_axis(svg::Document& doc, double left, double right, double top, double height,
                const std::string& label) {
    for (int p = 0; p <= 100; p += 20) {
        const double y = top + height * (1.0 - p / 100.0);
        doc.line(left, y, right, y, stroke("#e0e0e0"));
        doc.text(left - 6.0, y + 4.0, std::to_string(p) + " %", text(10.0, "end"));
    }
    svg::TextStyle axis = text(11.0, "middle");
    axis.rotate = -90.0;
    doc.text(left - 44.0, top + height / 2.0, label, axis);
}

constexpr char kShareLabel[] = "injected changes detected (%)";

}  // namespace

std::string comparison_curves_svg(const ComparisonResult& result) {
    std::vector<TravelModel> models;
    for (const ComparisonSummary& s : result.summary) {
        if (std::find(models.begin(), models.end(), s.distance) == models.end())
            models.push_back(s.distance);
    }
    const ArmSetting arm =
        std::any_of(result.summary.begin(), result.summary.end(),
                    [](const ComparisonSummary& s) { return s.arm == ArmSetting::kAll; })
            ? ArmSetting::kAll
            : (result.summary.empty() ? ArmSetting::kAll : result.summary[0].arm);
    const std::vector<std::string> planners = planners_of(result);
    const double panel_w = 420.0, panel_h = 300.0, left = 76.0, gap = 60.0;
    const double width =
        left + std::max<std::size_t>(models.size(), 1) * (panel_w + gap) - gap + 24.0;
    const std::string title = "Detections within the distance driven, " + result.scene;
    const Heading head =
        heading_lines(title,
                      "Mean over " + std::to_string(result.seeds.size()) +
                          " seeds (line) ± one SD (band), arm " + to_string(arm) + ".",
                      width);
    const double top = head.bottom + 34.0;
    const std::vector<std::string> caption = svg::caption_lines(
        "Each planner's share of the injected changes it has detected once it has "
        "driven the distance on the x axis (the leg from the start excluded), averaged "
        "over the seeds' scenarios; the band spans the mean ± the population SD, "
        "clipped to 0-100 %.",
        width);
    const double legend_top = top + panel_h + 58.0;
    const double caption_top = legend_top + 20.0 * planners.size() + 14.0;
    svg::Document doc(width, svg::height_with_caption(caption_top, caption.size()),
                      "Detection against distance driven, " + result.scene);
    draw_heading(doc, head);
    const std::vector<double> xticks = svg::ticks(result.budget, 6);
    const double xmax = xticks.empty() ? result.budget : xticks.back();
    for (std::size_t m = 0; m < models.size(); ++m) {
        const double x0 = left + m * (panel_w + gap);
        const auto px = [&](double metres) { return x0 + panel_w * metres / xmax; };
        const auto py = [&](double percent) {
            return top + panel_h * (1.0 - percent / 100.0);
        };
        doc.begin_group(to_string(models[m]));
        doc.text(x0, top - 10.0, distance_title(models[m]), text(12.0, "start", true));
        for (const double t : xticks) {
            doc.line(px(t), top, px(t), top + panel_h, stroke("#e0e0e0"));
            doc.text(px(t), top + panel_h + 16.0, svg::number(t, 1),
                     text(10.0, "middle"));
        }
        if (m == 0) {
            share_axis(doc, x0, x0 + panel_w, top, panel_h, kShareLabel);
        } else {
            for (int p = 0; p <= 100; p += 20) {
                doc.line(x0, py(p), x0 + panel_w, py(p), stroke("#e0e0e0"));
                doc.text(x0 - 6.0, py(p) + 4.0, std::to_string(p) + " %",
                         text(10.0, "end"));
            }
        }
        doc.rect(x0, top, panel_w, panel_h, stroke("#444444"));
        doc.text(x0 + panel_w / 2.0, top + panel_h + 34.0,
                 "metres driven (start leg excluded)", text(11.0, "middle"));
        for (const ComparisonSummary& s : result.summary) {
            if (s.distance != models[m] || s.arm != arm) continue;
            const std::string c = colour(planner_index(planners, s.planner));
            std::vector<svg::Point> band, line;
            for (std::size_t g = 0; g < s.grid.size(); ++g) {
                band.emplace_back(px(s.grid[g]),
                                  py(std::min(100.0, s.curve_mean[g] + s.curve_sd[g])));
                line.emplace_back(px(s.grid[g]), py(s.curve_mean[g]));
            }
            for (std::size_t g = s.grid.size(); g-- > 0;) {
                band.emplace_back(px(s.grid[g]),
                                  py(std::max(0.0, s.curve_mean[g] - s.curve_sd[g])));
            }
            doc.begin_group(s.planner);
            doc.polygon(band, fill(c, 0.15));
            doc.polyline(line, stroke(c, 2.0));
            doc.end_group();
        }
        doc.end_group();
    }
    double y = legend_top;
    for (std::size_t p = 0; p < planners.size(); ++p, y += 20.0) {
        const std::string c = colour(static_cast<int>(p));
        doc.rect(left, y - 12.0, 24.0, 12.0, fill(c, 0.15));
        doc.line(left, y - 6.0, left + 24.0, y - 6.0, stroke(c, 3.0));
        doc.text(left + 30.0, y - 2.0, planners[p] + " (mean ± SD)", text(11.0));
    }
    svg::caption(doc, caption_top, caption);
    return doc.str();
}

std::string comparison_arm_svg(const ComparisonResult& result) {
    bool all = false, forward = false;
    for (const ComparisonSummary& s : result.summary) {
        all |= s.arm == ArmSetting::kAll;
        forward |= s.arm == ArmSetting::kForward;
    }
    if (!all || !forward) return {};
    TravelModel model = result.summary[0].distance;
    for (const ComparisonSummary& s : result.summary)
        if (s.distance == TravelModel::kGrid) model = TravelModel::kGrid;
    const std::vector<std::string> planners = planners_of(result);
    const double left = 76.0, plot_h = 260.0, group_w = 120.0;
    const double width = std::max(left + group_w * planners.size() + 24.0, 420.0);
    const Heading head = heading_lines(
        "Final detection rate, all postures against the arm frozen, " + result.scene,
        "Mean ± SD over " + std::to_string(result.seeds.size()) + " seeds, " +
            distance_title(model) + ".",
        width);
    const double top = head.bottom + 24.0;
    const std::vector<std::string> caption = svg::caption_lines(
        "Bars: each planner's share of the injected changes detected within the whole "
        "budget, with every arm posture and with the arm frozen forward; whiskers: ± "
        "one population SD over the seeds; the number over a bar is the mean.",
        width);
    const double legend_y = top + plot_h + 46.0;
    const double caption_top = legend_y + 28.0;
    svg::Document doc(width, svg::height_with_caption(caption_top, caption.size()),
                      "Final detection rate, arm against forward only, " + result.scene);
    draw_heading(doc, head);
    const auto py = [&](double percent) {
        return top + plot_h * (1.0 - percent / 100.0);
    };
    share_axis(doc, left, left + group_w * planners.size(), top, plot_h, kShareLabel);
    for (const ComparisonSummary& s : result.summary) {
        if (s.distance != model) continue;
        const int p = planner_index(planners, s.planner);
        const bool frozen = s.arm == ArmSetting::kForward;
        const double x = left + group_w * p + 15.0 + (frozen ? 45.0 : 0.0);
        doc.begin_group(s.planner + " " + to_string(s.arm));
        doc.rect(x, py(s.final_mean), 40.0, py(0.0) - py(s.final_mean),
                 fill(frozen ? kArmFrozen : kAllPostures));
        const double lo = std::max(0.0, s.final_mean - s.final_sd);
        const double hi = std::min(100.0, s.final_mean + s.final_sd);
        doc.line(x + 20.0, py(lo), x + 20.0, py(hi), stroke("#222222"));
        doc.line(x + 14.0, py(hi), x + 26.0, py(hi), stroke("#222222"));
        doc.line(x + 14.0, py(lo), x + 26.0, py(lo), stroke("#222222"));
        doc.text(x + 20.0, py(hi) - 4.0, svg::fixed(s.final_mean, 1),
                 text(9.0, "middle"));
        doc.end_group();
    }
    for (std::size_t p = 0; p < planners.size(); ++p) {
        doc.text(left + group_w * p + 57.0, top + plot_h + 18.0, planners[p],
                 text(11.0, "middle"));
    }
    doc.rect(left, legend_y - 10.0, 12.0, 12.0, fill(kAllPostures));
    doc.text(left + 18.0, legend_y, "all postures", text(11.0));
    doc.rect(left + 130.0, legend_y - 10.0, 12.0, 12.0, fill(kArmFrozen));
    doc.text(left + 148.0, legend_y, "forward only (arm frozen)", text(11.0));
    svg::caption(doc, caption_top, caption);
    return doc.str();
}

std::vector<Figure> comparison_figures(const ComparisonResult& result) {
    std::vector<Figure> figures{{"figure_compare_curves.svg",
                                 "Detection against distance driven",
                                 comparison_curves_svg(result)}};
    std::string arm = comparison_arm_svg(result);
    if (!arm.empty()) {
        figures.push_back({"figure_compare_arm.svg",
                           "Final detection rate, all postures against the arm frozen",
                           std::move(arm)});
    }
    return figures;
}

std::string comparison_markdown(const Provenance& provenance,
                                const ComparisonResult& result) {
    std::string out = comparison_table(result) + "\n## Figures\n\n";
    for (const Figure& figure : comparison_figures(result))
        out += "![" + figure.title + "](" + figure.file_name + ")\n\n";
    return out + provenance_markdown(provenance);
}

FileSet comparison_files(const Provenance& provenance, const ComparisonResult& result) {
    const std::string markdown = comparison_markdown(provenance, result);
    std::vector<Figure> figures = comparison_figures(result);
    FileSet files{{"compare.json", comparison_json(provenance, result)},
                  {"compare.csv", comparison_csv(result)},
                  {"compare.md", markdown},
                  {"index.html",
                   report_html("deltaseek compare: " + result.scene, markdown, figures)}};
    for (Figure& figure : figures)
        files.emplace_back(figure.file_name, std::move(figure.svg));
    return files;
}

}  // namespace deltaseek
