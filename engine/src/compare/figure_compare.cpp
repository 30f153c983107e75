#include <algorithm>

#include "deltaseek/comparison_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                          "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f"};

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
    const double panel_w = 420.0, panel_h = 300.0, left = 60.0, top = 60.0, gap = 60.0;
    const double width = left + models.size() * (panel_w + gap) + 10.0;
    const double height = top + panel_h + 60.0 + 20.0 * planners.size();
    svg::Document doc(width, height,
                      "Detection against distance driven, " + result.scene);
    doc.text(left, 24.0,
             "Detections within the distance driven (mean +- SD over " +
                 std::to_string(result.seeds.size()) + " seeds), arm " + to_string(arm) +
                 ", " + result.scene,
             text(14.0, "start", true));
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
        for (int p = 0; p <= 100; p += 20) {
            doc.line(x0, py(p), x0 + panel_w, py(p), stroke("#e0e0e0"));
            doc.text(x0 - 6.0, py(p) + 4.0, std::to_string(p) + " %", text(10.0, "end"));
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
    double y = top + panel_h + 56.0;
    for (std::size_t p = 0; p < planners.size(); ++p, y += 20.0) {
        doc.line(left, y - 4.0, left + 24.0, y - 4.0,
                 stroke(colour(static_cast<int>(p)), 3.0));
        doc.text(left + 30.0, y, planners[p], text(11.0));
    }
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
    const double left = 60.0, top = 50.0, plot_h = 260.0, group_w = 120.0;
    const double width = left + group_w * planners.size() + 20.0;
    svg::Document doc(width, top + plot_h + 90.0,
                      "Final detection rate, arm against forward only, " + result.scene);
    doc.text(left, 24.0,
             std::string("Final detection rate (mean +- SD over seeds), ") +
                 distance_title(model),
             text(14.0, "start", true));
    const auto py = [&](double percent) {
        return top + plot_h * (1.0 - percent / 100.0);
    };
    for (int p = 0; p <= 100; p += 20) {
        doc.line(left, py(p), left + group_w * planners.size(), py(p), stroke("#e0e0e0"));
        doc.text(left - 6.0, py(p) + 4.0, std::to_string(p) + " %", text(10.0, "end"));
    }
    for (const ComparisonSummary& s : result.summary) {
        if (s.distance != model) continue;
        const int p = planner_index(planners, s.planner);
        const bool frozen = s.arm == ArmSetting::kForward;
        const double x = left + group_w * p + 15.0 + (frozen ? 45.0 : 0.0);
        doc.begin_group(s.planner + " " + to_string(s.arm));
        doc.rect(x, py(s.final_mean), 40.0, py(0.0) - py(s.final_mean),
                 fill(frozen ? "#9ecae1" : "#3182bd"));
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
    const double ly = top + plot_h + 46.0;
    doc.rect(left, ly - 10.0, 12.0, 12.0, fill("#3182bd"));
    doc.text(left + 18.0, ly, "all postures", text(11.0));
    doc.rect(left + 130.0, ly - 10.0, 12.0, 12.0, fill("#9ecae1"));
    doc.text(left + 148.0, ly, "forward only (arm frozen)", text(11.0));
    return doc.str();
}

FileSet comparison_files(const ComparisonResult& result) {
    FileSet files{{"compare.json", comparison_json(result)},
                  {"compare.csv", comparison_csv(result)},
                  {"compare.md", comparison_table(result)},
                  {"compare_curves.svg", comparison_curves_svg(result)}};
    const std::string arm = comparison_arm_svg(result);
    if (!arm.empty()) files.emplace_back("compare_arm.svg", arm);
    return files;
}

}  // namespace deltaseek
