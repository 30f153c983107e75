#include "deltaseek/reports.h"

#include <algorithm>
#include <numbers>

#include <nlohmann/json.hpp>

#include "deltaseek/comparison_report.h"
#include "deltaseek/pose.h"
#include "deltaseek/replay_report.h"
#include "io/build_info.h"
#include "study/json_numbers.h"
#include "study/part_json.h"
#include "study/sensing_comparison.h"

namespace deltaseek {

using json = nlohmann::ordered_json;
using jsonfmt::rounded;

namespace {

json pose_entry(const SensorPose& pose, const CandidateSet& candidates,
                const Robot& robot) {
    const BasePose& base = candidates.base_pose(pose.base_pose);
    json entry;
    entry["sensor"] = to_string(pose.sensor);
    entry["base"] = {rounded(base.xy.x()), rounded(base.xy.y()), rounded(base.yaw, 7)};
    entry["posture"] =
        pose.posture < 0 ? json(nullptr) : json(robot.postures[pose.posture].name);
    const Pose p = pose_from_isometry(pose.world_from_camera);
    entry["xyz"] = rounded(p.xyz);
    entry["rpy"] = rounded(p.rpy);
    return entry;
}

json camera_envelope_entry(const CameraEnvelope& e) {
    return {{"posture", e.name},
            {"height", rounded(e.height, 4)},
            {"pitch", rounded(e.pitch, 4)},
            {"reach", rounded(e.reach, 4)},
            {"numeric_reach", rounded(e.numeric_reach, 4)}};
}

// What the sweep document says of one embodiment, from a Capability or a SweepPart.
struct SweepSummary {
    Sensor sensor = Sensor::kChassis;
    std::size_t poses = 0;
    std::int64_t rays = 0;
    std::vector<std::int64_t> counts;  // per change
    std::vector<double> best;          // per change
};

SweepSummary summary_of(const Capability& c) {
    return {
        c.sensor, c.poses.size(), c.stats.rays,
        std::vector<std::int64_t>(c.admissible_counts.begin(), c.admissible_counts.end()),
        c.best};
}

SweepSummary summary_of(const SweepPart& part) {
    return {part.sensor, static_cast<std::size_t>(part.poses), part.stats.rays,
            part.admissible, part.best_values()};
}

json sweep_entry(const std::vector<SweepSummary>& sweeps,
                 const std::vector<ChangeLabel>& changes) {
    json entry;
    std::size_t poses = 0;
    std::int64_t rays = 0;
    for (const SweepSummary& c : sweeps) {
        poses += c.poses;
        rays += c.rays;
    }
    entry["sensor"] = sweeps.size() == 1 ? to_string(sweeps[0].sensor) : "both";
    entry["distinct_poses"] = poses;
    entry["rays"] = rays;
    json counts = json::object();
    json best = json::object();
    for (std::size_t i = 0; i < changes.size(); ++i) {
        std::int64_t count = 0;
        double v = 0.0;
        for (const SweepSummary& c : sweeps) {
            count += c.counts[i];
            v = std::max(v, c.best[i]);
        }
        counts[changes[i].id] = count;
        best[changes[i].id] = rounded(v, 4);
    }
    entry["counts"] = std::move(counts);
    entry["best"] = std::move(best);
    return entry;
}

json envelope_entry(const EnvelopeReport& report) {
    json doc;
    doc["far"] = rounded(report.far, 4);
    doc["ceiling"] = report.ceiling ? json(rounded(*report.ceiling, 4)) : json(nullptr);
    doc["chassis"] = {{"height", rounded(report.chassis.height, 4)},
                      {"pitch", rounded(report.chassis.pitch, 4)},
                      {"reach", rounded(report.chassis.reach, 4)},
                      {"numeric_reach", rounded(report.chassis.numeric_reach, 4)}};
    json wrist = json::array();
    for (const CameraEnvelope& e : report.wrist)
        wrist.push_back(camera_envelope_entry(e));
    doc["wrist"] = std::move(wrist);
    doc["wrist_reach"] = rounded(report.wrist_reach, 4);
    doc["band"] = report.band ? json(rounded(*report.band, 4)) : json(nullptr);
    doc["higher_reach"] = higher_reach(report);
    doc["numeric_max_error"] = rounded(report.numeric_max_error, 6);
    json changes = json::array();
    for (const HeightChange& h : report.height_changes) {
        changes.push_back({{"id", h.id},
                           {"bottom", rounded(h.bottom, 4)},
                           {"above_chassis", rounded(h.above_chassis, 4)}});
    }
    doc["height_changes"] = std::move(changes);
    return doc;
}

json capability_entry(const Capability& capability, const Scenario& scenario) {
    json counts = json::object();
    json best = json::object();
    for (std::size_t i = 0; i < scenario.changes.size(); ++i) {
        counts[scenario.changes[i].id] = capability.admissible_counts[i];
        best[scenario.changes[i].id] = rounded(capability.best[i], 4);
    }
    return {{"counts", std::move(counts)},
            {"best", std::move(best)},
            {"distinct_poses", capability.poses.size()}};
}

// The ratios are over the reachable pairs only (`pairs`); with none they are null.
json paths_entry(const PathStatistics& paths) {
    const auto ratio = [&](double value) {
        return paths.pairs > 0 ? json(rounded(value, 4)) : json(nullptr);
    };
    return {{"pairs", paths.pairs},
            {"unreachable_pairs", paths.unreachable_pairs},
            {"coincident_pairs", paths.coincident_pairs},
            {"ratios_over", "reachable_pairs"},
            {"ratio_mean", ratio(paths.mean_ratio)},
            {"ratio_sd", ratio(paths.sd_ratio)},
            {"ratio_min", ratio(paths.min_ratio)},
            {"ratio_max", ratio(paths.max_ratio)},
            {"resolution", rounded(paths.resolution, 4)},
            {"inflation", rounded(paths.inflation, 4)}};
}

json optional_number(const std::optional<double>& value, int digits) {
    return value ? json(rounded(*value, digits)) : json(nullptr);
}

// The header every JSON output starts with (docs/schemas/provenance.schema.json),
// followed by the body's fields in their order.
std::string document(const Provenance& provenance, const json& body) {
    json doc;
    doc["schema_version"] = kJsonSchemaVersion;
    doc["deltaseek"] = {{"version", build_info().version},
                        {"commit", build_info().commit}};
    // The same files and options a part file's provenance holds.
    json source = part_json::provenance_json(provenance);
    doc["command"] = std::move(source["command"]);
    doc["inputs"] = {{"files", std::move(source["files"])},
                     {"options", std::move(source["options"])}};
    for (const auto& [key, value] : body.items()) doc[key] = value;
    return doc.dump(2) + "\n";
}

// One entry per change, scenario order: how a route (at its stations, or sensing
// continuously) observed it.
json outcome_entries(const std::vector<ChangeOutcome>& outcomes) {
    json entries = json::array();
    for (const ChangeOutcome& o : outcomes) {
        entries.push_back({{"deviation", o.change_id},
                           {"class", o.observability_class},
                           {"type", to_string(o.type)},
                           {"detected", o.detected},
                           {"distance_m", optional_number(o.distance, 3)},
                           {"resolved_by", o.resolved_by ? json(to_string(*o.resolved_by))
                                                         : json(nullptr)},
                           {"best_visible_fraction", rounded(o.best_visibility, 4)},
                           {"miss", o.miss ? json(to_string(*o.miss)) : json(nullptr)}});
    }
    return entries;
}

}  // namespace

std::string paths_json(const Provenance& provenance, const PathStatistics& paths) {
    return document(provenance, paths_entry(paths));
}

std::string study_json(const Provenance& provenance, const StudyResult& study,
                       const SceneBundle& bundle, const Robot& robot) {
    json doc;
    doc["scene"] = study.scene_name;
    json configurations = json::object();
    json routes = json::object();
    json budget_used = json::object();
    json driven_path = json::object();
    json continuous = json::object();
    for (const ConfigurationResult& r : study.configurations) {
        configurations[to_string(r.configuration)] = outcome_entries(r.outcomes);
        json stations = json::array();
        for (const RouteStation& s : r.route.stations) {
            const Viewpoint& v = study.poses.viewpoints[s.viewpoint];
            const BasePose& base = study.poses.candidates.base_pose(v.base_pose);
            stations.push_back(
                {{"base",
                  {rounded(base.xy.x()), rounded(base.xy.y()), rounded(base.yaw, 7)}},
                 {"posture", robot.postures[v.posture].name},
                 {"step_m", rounded(s.step, 3)},
                 {"cumulative_m", rounded(s.cumulative, 3)}});
        }
        routes[to_string(r.configuration)] = std::move(stations);
        json legs = json::array();
        for (std::size_t i = 0; i < r.legs.size(); ++i) {
            json points = json::array();
            for (const Eigen::Vector2d& p : r.legs[i].points)
                points.push_back(rounded(p));
            legs.push_back({{"station", i},
                            {"length_m", rounded(r.legs[i].length, 3)},
                            {"points", std::move(points)}});
        }
        driven_path[to_string(r.configuration)] = std::move(legs);
        budget_used[to_string(r.configuration)] = rounded(r.route.budget_used, 3);
    }
    doc["configurations"] = std::move(configurations);
    // Only for a continuous study, so a stations-only study.json stays as it was.
    const std::vector<SensingComparison> comparisons = compare_sensing(study);
    if (!comparisons.empty()) {
        json entries = json::object();
        for (const SensingComparison& c : comparisons) {
            const ConfigurationResult& r =
                *std::find_if(study.configurations.begin(), study.configurations.end(),
                              [&](const ConfigurationResult& x) {
                                  return x.configuration == c.configuration;
                              });
            json classes = json::object();
            for (const ClassComparison& k : c.classes) {
                classes[k.name] = {{"changes", k.changes},
                                   {"stations", k.stations},
                                   {"continuous", k.continuous}};
            }
            json recovered = json::array();
            for (const int i : c.recovered) recovered.push_back(r.outcomes[i].change_id);
            entries[to_string(c.configuration)] = {
                {"samples", c.samples},
                {"detected", c.continuous},
                {"stations_detected", c.stations},
                {"by_class", std::move(classes)},
                {"recovered", std::move(recovered)},
                {"paper_statement", to_string(c.verdict())},
                {"outcomes", outcome_entries(r.continuous_outcomes)}};
        }
        doc["continuous_sensing"] = {
            {"sample_step_m", study.continuous.sample_step},
            {"turn_step_deg",
             rounded(study.continuous.turn_step * 180.0 / std::numbers::pi, 6)},
            {"configurations", std::move(entries)}};
    }
    doc["pose_counts"] = {
        {"chassis", capability_entry(study.chassis_capability, bundle.scenario)},
        {"wrist", capability_entry(study.wrist_capability, bundle.scenario)}};
    json chassis_capability = json::array();
    for (std::size_t i = 0; i < bundle.scenario.changes.size(); ++i) {
        if (study.chassis_capability.admissible_counts[i] > 0) {
            chassis_capability.push_back(bundle.scenario.changes[i].id);
        }
    }
    doc["chassis_capability"] = std::move(chassis_capability);
    doc["candidate_base_poses"] = study.poses.candidates.base_pose_count();
    doc["start"] = rounded(study.start);
    doc["median_distance_m"] = {{"chassis", optional_number(study.median_chassis, 3)},
                                {"wrist", optional_number(study.median_wrist, 3)}};
    doc["paths"] = paths_entry(study.paths);
    doc["envelope"] = envelope_entry(study.envelope);
    // Only for another planner than the paper's: the default document stays as it was.
    if (study.planner != StudyOptions{}.planner) doc["planner"] = study.planner;
    doc["routes"] = std::move(routes);
    doc["budget_used_m"] = std::move(budget_used);
    doc["driven_path"] = std::move(driven_path);
    return document(provenance, doc);
}

namespace {

std::string sweep_document(const Provenance& provenance,
                           const std::vector<SweepSummary>& sweeps,
                           const std::vector<ChangeLabel>& changes, double seconds) {
    json doc = sweep_entry(sweeps, changes);
    if (sweeps.size() > 1) {
        json per_sensor = json::object();
        for (const SweepSummary& c : sweeps) {
            per_sensor[to_string(c.sensor)] = sweep_entry({c}, changes);
        }
        doc["per_sensor"] = std::move(per_sensor);
    }
    doc["seconds"] = rounded(seconds, 6);
    return document(provenance, doc);
}

}  // namespace

std::string sweep_json(const Provenance& provenance,
                       const std::vector<Capability>& sweeps, const Scenario& scenario,
                       double seconds) {
    std::vector<SweepSummary> summaries;
    for (const Capability& c : sweeps) summaries.push_back(summary_of(c));
    return sweep_document(provenance, summaries, change_labels(scenario), seconds);
}

std::string sweep_json(const Provenance& provenance, const std::vector<SweepPart>& sweeps,
                       const Scenario& scenario, double seconds) {
    return sweep_json(provenance, sweeps, change_labels(scenario), seconds);
}

std::string sweep_json(const Provenance& provenance, const std::vector<SweepPart>& sweeps,
                       const std::vector<ChangeLabel>& changes, double seconds) {
    std::vector<SweepSummary> summaries;
    for (const SweepPart& part : sweeps) summaries.push_back(summary_of(part));
    return sweep_document(provenance, summaries, changes, seconds);
}

std::string poses_json(const Provenance& provenance, const CandidateSet& candidates,
                       const Robot& robot, const std::vector<SensorPose>& chassis,
                       const std::vector<SensorPose>& wrist) {
    json doc;
    doc["positions"] = candidates.positions.size();
    doc["base_poses"] = candidates.base_pose_count();
    doc["sensor_poses"] = {{"chassis", chassis.size()}, {"wrist", wrist.size()}};
    doc["grid_origin"] = rounded(candidates.grid_origin);
    doc["start"] =
        candidates.start_position < 0 ? json(nullptr) : rounded(candidates.start());
    json poses = json::array();
    for (const SensorPose& p : chassis) poses.push_back(pose_entry(p, candidates, robot));
    for (const SensorPose& p : wrist) poses.push_back(pose_entry(p, candidates, robot));
    doc["poses"] = std::move(poses);
    return document(provenance, doc);
}

void write_poses_json(const Provenance& provenance, const CandidateSet& candidates,
                      const Robot& robot,
                      const std::function<void(std::string_view)>& write,
                      const std::function<void(std::int64_t, std::int64_t)>& progress) {
    const std::int64_t bases = candidates.base_pose_count();
    const std::int64_t chassis = bases * sensor_poses_per_base(robot, Sensor::kChassis);
    const std::int64_t wrist = bases * sensor_poses_per_base(robot, Sensor::kWrist);
    json doc;
    doc["positions"] = candidates.positions.size();
    doc["base_poses"] = bases;
    doc["sensor_poses"] = {{"chassis", chassis}, {"wrist", wrist}};
    doc["grid_origin"] = rounded(candidates.grid_origin);
    doc["start"] =
        candidates.start_position < 0 ? json(nullptr) : rounded(candidates.start());
    doc["poses"] = json::array();
    std::string text = document(provenance, doc);
    if (chassis + wrist == 0) {
        write(text);
        return;
    }
    // "poses" is the last field: its entries go where dump() wrote the empty list,
    // each dumped alone and indented two levels, so the bytes are those of one dump.
    const std::string_view empty_tail = "[]\n}\n";
    text.resize(text.size() - empty_tail.size());
    text += "[\n";
    const std::int64_t total = chassis + wrist;
    std::int64_t done = 0;
    if (progress) progress(0, total);
    std::vector<SensorPose> tile;
    constexpr std::int64_t kTile = 4096;  // base poses per batch of entries
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        for (std::int64_t first = 0; first < bases; first += kTile) {
            sensor_poses(candidates, robot, sensor, first, std::min(bases, first + kTile),
                         tile);
            for (const SensorPose& p : tile) {
                if (done > 0) text += ",\n";
                text += "    ";
                for (const char c : pose_entry(p, candidates, robot).dump(2)) {
                    text += c;
                    if (c == '\n') text += "    ";
                }
                ++done;
            }
            if (text.size() >= (std::size_t{1} << 20)) {
                write(text);
                text.clear();
            }
            if (progress) progress(done, total);
        }
    }
    text += "\n  ]\n}\n";
    write(text);
}

std::string envelope_json(const Provenance& provenance, const EnvelopeReport& report) {
    return document(provenance, envelope_entry(report));
}

}  // namespace deltaseek

namespace deltaseek {
namespace {

json replay_record(const DetectionRecord& r) {
    return {
        {"id", r.id},
        {"type", to_string(r.type)},
        {"element_id", r.element_id},
        {"element_class", r.element_class},
        {"class", r.observability_class},
        {"severity", r.severity},
        {"detected", r.detected},
        {"first_viewpoint", r.first_viewpoint ? json(*r.first_viewpoint) : json(nullptr)},
        {"best_visible_fraction", r.best_visible_fraction},
        {"evidence", r.evidence ? json(to_string(*r.evidence)) : json(nullptr)},
        {"sensor", r.sensor ? json(to_string(*r.sensor)) : json(nullptr)},
        {"distance_at_detection",
         r.distance_at_detection ? json(*r.distance_at_detection) : json(nullptr)}};
}

}  // namespace

std::string replay_json(const Provenance& provenance, const ReplayResult& result) {
    const ReplaySummary& s = result.summary;
    json doc;
    doc["summary"] = {{"deviation_count", s.deviation_count},
                      {"detected_count", s.detected_count},
                      {"detection_rate", s.detection_rate},
                      {"viewpoint_count", s.viewpoint_count},
                      {"total_traversal_distance", s.total_traversal_distance}};
    json budgets = json::object();
    for (const BudgetPoint& b : s.at_budget) {
        budgets[b.key] = {{"distance", b.distance},
                          {"detections", b.detections},
                          {"detection_rate", b.detection_rate}};
    }
    doc["detection_rate_at_budget"] = std::move(budgets);
    json curve = json::array();
    for (const CurvePoint& p : s.budget_curve) {
        curve.push_back({{"viewpoint_index", p.viewpoint_index},
                         {"distance", p.distance},
                         {"detections", p.detections},
                         {"detection_rate", p.detection_rate}});
    }
    doc["budget_curve"] = std::move(curve);
    json detections = json::array();
    for (const DetectionRecord& r : result.detections)
        detections.push_back(replay_record(r));
    doc["detections"] = std::move(detections);
    doc["scenario_id"] = result.scenario_id;
    doc["trajectory_id"] = result.trajectory_id;
    doc["poses_scored"] = {{"wrist", result.wrist_poses},
                           {"chassis", result.chassis_poses}};
    doc["snapped_bases"] = result.snapped_bases;
    return document(provenance, doc);
}

// The comparison's document (docs/schemas/compare.schema.json): the provenance
// header, then the body compare printed before it had one, key for key.
std::string comparison_json(const Provenance& provenance,
                            const ComparisonResult& result) {
    static constexpr const char* kShareKeys[4] = {"25%", "50%", "75%", "100%"};
    json doc;
    doc["scene"] = result.scene;
    doc["seeds"] = result.seeds;
    doc["budget"] = result.budget;
    json runs = json::array();
    for (const ComparisonRun& run : result.runs) {
        json r;
        r["planner"] = run.planner;
        r["arm"] = to_string(run.arm);
        r["distance"] = to_string(run.distance);
        r["seed"] = run.seed;
        r["spent"] = rounded(run.spent, 6);
        r["found"] = run.found;
        r["deviations"] = run.deviations;
        json at = json::object();
        for (int k = 0; k < 4; ++k) at[kShareKeys[k]] = run.at_budget[k];
        r["at_budget"] = at;
        runs.push_back(std::move(r));
    }
    doc["runs"] = std::move(runs);
    json summary = json::array();
    for (const ComparisonSummary& s : result.summary) {
        json entry;
        entry["planner"] = s.planner;
        entry["arm"] = to_string(s.arm);
        entry["distance"] = to_string(s.distance);
        entry["final_mean"] = rounded(s.final_mean, 2);
        entry["final_sd"] = rounded(s.final_sd, 2);
        json curve = json::array();
        for (std::size_t g = 0; g < s.grid.size(); ++g) {
            curve.push_back(
                json::array({rounded(s.grid[g], 6), rounded(s.curve_mean[g], 6),
                             rounded(s.curve_sd[g], 6)}));
        }
        entry["curve"] = std::move(curve);
        if (s.tie_spread) {
            entry["tie_spread"] = {{"min", rounded(s.tie_spread->min, 2)},
                                   {"median", rounded(s.tie_spread->median, 2)},
                                   {"max", rounded(s.tie_spread->max, 2)}};
        }
        summary.push_back(std::move(entry));
    }
    doc["summary"] = std::move(summary);
    return document(provenance, doc);
}

}  // namespace deltaseek
