#include <algorithm>
#include <cctype>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "deltaseek/study_report.h"
#include "study/route_stops.h"
#include "study/sensing_comparison.h"
#include "text_cells.h"

namespace deltaseek {
namespace {

using textfmt::fixed;
using textfmt::md;

std::string metres(const std::optional<double>& value, int digits = 2) {
    return value ? fixed(*value, digits) : "—";
}

// Ids and names may hold Markdown punctuation (IFC GlobalIds hold '_' and '$'):
// backslash-escape what would start emphasis, code, links, HTML or a table cell. An
// underscore inside a word never emphasises, so "hall_b" stays as it is.
std::string signed_count(int value) {
    return (value > 0 ? "+" : "") + std::to_string(value);
}

std::string class_name(const std::string& observability_class) {
    return observability_class.empty() ? "unclassified" : observability_class;
}

const Capability& capability_of(const StudyResult& result, Sensor sensor) {
    return sensor == Sensor::kChassis ? result.chassis_capability
                                      : result.wrist_capability;
}

bool has_count(const Capability& capability, int change) {
    return change < static_cast<int>(capability.admissible_counts.size());
}

// "14 of 240 chassis poses", "0 of 240 chassis and 35 of 1200 wrist poses".
std::string admissible_text(const StudyResult& result, Configuration configuration,
                            int change) {
    std::vector<std::string> parts;
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        if (!uses(configuration, sensor)) continue;
        const Capability& capability = capability_of(result, sensor);
        const std::string count =
            has_count(capability, change)
                ? std::to_string(capability.admissible_counts[change])
                : "?";
        parts.push_back(count + " of " + std::to_string(capability.poses.size()) + " " +
                        to_string(sensor));
    }
    std::string out;
    for (std::size_t i = 0; i < parts.size(); ++i)
        out += (i == 0 ? "" : " and ") + parts[i];
    return out + " poses";
}

// The best V any pose of the configuration's camera(s) reaches in the exhaustive sweep.
double best_over_poses(const StudyResult& result, Configuration configuration,
                       int change) {
    double best = 0.0;
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        const Capability& capability = capability_of(result, sensor);
        if (uses(configuration, sensor) &&
            change < static_cast<int>(capability.best.size())) {
            best = std::max(best, capability.best[change]);
        }
    }
    return best;
}

std::string miss_text(const ChangeOutcome& outcome, const StudyResult& result,
                      Configuration configuration, int change) {
    if (outcome.miss == MissReason::kCapability) {
        return "capability limit — admissible from " +
               admissible_text(result, configuration, change) +
               ", so no route could observe it (best V over all of them " +
               fixed(best_over_poses(result, configuration, change), 3) + ")";
    }
    if (outcome.miss == MissReason::kRouting) {
        return "routing outcome — admissible from " +
               admissible_text(result, configuration, change) +
               ", the route did not reach one (best V along the route " +
               fixed(outcome.best_visibility, 3) + ")";
    }
    return "not observed";
}

std::string miss_cell(const ChangeOutcome& outcome) {
    if (outcome.detected) return "—";
    if (outcome.miss == MissReason::kCapability) return "capability limit";
    if (outcome.miss == MissReason::kRouting) return "routing outcome";
    return "";
}

int admissible_sum(const StudyResult& result, Configuration configuration, int change) {
    int sum = 0;
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        const Capability& capability = capability_of(result, sensor);
        if (uses(configuration, sensor) && has_count(capability, change)) {
            sum += capability.admissible_counts[change];
        }
    }
    return sum;
}

std::string posture_name(const Robot& robot, int posture) {
    if (posture < 0 || posture >= static_cast<int>(robot.postures.size())) return "—";
    return md(robot.postures[posture].name);
}

// Classes in order of first appearance.
std::vector<std::string> classes_of(const std::vector<ChangeOutcome>& outcomes) {
    std::vector<std::string> classes;
    for (const ChangeOutcome& o : outcomes) {
        const std::string name = class_name(o.observability_class);
        bool seen = false;
        for (const std::string& c : classes) seen = seen || c == name;
        if (!seen) classes.push_back(name);
    }
    return classes;
}

std::string class_tally(const std::vector<ChangeOutcome>& outcomes) {
    std::string out;
    for (const std::string& c : classes_of(outcomes)) {
        int total = 0, observed = 0;
        for (const ChangeOutcome& o : outcomes) {
            if (class_name(o.observability_class) != c) continue;
            ++total;
            observed += o.detected ? 1 : 0;
        }
        if (!out.empty()) out += ", ";
        out += md(c) + " " + std::to_string(observed) + "/" + std::to_string(total);
    }
    return out;
}

const ConfigurationResult* find_configuration(const StudyResult& result,
                                              Configuration configuration) {
    for (const ConfigurationResult& r : result.configurations) {
        if (r.configuration == configuration) return &r;
    }
    return nullptr;
}

void results_section(std::string& out, const StudyResult& result) {
    out += "## Results\n\n";
    if (result.configurations.empty()) {
        out += "No route configuration was run.\n\n";
        return;
    }
    for (const ConfigurationResult& r : result.configurations) {
        const std::string name = to_string(r.configuration);
        out += "- **" + name + "** route: observed " + std::to_string(r.detected) +
               " of " + std::to_string(r.outcomes.size()) + " changes";
        if (!r.outcomes.empty()) out += " (" + class_tally(r.outcomes) + ")";
        out += "; " + stops_and_viewpoints(result, r.route) + ", " +
               fixed(r.route.budget_used, 1) + " m driven";
        if (result.budget > 0.0)
            out += " of the " + fixed(result.budget, 1) + " m budget";
        out += ".\n";
        for (int c = 0; c < static_cast<int>(r.outcomes.size()); ++c) {
            const ChangeOutcome& o = r.outcomes[c];
            if (o.detected) continue;
            out += "  - " + md(o.change_id) + ": " +
                   miss_text(o, result, r.configuration, c) + ".\n";
        }
    }
    out += "\n";
    const ConfigurationResult* chassis =
        find_configuration(result, Configuration::kChassis);
    const ConfigurationResult* wrist = find_configuration(result, Configuration::kWrist);
    if (result.median_chassis && result.median_wrist && chassis != nullptr &&
        wrist != nullptr) {
        int both = 0;
        for (std::size_t c = 0;
             c < chassis->outcomes.size() && c < wrist->outcomes.size(); ++c) {
            both += chassis->outcomes[c].detected && wrist->outcomes[c].detected ? 1 : 0;
        }
        out +=
            "Over the " + std::to_string(both) +
            " changes both the chassis and the wrist routes observe, the median drivable "
            "distance to first observation is " +
            fixed(*result.median_wrist, 1) + " m (wrist) against " +
            fixed(*result.median_chassis, 1) + " m (chassis).\n\n";
    }
    out +=
        "A change counts as observed at the first route station whose evidence reaches "
        "V ≥ " +
        fixed(kAdmissibleVisibility, 2) +
        " (V: share of the element's surface samples visible). A miss is a "
        "**capability limit** when no candidate pose of the configuration's camera(s) "
        "observes the change at all, and a **routing outcome** when such poses exist "
        "but the greedy route, planned on the nominal model, did not visit one.\n\n";
}

void outcome_tables(std::string& out, const StudyResult& result) {
    out += "## Changes per configuration\n\n";
    for (const ConfigurationResult& r : result.configurations) {
        out += "### " + std::string(to_string(r.configuration)) + "\n\n";
        out +=
            "| Change | Class | Type | Observed | Distance (m) | Station | Resolved by | "
            "Best V | Miss | Admissible poses |\n";
        out += "|---|---|---|---|---:|---:|---|---:|---|---:|\n";
        for (int c = 0; c < static_cast<int>(r.outcomes.size()); ++c) {
            const ChangeOutcome& o = r.outcomes[c];
            out += "| " + md(o.change_id) + " | " +
                   md(class_name(o.observability_class)) + " | " + to_string(o.type) +
                   " | " + (o.detected ? "yes" : "no") + " | " + metres(o.distance) +
                   " | " + (o.station ? std::to_string(*o.station + 1) : "—") + " | " +
                   (o.resolved_by ? to_string(*o.resolved_by) : "—") + " | " +
                   fixed(o.best_visibility, 3) + " | " + miss_cell(o) + " | " +
                   std::to_string(admissible_sum(result, r.configuration, c)) + " |\n";
        }
        out += "\n";
    }
}

void capability_table(std::string& out, const StudyResult& result,
                      const SceneBundle& bundle) {
    const Capability& chassis = result.chassis_capability;
    const Capability& wrist = result.wrist_capability;
    out += "## Capability (exhaustive)\n\n";
    out +=
        "Every distinct candidate pose of each camera, scored against the actual scene: "
        "how many observe each change with V ≥ " +
        fixed(kAdmissibleVisibility, 2) + ", and the best V any of them reaches.\n\n";
    const std::string nc = std::to_string(chassis.poses.size());
    const std::string nw = std::to_string(wrist.poses.size());
    out += "| Change | Class | Chassis poses (of " + nc +
           ") | Chassis share | Chassis best V | "
           "Wrist poses (of " +
           nw + ") | Wrist share | Wrist best V |\n";
    out += "|---|---|---:|---:|---:|---:|---:|---:|\n";
    const auto share = [](const Capability& cap, int c) {
        if (cap.poses.empty() || !has_count(cap, c)) return std::string("—");
        return fixed(100.0 * cap.admissible_counts[c] / cap.poses.size(), 1) + " %";
    };
    const auto count = [](const Capability& cap, int c) {
        return has_count(cap, c) ? std::to_string(cap.admissible_counts[c])
                                 : std::string("—");
    };
    const auto best = [](const Capability& cap, int c) {
        return c < static_cast<int>(cap.best.size()) ? fixed(cap.best[c], 3)
                                                     : std::string("—");
    };
    for (int c = 0; c < static_cast<int>(bundle.scenario.changes.size()); ++c) {
        const Change& change = bundle.scenario.changes[c];
        out += "| " + md(change.id) + " | " + md(class_name(change.observability_class)) +
               " | " + count(chassis, c) + " | " + share(chassis, c) + " | " +
               best(chassis, c) + " | " + count(wrist, c) + " | " + share(wrist, c) +
               " | " + best(wrist, c) + " |\n";
    }
    out += "\n";
}

void medians_section(std::string& out, const StudyResult& result) {
    out += "## Distance to first observation\n\n";
    out +=
        "Drivable metres along the route from its first station (the drive from the "
        "start "
        "to the first station counts against the budget, not here).\n\n";
    if (result.median_chassis && result.median_wrist) {
        out +=
            "- Median, changes observed by both the chassis and the wrist routes: "
            "chassis " +
            fixed(*result.median_chassis, 2) + " m, wrist " +
            fixed(*result.median_wrist, 2) + " m.\n\n";
    } else {
        out +=
            "- Median: none (no change is observed by both the chassis and the wrist "
            "routes).\n\n";
    }
}

void paths_section(std::string& out, const StudyResult& result) {
    const PathStatistics& p = result.paths;
    out += "## Path statistics\n\n";
    out +=
        "Drivable over straight-line distance between every pair of candidate positions "
        "(occupancy grid " +
        fixed(p.resolution, 2) + " m, obstacles inflated by " + fixed(p.inflation, 3) +
        " m).\n\n";
    out += "- Pairs: " + std::to_string(p.pairs) +
           " (left out: " + std::to_string(p.unreachable_pairs) + " unreachable, " +
           std::to_string(p.coincident_pairs) + " coincident).\n";
    if (p.pairs == 0) {
        out += "- Ratio: none (no reachable pair).\n\n";
        return;
    }
    out += "- Ratio, over the reachable pairs only: mean " + fixed(p.mean_ratio, 3) +
           ", SD " + fixed(p.sd_ratio, 3) + ", min " + fixed(p.min_ratio, 3) + ", max " +
           fixed(p.max_ratio, 3);
    const int n = static_cast<int>(result.poses.candidates.positions.size());
    if (p.max_pair_first >= 0 && p.max_pair_second >= 0 && p.max_pair_first < n &&
        p.max_pair_second < n) {
        const Eigen::Vector2d& a = result.poses.candidates.positions[p.max_pair_first];
        const Eigen::Vector2d& b = result.poses.candidates.positions[p.max_pair_second];
        out += " (between (" + fixed(a.x(), 3) + ", " + fixed(a.y(), 3) + ") and (" +
               fixed(b.x(), 3) + ", " + fixed(b.y(), 3) + "))";
    }
    out += ".\n\n";
}

void envelope_section(std::string& out, const StudyResult& result) {
    const EnvelopeReport& e = result.envelope;
    out += "## Vertical sensing envelope\n\n";
    out += "Highest world z each camera sees at the " + fixed(e.far, 2) +
           " m axial cutoff: z_max = h + far · (cos p · t − sin p), h the camera height, "
           "p its "
           "pitch below the horizon, t the tangent of the half-angle of its image axis "
           "nearest "
           "vertical.\n\n";
    out +=
        "| Camera | Height (m) | Pitch (rad) | tan half-angle | Reach (m) | Numeric "
        "reach (m) |\n";
    out += "|---|---:|---:|---:|---:|---:|\n";
    const auto row = [&](const std::string& name, const CameraEnvelope& c) {
        out += "| " + md(name) + " | " + fixed(c.height, 4) + " | " + fixed(c.pitch, 4) +
               " | " + fixed(c.tan_half, 4) + " | " + fixed(c.reach, 4) + " | " +
               fixed(c.numeric_reach, 4) + " |\n";
    };
    row("chassis", e.chassis);
    for (const CameraEnvelope& w : e.wrist) row("wrist, " + w.name, w);
    out += "\n";
    out += "- Chassis reach: " + fixed(e.chassis.reach, 4) + " m.\n";
    out += "- Wrist reach (best posture): " + fixed(e.wrist_reach, 4) + " m.\n";
    out += "- Ceiling: " +
           (e.ceiling ? fixed(*e.ceiling, 4) + " m" : std::string("none found")) + ".\n";
    if (e.band) {
        out += "- Wrist-only band between the chassis reach and the ceiling: " +
               fixed(*e.band, 4) + " m.\n";
    }
    for (const HeightChange& h : e.height_changes) {
        const double mm = 1000.0 * h.above_chassis;
        out += "- " + md(h.id) + ": bottom at " + fixed(h.bottom, 4) + " m, " +
               fixed(mm < 0.0 ? -mm : mm, 1) + " mm " + (mm >= 0.0 ? "above" : "below") +
               " the chassis reach.\n";
    }
    out += "- Closed form against numeric far-plane sampling: max difference " +
           fixed(1000.0 * e.numeric_max_error, 2) + " mm.\n\n";
}

void routes_section(std::string& out, const StudyResult& result, const Robot& robot) {
    out += "## Routes\n\n";
    out +=
        "Greedy open-loop routes planned on the nominal model from the start (" +
        fixed(result.start.x(), 3) + ", " + fixed(result.start.y(), 3) +
        "); cumulative distances count from the first station. A stop is a base position "
        "where the robot halts; a station (viewpoint) is one camera pose, a heading and "
        "arm posture, taken there.\n\n";
    for (const ConfigurationResult& r : result.configurations) {
        out += "### " + std::string(to_string(r.configuration)) + " route\n\n";
        // Stops: runs of stations at one base position, as numbered on the room map.
        std::vector<int> stop_of(r.route.stations.size(), 0);
        int stops = 0;
        std::optional<Eigen::Vector2d> previous;
        for (std::size_t s = 0; s < r.route.stations.size(); ++s) {
            const std::optional<Eigen::Vector2d> xy =
                station_xy(result, r.route.stations[s]);
            if (xy && (!previous || (*xy - *previous).norm() > 1e-9)) {
                ++stops;
                previous = xy;
            }
            stop_of[s] = stops;
        }
        out += stops_and_viewpoints(result, r.route) + ", " +
               fixed(r.route.budget_used, 2) +
               " m driven (the drive from the start included)";
        if (!r.route.unreachable_viewpoints.empty()) {
            out += "; " + std::to_string(r.route.unreachable_viewpoints.size()) +
                   " viewpoints unreachable from the start";
        }
        out += ".";
        if (r.configuration == Configuration::kChassis) {
            out +=
                " Viewpoints are base pose x arm posture for every configuration and the "
                "chassis camera does not move with the arm, so a chassis route may take "
                "one camera pose more than once.";
        }
        out += "\n\n";
        if (r.route.stations.empty()) continue;
        out +=
            "| # | Stop | Base x (m) | Base y (m) | Yaw (rad) | Posture | Step (m) | "
            "Cumulative (m) | Gain (bits) | First observed here |\n";
        out += "|---:|---:|---:|---:|---:|---|---:|---:|---:|---|\n";
        for (int s = 0; s < static_cast<int>(r.route.stations.size()); ++s) {
            const RouteStation& station = r.route.stations[s];
            std::string x = "—", y = "—", yaw = "—", posture = "—";
            if (station.viewpoint >= 0 &&
                station.viewpoint < static_cast<int>(result.poses.viewpoints.size())) {
                const Viewpoint& v = result.poses.viewpoints[station.viewpoint];
                posture = posture_name(robot, v.posture);
                if (v.base_pose >= 0 &&
                    v.base_pose <
                        static_cast<int>(result.poses.candidates.base_pose_count())) {
                    const BasePose& base = result.poses.candidates.base_pose(v.base_pose);
                    x = fixed(base.xy.x(), 3);
                    y = fixed(base.xy.y(), 3);
                    yaw = fixed(base.yaw, 4);
                }
            }
            std::string firsts;
            for (const ChangeOutcome& o : r.outcomes) {
                if (!o.station || *o.station != s) continue;
                firsts += (firsts.empty() ? "" : ", ") + md(o.change_id);
                if (o.resolved_by)
                    firsts += std::string(" (") + to_string(*o.resolved_by) + ")";
            }
            out += "| " + std::to_string(s + 1) + " | " + std::to_string(stop_of[s]) +
                   " | " + x + " | " + y + " | " + yaw + " | " + posture + " | " +
                   fixed(station.step, 2) + " | " + fixed(station.cumulative, 2) + " | " +
                   fixed(station.gain, 3) + " | " + (firsts.empty() ? "—" : firsts) +
                   " |\n";
        }
        out += "\n";
    }
}

}  // namespace

// Continuous sensing beside the stations-only result, per configuration; nothing for
// a stations-only study (its study.md stays as it was).
void continuous_section(std::string& out, const StudyResult& result) {
    const std::vector<SensingComparison> comparisons = compare_sensing(result);
    if (comparisons.empty()) return;
    out += "## Continuous sensing\n\n";
    out += "The same routes, sensed every " + fixed(result.continuous.sample_step, 2) +
           " m along the driven path (heading along the direction of travel, the wrist "
           "in the previous station's posture) and every " +
           fixed(result.continuous.turn_step * 180.0 / std::numbers::pi, 1) +
           "° while turning in place at each station; distances from the first "
           "station. The paper states that continuous sensing recovers one "
           "incidence-class change and leaves the height result unchanged.\n\n";
    out +=
        "| configuration | samples | stations only | along the path | incidence | height "
        "| the paper's statement |\n|---|---|---|---|---|---|---|\n";
    for (const SensingComparison& c : comparisons) {
        out += "| " + std::string(to_string(c.configuration)) + " | " +
               std::to_string(c.samples) + " | " + std::to_string(c.stations) + " | " +
               std::to_string(c.continuous) + " | " +
               signed_count(c.gained("incidence")) + " | " +
               signed_count(c.gained("height")) + " | " + to_string(c.verdict()) + " |\n";
    }
    out +=
        "\n| configuration | change | class | stations only (m) | along the path (m) |\n"
        "|---|---|---|---|---|\n";
    for (const SensingComparison& c : comparisons) {
        const ConfigurationResult* r = find_configuration(result, c.configuration);
        for (std::size_t i = 0; i < r->outcomes.size(); ++i) {
            const ChangeOutcome& at = r->outcomes[i];
            const ChangeOutcome& along = r->continuous_outcomes[i];
            if (!at.detected && !along.detected) continue;
            out += "| " + std::string(to_string(c.configuration)) + " | " +
                   md(at.change_id) + " | " + class_name(at.observability_class) + " | " +
                   (at.detected ? metres(at.distance) : std::string("missed")) + " | " +
                   metres(along.distance) +
                   (at.detected ? std::string() : std::string(" (recovered)")) + " |\n";
        }
    }
    out += "\n";
}

std::string study_markdown(const StudyResult& result, const SceneBundle& bundle,
                           const Robot& robot) {
    std::string out;
    const std::string scene = result.scene_name.empty() ? bundle.name : result.scene_name;
    out += "# deltaseek study: " + md(scene) + "\n\n";
    out += "Which of the " + std::to_string(bundle.scenario.changes.size()) +
           " as-built changes";
    if (!bundle.scenario.id.empty()) out += " of scenario " + md(bundle.scenario.id);
    out +=
        " a robot finds with its chassis camera, its wrist camera, or both, along a "
        "budgeted route planned on the nominal model";
    if (!robot.name.empty()) out += " (robot " + md(robot.name) + ")";
    out +=
        ". Candidate poses: " + std::to_string(result.poses.candidates.positions.size()) +
        " positions, " + std::to_string(result.poses.candidates.base_pose_count()) +
        " base poses, " + std::to_string(result.chassis_capability.poses.size()) +
        " distinct chassis and " + std::to_string(result.wrist_capability.poses.size()) +
        " wrist camera poses (" + std::to_string(robot.postures.size()) +
        " arm postures).\n\n";

    // Each figure stands right after the results it illustrates; the long per-station
    // route tables come last, so a reader sees every figure before them.
    const std::vector<Figure> figures = study_figures(result, bundle, robot);
    const auto figure = [&](const std::string& file_name) {
        for (const Figure& f : figures) {
            if (f.file_name == file_name) {
                out += "![" + md(f.title) + "](" + f.file_name + ")\n\n";
            }
        }
    };
    results_section(out, result);
    continuous_section(out, result);
    figure("figure_room_map.svg");
    outcome_tables(out, result);
    capability_table(out, result, bundle);
    figure("figure_pose_share.svg");
    medians_section(out, result);
    figure("figure_distance.svg");
    envelope_section(out, result);
    figure("figure_envelope.svg");
    paths_section(out, result);
    routes_section(out, result, robot);
    return out;
}

}  // namespace deltaseek

namespace deltaseek {

std::string study_markdown(const Provenance& provenance, const StudyResult& result,
                           const SceneBundle& bundle, const Robot& robot) {
    std::string out = study_markdown(result, bundle, robot);
    while (out.size() >= 2 && out.compare(out.size() - 2, 2, "\n\n") == 0) out.pop_back();
    return out + "\n" + provenance_markdown(provenance);
}

}  // namespace deltaseek
