#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "deltaseek/replay_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

constexpr double kWidth = 760.0;
constexpr double kLeft = 70.0;
constexpr double kRight = 720.0;
constexpr double kTop = 80.0;
constexpr double kBottom = 400.0;

svg::Style stroke(const std::string& colour, double width = 1.0,
                  const std::string& dash = "") {
    svg::Style style;
    style.stroke = colour;
    style.stroke_width = width;
    style.dash = dash;
    return style;
}

svg::Style fill(const std::string& colour) {
    svg::Style style;
    style.fill = colour;
    return style;
}

svg::TextStyle text_style(double size, const std::string& anchor,
                          const std::string& colour = "#222222", double rotate = 0.0) {
    svg::TextStyle style;
    style.size = size;
    style.anchor = anchor;
    style.fill = colour;
    style.rotate = rotate;
    return style;
}

struct Axes {
    double x_max = 1.0;
    int y_max = 1;
    double x(double metres) const { return kLeft + metres / x_max * (kRight - kLeft); }
    double y(double count) const { return kBottom - count / y_max * (kBottom - kTop); }
};

void draw_axes(svg::Document& doc, const Axes& axes, const std::vector<double>& x_ticks) {
    doc.begin_group("axes");
    const svg::Style grid = stroke("#dddddd");
    const svg::TextStyle label = text_style(11.0, "middle");
    for (const double t : x_ticks) {
        doc.line(axes.x(t), kTop, axes.x(t), kBottom, grid);
        doc.text(axes.x(t), kBottom + 16.0, svg::number(t, 2), label);
    }
    const int step = std::max(1, axes.y_max / 8);
    for (int c = 0; c <= axes.y_max; c += step) {
        doc.line(kLeft, axes.y(c), kRight, axes.y(c), grid);
        doc.text(kLeft - 8.0, axes.y(c) + 4.0, std::to_string(c),
                 text_style(11.0, "end"));
    }
    const svg::Style axis = stroke("#444444");
    doc.line(kLeft, kTop, kLeft, kBottom, axis);
    doc.line(kLeft, kBottom, kRight, kBottom, axis);
    doc.text((kLeft + kRight) / 2.0, kBottom + 36.0,
             "metres driven from the first viewpoint", label);
    doc.text(18.0, (kTop + kBottom) / 2.0, "changes detected",
             text_style(11.0, "middle", "#222222", -90.0));
    doc.end_group();
}

void draw_budgets(svg::Document& doc, const Axes& axes, const ReplaySummary& summary) {
    doc.begin_group("budgets");
    for (const BudgetPoint& b : summary.at_budget) {
        const double x = axes.x(b.distance);
        doc.line(x, kTop, x, kBottom, stroke("#8888cc", 1.0, "5 3"));
        doc.text(x, kTop - 6.0,
                 b.key + ": " + std::to_string(b.detections) + "/" +
                     std::to_string(summary.deviation_count),
                 text_style(10.0, "middle", "#444488"));
    }
    doc.end_group();
}

void draw_steps(svg::Document& doc, const Axes& axes, const ReplaySummary& summary) {
    doc.begin_group("detections");
    std::vector<svg::Point> points;
    std::vector<svg::Point> marks;
    int previous = 0;
    for (const CurvePoint& p : summary.budget_curve) {
        // Flat from the previous viewpoint, then up at this one: a step per first
        // detection; repeated corners (viewpoints at one base) are left out.
        const double x = axes.x(p.distance);
        for (const svg::Point& corner :
             {svg::Point(x, axes.y(previous)), svg::Point(x, axes.y(p.detections))}) {
            if (points.empty() || points.back() != corner) points.push_back(corner);
        }
        if (p.detections != previous) marks.push_back({x, axes.y(p.detections)});
        previous = p.detections;
    }
    const svg::Style line = stroke(svg::configuration_colour("both"), 2.0);
    doc.polyline(points, line);
    for (const svg::Point& m : marks) {
        doc.circle(m.x(), m.y(), 3.5, fill(svg::configuration_colour("both")));
    }
    doc.end_group();
}

}  // namespace

std::string replay_figure(const ReplayResult& result, const Trajectory& trajectory,
                          const ReplayOptions& options) {
    const ReplaySummary& s = result.summary;
    Axes axes;
    const double total = result.distances.empty() ? 0.0 : result.distances.back();
    const std::vector<double> x_ticks = svg::ticks(std::max(total, 1.0), 6);
    axes.x_max = x_ticks.back();
    axes.y_max = std::max(1, s.deviation_count);

    const std::string caption =
        "Changes first detected (V ≥ 0.05) against the " +
        std::string(options.distance == TravelModel::kGrid ? "drivable"
                                                           : "straight-line") +
        " distance driven along trajectory " + result.trajectory_id + " (" +
        std::to_string(s.viewpoint_count) + " viewpoints, " +
        svg::fixed(s.total_traversal_distance, 2) +
        " m); one step per first detection. " +
        "Dashed lines: the budgets as shares of the total distance, with the detections "
        "within each.";
    const std::vector<std::string> lines = svg::caption_lines(caption, kWidth);
    const double caption_top = kBottom + 64.0;
    svg::Document doc(kWidth, svg::height_with_caption(caption_top, lines.size()),
                      "Detections against distance");
    svg::heading(doc, "Detections against distance",
                 std::to_string(s.detected_count) + " of " +
                     std::to_string(s.deviation_count) + " changes of scenario " +
                     result.scenario_id + " detected; trajectory " +
                     (trajectory.path.empty()
                          ? result.trajectory_id
                          : std::filesystem::path(trajectory.path).filename().string()));
    draw_axes(doc, axes, x_ticks);
    draw_budgets(doc, axes, s);
    draw_steps(doc, axes, s);
    svg::caption(doc, caption_top, lines);
    return doc.str();
}

}  // namespace deltaseek
