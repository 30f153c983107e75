#include <algorithm>
#include <string>
#include <vector>

#include "deltaseek/study_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

constexpr double kWidth = 920.0;
constexpr double kLeft = 250.0;
constexpr double kPlotWidth = 470.0;
constexpr double kTop = 92.0;
constexpr double kBar = 13.0;
constexpr double kBarGap = 3.0;
constexpr double kChangeGap = 10.0;
constexpr double kClassHeader = 22.0;

struct Row {
    int change = 0;
    bool header = false;
    std::string label;
    std::string observability_class;
};

std::vector<Row> layout_rows(const Scenario& scenario) {
    std::vector<std::string> classes;
    for (const Change& c : scenario.changes) classes.push_back(c.observability_class);
    std::vector<Row> rows;
    for (const svg::ClassGroup& group : svg::group_by_class(classes)) {
        rows.push_back({-1, true, group.observability_class, group.observability_class});
        for (const int i : group.changes) {
            rows.push_back({i, false, scenario.changes[i].id, group.observability_class});
        }
    }
    return rows;
}

}  // namespace

Figure pose_share_figure(const StudyResult& result, const SceneBundle& bundle,
                         const Robot& /*robot*/) {
    const std::string title = "Share of sensor poses that observe each change";
    struct Series {
        std::string name;
        const Capability* capability;
    };
    const std::vector<Series> series{{"chassis", &result.chassis_capability},
                                     {"wrist", &result.wrist_capability}};
    const auto has = [](const Capability& cap, int c) {
        return c < static_cast<int>(cap.admissible_counts.size()) && !cap.poses.empty();
    };
    const auto share = [&](const Capability& cap, int c) {
        return has(cap, c) ? 100.0 * cap.admissible_counts[c] / cap.poses.size() : 0.0;
    };

    const std::vector<Row> rows = layout_rows(bundle.scenario);
    double max_share = 0.0;
    for (const Row& row : rows) {
        if (row.header) continue;
        for (const Series& s : series)
            max_share = std::max(max_share, share(*s.capability, row.change));
    }
    const std::vector<double> x_ticks = svg::ticks(std::max(max_share, 1.0), 8);
    const double x_max = x_ticks.back();
    const double change_height =
        series.size() * kBar + (series.size() - 1) * kBarGap + kChangeGap;
    double plot_height = 6.0;
    for (const Row& row : rows) plot_height += row.header ? kClassHeader : change_height;
    const double threshold = kAdmissibleVisibility;
    const std::string caption =
        "Exhaustive sweep against the actual scene: of the " +
        std::to_string(result.chassis_capability.poses.size()) +
        " distinct chassis camera poses (one per candidate base pose) and the " +
        std::to_string(result.wrist_capability.poses.size()) +
        " wrist camera poses (base pose x arm posture), the share from which a change is "
        "observed with V ≥ " +
        svg::number(threshold, 2) +
        " (V: visible share of its surface samples). A zero bar (\"0\") means no pose of "
        "that camera sees the change at all, a capability limit no route can fix; a "
        "nonzero "
        "bar whose route still missed the change is a routing outcome.";
    const std::vector<std::string> caption_lines = svg::caption_lines(caption, kWidth);
    const double axis_bottom = kTop + plot_height;
    const double caption_top = axis_bottom + 56.0;
    const double height = svg::height_with_caption(caption_top, caption_lines.size());

    svg::Document doc(kWidth, height, title);
    svg::heading(doc, title,
                 "per camera: admissible poses (V ≥ " + svg::number(threshold, 2) +
                     ") as a share of that camera's distinct candidate poses, %");

    // Horizontal legend under the subtitle.
    double lx = kLeft;
    for (const Series& s : series) {
        const std::string label = s.name + " camera (of " +
                                  std::to_string(s.capability->poses.size()) + " poses)";
        lx = svg::legend_row_entry(doc, lx, svg::configuration_colour(s.name), label,
                                   24.0);
    }

    const auto px = [&](double percent) { return kLeft + percent / x_max * kPlotWidth; };
    svg::value_axis(doc, x_ticks, kLeft, kPlotWidth, kTop, axis_bottom,
                    "share of the camera's distinct candidate poses with V ≥ " +
                        svg::number(threshold, 2) + " (%)");

    double y = kTop + 4.0;
    for (const Row& row : rows) {
        if (row.header) {
            svg::class_header(doc, y, row.observability_class, kLeft + kPlotWidth);
            y += kClassHeader;
            continue;
        }
        doc.begin_group(row.label);
        svg::TextStyle label;
        label.size = 11.5;
        label.anchor = "end";
        doc.text(kLeft - 10.0, y + kBar + 3.0, row.label, label);
        svg::Style marker;
        marker.fill = svg::class_colour(row.observability_class);
        doc.rect(26.0, y + 2.0, 5.0, change_height - kChangeGap - 4.0, marker);
        for (std::size_t k = 0; k < series.size(); ++k) {
            const Capability& cap = *series[k].capability;
            const double top = y + k * (kBar + kBarGap);
            svg::TextStyle value;
            value.size = 10.5;
            if (!has(cap, row.change)) {
                value.fill = "#777777";
                value.italic = true;
                doc.text(kLeft + 4.0, top + kBar - 2.5, "not swept", value);
                continue;
            }
            const int count = cap.admissible_counts[row.change];
            const double s = share(cap, row.change);
            svg::Style bar;
            bar.fill = svg::configuration_colour(series[k].name);
            const std::string of = " of " + std::to_string(cap.poses.size());
            if (count == 0) {
                // A zero bar must not look like a missing one.
                bar.fill = "none";
                bar.stroke = svg::configuration_colour(series[k].name);
                bar.stroke_width = 1.2;
                bar.dash = "2 2";
                doc.rect(kLeft, top, 14.0, kBar, bar);
                value.bold = true;
                value.fill = "#b00000";
                doc.text(kLeft + 20.0, top + kBar - 2.5,
                         "0" + of + " " + series[k].name + " poses", value);
                continue;
            }
            doc.rect(kLeft, top, std::max(px(s) - kLeft, 1.0), kBar, bar);
            doc.text(px(s) + 5.0, top + kBar - 2.5,
                     std::to_string(count) + of + " (" + svg::number(s, 1) + " %)",
                     value);
        }
        y += change_height;
        doc.end_group();
    }

    svg::bar_axes(doc, kLeft, kTop, kLeft + kPlotWidth, axis_bottom);

    svg::caption(doc, caption_top, caption_lines);
    return {"figure_pose_share.svg", title, doc.str()};
}

}  // namespace deltaseek
