#include <cctype>
#include <string>
#include <string_view>
#include <vector>

#include "deltaseek/replay_report.h"
#include "deltaseek/report_page.h"
#include "study/text_cells.h"

namespace deltaseek {
namespace {

using textfmt::fixed;
using textfmt::md;

std::string percent(double rate) { return fixed(100.0 * rate, 1) + " %"; }

std::string sensors_text(Configuration sensors) {
    return sensors == Configuration::kBoth ? "wrist and chassis" : to_string(sensors);
}

}  // namespace

std::string replay_markdown(const ReplayResult& result, const SceneBundle& bundle,
                            const Trajectory& trajectory, const ReplayOptions& options) {
    const ReplaySummary& s = result.summary;
    std::string text = "# Replay of trajectory " + md(result.trajectory_id) + "\n\n";
    text += "Scene " + md(bundle.name) + ", scenario " + md(result.scenario_id) + ": " +
            std::to_string(s.deviation_count) + " changes. Trajectory " +
            md(trajectory.path.empty() ? result.trajectory_id : trajectory.path) + ": " +
            std::to_string(s.viewpoint_count) + " viewpoints, " +
            std::to_string(result.wrist_poses) + " wrist and " +
            std::to_string(result.chassis_poses) + " chassis camera poses scored (" +
            sensors_text(options.sensors) + " active, far " +
            fixed(options.camera.far, 2) + " m).\n\n";
    if (result.wrist_poses + result.chassis_poses == 0) {
        text += "No camera pose scored: the trajectory has no " +
                std::string(to_string(options.sensors)) +
                " camera (a viewpoint without a `sensors` mapping has one camera, its "
                "`camera` pose, read as the wrist camera).\n\n";
    }
    text += "- detected: " + std::to_string(s.detected_count) + " of " +
            std::to_string(s.deviation_count) + " (" + percent(s.detection_rate) + ")\n";
    text += "- total traversal distance: " + fixed(s.total_traversal_distance, 3) +
            " m (" + to_string(options.distance) +
            ", from the first viewpoint; the leg from the start is not counted)\n";
    if (result.snapped_bases > 0) {
        text += "- bases inside an obstacle, snapped to the nearest free cell: " +
                std::to_string(result.snapped_bases) + "\n";
    }
    text += "\n| budget | distance (m) | detections | rate |\n|---|---:|---:|---:|\n";
    for (const BudgetPoint& b : s.at_budget) {
        text += "| " + b.key + " | " + fixed(b.distance, 3) + " | " +
                std::to_string(b.detections) + " | " + percent(b.detection_rate) + " |\n";
    }
    text +=
        "\n| change | class | type | detected | viewpoint | sensor | evidence | best V | "
        "distance (m) |\n|---|---|---|---|---:|---|---|---:|---:|\n";
    for (const DetectionRecord& r : result.detections) {
        text += "| " + md(r.id) + " | " + md(r.observability_class) + " | " +
                to_string(r.type) + " | " + (r.detected ? "yes" : "no") + " | " +
                (r.first_viewpoint ? std::to_string(*r.first_viewpoint) : "—") + " | " +
                (r.sensor ? to_string(*r.sensor) : "—") + " | " +
                (r.evidence ? to_string(*r.evidence) : "—") + " | " +
                fixed(r.best_visible_fraction, 4) + " | " +
                (r.distance_at_detection ? fixed(*r.distance_at_detection, 3) : "—") +
                " |\n";
    }
    text +=
        "\nA change is detected at the first viewpoint, and within it the first active "
        "camera, whose evidence reaches V >= 0.05 (docs/replay.md).\n";
    return text;
}

FileSet replay_files(const Provenance& provenance, const ReplayResult& result,
                     const SceneBundle& bundle, const Trajectory& trajectory,
                     const ReplayOptions& options) {
    std::vector<Figure> figures{{"figure_detection_distance.svg",
                                 "Detections against distance",
                                 replay_figure(result, trajectory, options)}};
    const std::string markdown = replay_markdown(result, bundle, trajectory, options) +
                                 "\n![" + figures[0].title + "](" + figures[0].file_name +
                                 ")\n\n" + provenance_markdown(provenance);
    FileSet files{{"replay.json", replay_json(provenance, result)},
                  {"replay.md", markdown},
                  {"index.html", report_html("deltaseek replay: " + result.trajectory_id,
                                             markdown, figures)}};
    for (Figure& figure : figures)
        files.emplace_back(figure.file_name, std::move(figure.svg));
    return files;
}

}  // namespace deltaseek
