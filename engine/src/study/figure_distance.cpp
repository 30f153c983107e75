#include <algorithm>
#include <string>
#include <vector>

#include "deltaseek/study_report.h"
#include "study/svg_writer.h"

namespace deltaseek {
namespace {

constexpr double kWidth = 920.0;
constexpr double kLeft = 250.0;
constexpr double kPlotWidth = 480.0;
constexpr double kTop = 116.0;
constexpr double kBar = 12.0;
constexpr double kBarGap = 2.0;
constexpr double kChangeGap = 10.0;
constexpr double kClassHeader = 22.0;

std::string metres(double value) { return svg::fixed(value, 2) + " m"; }

int count_both_observed(const StudyResult& result) {
    const ConfigurationResult* chassis = nullptr;
    const ConfigurationResult* wrist = nullptr;
    for (const ConfigurationResult& r : result.configurations) {
        if (r.configuration == Configuration::kChassis) chassis = &r;
        if (r.configuration == Configuration::kWrist) wrist = &r;
    }
    if (chassis == nullptr || wrist == nullptr) return 0;
    int n = 0;
    for (std::size_t c = 0; c < chassis->outcomes.size() && c < wrist->outcomes.size();
         ++c) {
        n += chassis->outcomes[c].detected && wrist->outcomes[c].detected ? 1 : 0;
    }
    return n;
}

}  // namespace

Figure distance_figure(const StudyResult& result, const SceneBundle& bundle,
                       const Robot& /*robot*/) {
    const std::string title = "Drivable distance to first observation";
    const std::vector<Change>& changes = bundle.scenario.changes;
    const std::size_t bars = std::max<std::size_t>(result.configurations.size(), 1);

    const bool continuous = result.sensing == Sensing::kContinuous;
    double max_distance = 0.0;
    for (const ConfigurationResult& r : result.configurations) {
        for (const ChangeOutcome& o : r.outcomes) {
            if (o.distance) max_distance = std::max(max_distance, *o.distance);
        }
        for (const ChangeOutcome& o : r.continuous_outcomes) {
            if (o.distance) max_distance = std::max(max_distance, *o.distance);
        }
    }
    if (result.median_chassis)
        max_distance = std::max(max_distance, *result.median_chassis);
    if (result.median_wrist) max_distance = std::max(max_distance, *result.median_wrist);
    const std::vector<double> x_ticks = svg::ticks(std::max(max_distance, 1.0), 6);
    const double x_max = x_ticks.back();
    const auto px = [&](double metres) { return kLeft + metres / x_max * kPlotWidth; };

    std::vector<std::string> classes;
    for (const Change& c : changes) classes.push_back(c.observability_class);
    const std::vector<svg::ClassGroup> groups = svg::group_by_class(classes);
    const double change_height = bars * kBar + (bars - 1) * kBarGap + kChangeGap;
    double plot_height = 6.0;
    for (const svg::ClassGroup& g : groups)
        plot_height += kClassHeader + change_height * g.changes.size();
    const double axis_bottom = kTop + plot_height;

    const int both = count_both_observed(result);
    std::string caption =
        "Metres driven along each configuration's greedy route, counted from its first "
        "station, to the station where the change is first observed (evidence V ≥ " +
        svg::number(kAdmissibleVisibility, 2) +
        "); routes are planned on the nominal model";
    if (result.budget > 0.0)
        caption += " within a " + svg::number(result.budget, 1) + " m budget";
    caption +=
        ". A change never observed is marked \"missed (capability)\" when no candidate "
        "pose of "
        "that configuration's camera(s) observes it, \"missed (routing)\" when such "
        "poses exist "
        "but the route visits none. In \"both\", the camera in brackets resolved the "
        "change.";
    if (result.median_chassis || result.median_wrist) {
        caption += " Dashed lines: medians over the " + std::to_string(both) +
                   " changes both the chassis and the wrist routes observe.";
    }
    if (continuous) {
        caption += " Diamonds: the same route sensed continuously (every " +
                   svg::number(result.continuous.sample_step, 2) +
                   " m of driven path and while turning at stations), at the distance of "
                   "the first sample that observes the change; never beyond its bar.";
    }
    const std::vector<std::string> caption_lines = svg::caption_lines(caption, kWidth);
    const double caption_top = axis_bottom + 56.0;
    const double height = svg::height_with_caption(caption_top, caption_lines.size());

    svg::Document doc(kWidth, height, title);
    svg::heading(
        doc, title,
        "per change and route configuration, metres from the route's first station");

    // Legend row: one swatch per configuration, then the median lines.
    double lx = 20.0;
    for (const ConfigurationResult& r : result.configurations) {
        const std::string name = to_string(r.configuration);
        const std::string label = name + " route (" + std::to_string(r.detected) +
                                  " of " + std::to_string(r.outcomes.size()) +
                                  " observed)";
        lx = svg::legend_row_entry(doc, lx, svg::configuration_colour(name), label, 20.0);
    }

    if (continuous) {
        svg::Style diamond;
        diamond.fill = "#ffffff";
        diamond.stroke = "#333333";
        diamond.stroke_width = 1.4;
        const double cy = 67.5;  // the legend row (svg::legend_row_entry)
        const std::vector<svg::Point> shape{
            {lx + 5.0, cy - 5.0}, {lx + 10.0, cy}, {lx + 5.0, cy + 5.0}, {lx, cy}};
        doc.polygon(shape, diamond);
        svg::TextStyle text;
        text.size = 11.0;
        doc.text(lx + 14.0, 72.0, "continuous sensing", text);
    }

    svg::value_axis(doc, x_ticks, kLeft, kPlotWidth, kTop, axis_bottom,
                    "drivable distance from the first station to first observation (m)");

    // Medians: reference lines under the bars, labelled above the plot on two rows.
    struct Median {
        const char* name;
        std::optional<double> value;
    };
    const Median medians[] = {{"chassis", result.median_chassis},
                              {"wrist", result.median_wrist}};
    double label_y = kTop - 26.0;
    for (const Median& m : medians) {
        if (!m.value) continue;
        svg::Style line;
        line.stroke = svg::configuration_colour(m.name);
        line.stroke_width = 1.6;
        line.dash = "6 4";
        doc.line(px(*m.value), label_y + 4.0, px(*m.value), axis_bottom, line);
        svg::TextStyle text;
        text.size = 11.0;
        text.bold = true;
        text.fill = svg::configuration_colour(m.name);
        text.halo = 3.0;
        const std::string label =
            std::string("median ") + m.name + " " + metres(*m.value);
        const bool right_half = px(*m.value) > kLeft + 0.6 * kPlotWidth;
        text.anchor = right_half ? "end" : "start";
        doc.text(px(*m.value) + (right_half ? -4.0 : 4.0), label_y, label, text);
        label_y += 16.0;
    }

    double y = kTop + 4.0;
    for (const svg::ClassGroup& group : groups) {
        svg::class_header(doc, y, group.observability_class, kLeft + kPlotWidth);
        y += kClassHeader;
        for (const int c : group.changes) {
            doc.begin_group(changes[c].id);
            svg::TextStyle label;
            label.size = 11.5;
            label.anchor = "end";
            doc.text(kLeft - 10.0, y + 0.5 * (change_height - kChangeGap) + 4.0,
                     changes[c].id, label);
            svg::Style marker;
            marker.fill = svg::class_colour(group.observability_class);
            doc.rect(26.0, y + 2.0, 5.0, change_height - kChangeGap - 4.0, marker);
            for (std::size_t k = 0; k < result.configurations.size(); ++k) {
                const ConfigurationResult& r = result.configurations[k];
                const std::string colour =
                    svg::configuration_colour(to_string(r.configuration));
                const double top = y + k * (kBar + kBarGap);
                svg::TextStyle value;
                value.size = 10.5;
                value.halo = 3.0;  // legible across the median lines
                if (c >= static_cast<int>(r.outcomes.size())) continue;
                const ChangeOutcome& o = r.outcomes[c];
                // Continuous sensing's first observation, a diamond on the bar's row.
                const ChangeOutcome* along =
                    continuous && c < static_cast<int>(r.continuous_outcomes.size()) &&
                            r.continuous_outcomes[c].distance
                        ? &r.continuous_outcomes[c]
                        : nullptr;
                if (along != nullptr) {
                    svg::Style diamond;
                    diamond.fill = "#ffffff";
                    diamond.stroke = colour;
                    diamond.stroke_width = 1.6;
                    const double dx = px(*along->distance), dy = top + kBar / 2.0;
                    const std::vector<svg::Point> shape{
                        {dx, dy - 5.5}, {dx + 5.5, dy}, {dx, dy + 5.5}, {dx - 5.5, dy}};
                    doc.polygon(shape, diamond);
                }
                if (!o.detected || !o.distance) {
                    svg::Style cross;
                    cross.stroke = colour;
                    cross.stroke_width = 2.0;
                    const double cx = kLeft + 8.0, cy = top + kBar / 2.0;
                    doc.line(cx - 4.5, cy - 4.5, cx + 4.5, cy + 4.5, cross);
                    doc.line(cx - 4.5, cy + 4.5, cx + 4.5, cy - 4.5, cross);
                    value.italic = true;
                    value.fill =
                        o.miss == MissReason::kCapability ? "#b00000" : "#444444";
                    std::string text =
                        std::string(to_string(r.configuration)) + ": missed (" +
                        (o.miss ? to_string(*o.miss) : "not observed") + ")";
                    if (along != nullptr) {
                        text += "; continuous: " + metres(*along->distance);
                    }
                    doc.text(
                        std::max(kLeft + 18.0,
                                 along != nullptr ? px(*along->distance) + 10.0 : 0.0),
                        top + kBar - 2.0, text, value);
                    continue;
                }
                svg::Style bar;
                bar.fill = colour;
                doc.rect(kLeft, top, std::max(px(*o.distance) - kLeft, 2.0), kBar, bar);
                std::string text = metres(*o.distance);
                if (r.configuration == Configuration::kBoth && o.resolved_by) {
                    text += std::string(" (") + to_string(*o.resolved_by) + ")";
                }
                if (*o.distance == 0.0) text += ", first station";
                doc.text(std::max(px(*o.distance), kLeft + 2.0) + 5.0, top + kBar - 2.0,
                         text, value);
            }
            y += change_height;
            doc.end_group();
        }
    }

    svg::bar_axes(doc, kLeft, kTop, kLeft + kPlotWidth, axis_bottom);

    svg::caption(doc, caption_top, caption_lines);
    return {"figure_distance.svg", title, doc.str()};
}

}  // namespace deltaseek
