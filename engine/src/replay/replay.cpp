#include "deltaseek/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "deltaseek/error.h"
#include "deltaseek/occupancy_grid.h"
#include "io/enum_names.h"
#include "io/python_repr.h"

namespace deltaseek {
namespace {

// One evidence source of a change: a single target, named as the reference names it.
struct Source {
    int change = 0;
    EvidenceSource source = EvidenceSource::kActual;
};

// Every target of every change as its own evidence, so that one kernel call gives
// each source's counts; change_evidence lists the actual target before the nominal.
std::vector<ChangeEvidence> split_sources(const std::vector<ChangeEvidence>& evidence,
                                          const Scenario& scenario,
                                          std::vector<Source>& sources) {
    std::vector<ChangeEvidence> split;
    for (int c = 0; c < static_cast<int>(evidence.size()); ++c) {
        const bool missing = scenario.changes[c].type == ChangeType::kMissing;
        for (std::size_t t = 0; t < evidence[c].targets.size(); ++t) {
            split.push_back({evidence[c].change_id, {evidence[c].targets[t]}});
            sources.push_back({c, missing || t > 0 ? EvidenceSource::kNominal
                                                   : EvidenceSource::kActual});
        }
    }
    return split;
}

DetectionRecord record_of(const Change& change, const SceneBundle& bundle) {
    DetectionRecord record;
    record.id = change.id;
    record.type = change.type;
    record.element_id = change.target;
    // ground truth §1: element_class is the reference (nominal) element's ifc_class,
    // else the actual one's.
    if (const Element* nominal = bundle.nominal.find(change.target)) {
        record.element_class = nominal->ifc_class;
    } else if (const Element* actual = bundle.actual.find(change.target)) {
        record.element_class = actual->ifc_class;
    }
    record.observability_class =
        change.observability_class.empty() ? "unclassified" : change.observability_class;
    record.severity = change.severity;
    return record;
}

std::optional<double> detection_distance(const DetectionRecord& record,
                                         const std::vector<double>& distances) {
    if (!record.first_viewpoint) return std::nullopt;
    const int i = *record.first_viewpoint;
    if (i < 0 || i >= static_cast<int>(distances.size())) {
        throw std::invalid_argument("summarize: first viewpoint " + std::to_string(i) +
                                    " outside " + std::to_string(distances.size()) +
                                    " distances");
    }
    return python_round(distances[i], 6);
}

double rate(int count, int total) {
    return total > 0 ? python_round(static_cast<double>(count) / total, 6) : 0.0;
}

InputError viewpoint_error(const Trajectory& trajectory, int index,
                           const std::string& message) {
    const std::string what = "viewpoint " + std::to_string(index) + ": " + message;
    const int line = trajectory.viewpoints[index].line;
    const std::string file = trajectory.path.empty() ? "trajectory" : trajectory.path;
    return line > 0 ? InputError(file, line, what) : InputError(file, what);
}

constexpr double kSqrt2 = 1.41421356237309504880;

// The drivable distance of a leg whose two free cells span a rectangle of free cells,
// without a distance field: the octile path (min(|dr|, |dc|) diagonals, the rest edge
// steps) stays inside the rectangle, and no 8-connected path is shorter, so it is
// the grid's shortest path, and since sqrt(2) is irrational its step counts are the
// only shortest ones (docs/model.md §6). The value is written as DrivableDistance
// writes it: snap(a) + resolution * (edges + diagonals * sqrt(2)) + snap(b).
// nullopt when the cells are the same or the rectangle holds an occupied cell (the
// caller asks DrivableDistance). Checked against DrivableDistance in replay_test.
std::optional<double> free_rectangle_distance(const OccupancyGrid& grid,
                                              const GridLocation& from,
                                              const GridLocation& to) {
    if (from.cell == to.cell) return std::nullopt;
    const GridCell& a = from.free_cell;
    const GridCell& b = to.free_cell;
    const int dr = std::abs(a.row - b.row);
    const int dc = std::abs(a.col - b.col);
    // A long leg is cheaper through one field than through a large rectangle.
    if (static_cast<long long>(dr + 1) * (dc + 1) > 4096) return std::nullopt;
    for (int r = std::min(a.row, b.row); r <= std::max(a.row, b.row); ++r) {
        for (int c = std::min(a.col, b.col); c <= std::max(a.col, b.col); ++c) {
            if (grid.is_occupied({r, c})) return std::nullopt;
        }
    }
    const int diagonals = std::min(dr, dc);
    const int edges = std::max(dr, dc) - diagonals;
    const double key =
        static_cast<double>(edges) + static_cast<double>(diagonals) * kSqrt2;
    return from.snap + grid.resolution() * key + to.snap;
}

std::string short_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string xy_text(const Eigen::Vector3d& xyz) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f)", xyz.x(), xyz.y());
    return text;
}

}  // namespace

const char* to_string(EvidenceSource source) {
    return source == EvidenceSource::kActual ? "actual" : "nominal";
}

template <>
EvidenceSource from_string<EvidenceSource>(std::string_view text) {
    return enum_from_string("EvidenceSource", text,
                            {EvidenceSource::kActual, EvidenceSource::kNominal});
}

std::vector<DetectionRecord> detect_along(const SceneBundle& bundle,
                                          const ChangeScorer& scorer,
                                          const Trajectory& trajectory,
                                          const ReplayOptions& options) {
    const std::vector<Change>& changes = bundle.scenario.changes;
    std::vector<DetectionRecord> records;
    for (const Change& change : changes) records.push_back(record_of(change, bundle));

    std::vector<Source> sources;
    const std::vector<ChangeEvidence> split =
        split_sources(scorer.evidence(), bundle.scenario, sources);
    const CameraModel camera = camera_model(options.camera);

    // One batch per sensor; column_of[v][k] is camera k of viewpoint v's column.
    const int viewpoints = static_cast<int>(trajectory.viewpoints.size());
    std::vector<std::vector<int>> column_of(viewpoints);
    std::array<std::vector<Eigen::Isometry3d>, 2> batch;
    for (int v = 0; v < viewpoints; ++v) {
        for (const TrajectoryCamera& c : trajectory.viewpoints[v].cameras) {
            const int s = c.sensor == Sensor::kWrist ? 0 : 1;
            column_of[v].push_back(static_cast<int>(batch[s].size()));
            batch[s].push_back(c.world_from_camera);
        }
    }
    std::array<EvidenceCounts, 2> counts;
    for (int s = 0; s < 2; ++s) {
        const Sensor sensor = s == 0 ? Sensor::kWrist : Sensor::kChassis;
        if (!uses(options.sensors, sensor) || batch[s].empty()) continue;
        counts[s] = score_evidence(split, scorer.engine(), batch[s], camera);
    }

    int undetected = static_cast<int>(records.size());
    for (int v = 0; v < viewpoints && undetected > 0; ++v) {
        const std::vector<TrajectoryCamera>& cameras = trajectory.viewpoints[v].cameras;
        for (std::size_t k = 0; k < cameras.size(); ++k) {
            if (!uses(options.sensors, cameras[k].sensor)) continue;
            const int s = cameras[k].sensor == Sensor::kWrist ? 0 : 1;
            const int p = column_of[v][k];
            std::size_t row = 0;
            for (int c = 0; c < static_cast<int>(records.size()); ++c) {
                const std::size_t first = row;
                while (row < sources.size() && sources[row].change == c) ++row;
                DetectionRecord& record = records[c];
                if (record.detected || first == row) continue;
                // The largest V over the sources; the first (actual) keeps a tie.
                std::size_t best = first;
                for (std::size_t r = first + 1; r < row; ++r) {
                    const long long lhs =
                        static_cast<long long>(counts[s].visible(r, p)) *
                        counts[s].total(best, p);
                    const long long rhs =
                        static_cast<long long>(counts[s].visible(best, p)) *
                        counts[s].total(r, p);
                    if (lhs > rhs) best = r;
                }
                const int visible = counts[s].visible(best, p);
                const int total = counts[s].total(best, p);
                const double value = counts[s].visibility(best, p);
                if (value > record.best_visible_fraction) {
                    record.best_visible_fraction = python_round(value, 6);
                }
                if (is_admissible_count(visible, total)) {
                    record.detected = true;
                    record.first_viewpoint = v;
                    record.evidence = sources[best].source;
                    record.sensor = cameras[k].sensor;
                    --undetected;
                }
            }
        }
    }
    return records;
}

std::vector<double> cumulative_distance(std::span<const Eigen::Vector3d> bases) {
    std::vector<double> d;
    d.reserve(bases.size());
    for (std::size_t i = 0; i < bases.size(); ++i) {
        d.push_back(i == 0 ? 0.0
                           : d.back() +
                                 (bases[i].head<2>() - bases[i - 1].head<2>()).norm());
    }
    return d;
}

std::vector<double> cumulative_distance(const Trajectory& trajectory,
                                        const DrivableDistance& grid, int* snapped,
                                        int threads) {
    std::vector<GridLocation> located;
    int snaps = 0;
    for (int i = 0; i < static_cast<int>(trajectory.viewpoints.size()); ++i) {
        const Eigen::Vector3d& base = trajectory.viewpoints[i].base_xyz;
        const std::optional<GridLocation> at = grid.locate(base.head<2>());
        if (!at) {
            throw viewpoint_error(
                trajectory, i,
                "base " + xy_text(base) + " is inside an obstacle (inflated by " +
                    short_number(grid.grid().inflation()) +
                    " m) or off the grid, with no free cell within " +
                    short_number(grid.options().snap_radius) +
                    " m (--distance grid; --distance euclidean measures straight "
                    "lines)");
        }
        snaps += at->snapped() ? 1 : 0;
        located.push_back(*at);
    }
    // Each leg on its own (a distance field per source cell, computed in parallel);
    // the sum runs in order afterwards, so d does not depend on the thread count.
    const int legs = static_cast<int>(located.size()) - 1;
    std::vector<double> leg(std::max(legs, 0), 0.0);
    std::vector<std::uint8_t> unreachable(leg.size(), 0);
#pragma omp parallel for schedule(dynamic, 16) num_threads(std::max(threads, 1))
    for (int i = 0; i < legs; ++i) {
        std::optional<double> length =
            free_rectangle_distance(grid.grid(), located[i], located[i + 1]);
        if (!length) length = grid.distance(located[i], located[i + 1]);
        if (length) {
            leg[i] = *length;
        } else {
            unreachable[i] = 1;
        }
    }
    std::vector<double> d;
    d.reserve(located.size());
    if (!located.empty()) d.push_back(0.0);
    for (int i = 0; i < legs; ++i) {
        if (unreachable[i] != 0) {
            throw viewpoint_error(
                trajectory, i + 1,
                "no drivable path from viewpoint " + std::to_string(i) + " at " +
                    xy_text(trajectory.viewpoints[i].base_xyz) + " to its base " +
                    xy_text(trajectory.viewpoints[i + 1].base_xyz) +
                    " (--distance grid)");
        }
        d.push_back(d.back() + leg[i]);
    }
    if (snapped != nullptr) *snapped = snaps;
    return d;
}

ReplaySummary summarize(const std::vector<DetectionRecord>& records,
                        const std::vector<double>& distances,
                        std::span<const double> budgets) {
    ReplaySummary summary;
    summary.deviation_count = static_cast<int>(records.size());
    std::vector<std::optional<double>> at;
    for (const DetectionRecord& r : records) {
        at.push_back(detection_distance(r, distances));
        summary.detected_count += r.detected ? 1 : 0;
    }
    summary.detection_rate = rate(summary.detected_count, summary.deviation_count);
    summary.viewpoint_count = static_cast<int>(distances.size());
    const double total = distances.empty() ? 0.0 : distances.back();
    summary.total_traversal_distance = python_round(total, 6);
    for (const double b : budgets) {
        BudgetPoint point;
        point.key = std::to_string(static_cast<int>(b * 100)) + "%";
        point.budget = b;
        point.distance = total * b;
        for (std::size_t r = 0; r < records.size(); ++r) {
            if (records[r].detected && at[r] && *at[r] <= point.distance + 1e-9) {
                ++point.detections;
            }
        }
        point.detection_rate = rate(point.detections, summary.deviation_count);
        summary.at_budget.push_back(point);
    }
    for (int i = 0; i < summary.viewpoint_count; ++i) {
        CurvePoint point;
        point.viewpoint_index = i;
        point.distance = distances[i];
        for (const DetectionRecord& r : records) {
            if (r.first_viewpoint && *r.first_viewpoint <= i) ++point.detections;
        }
        point.detection_rate = rate(point.detections, summary.deviation_count);
        summary.budget_curve.push_back(point);
    }
    return summary;
}

ReplayResult evaluate_trajectory(const SceneBundle& bundle, const Trajectory& trajectory,
                                 const ReplayOptions& options) {
    ReplayResult result;
    result.scenario_id = bundle.scenario.id;
    result.trajectory_id = trajectory.id;
    if (options.distance == TravelModel::kGrid) {
        OccupancyGridOptions grid_options;
        grid_options.inflation = options.inflation;
        const DrivableDistance grid(OccupancyGrid(bundle.nominal, grid_options));
        result.distances = cumulative_distance(trajectory, grid, &result.snapped_bases,
                                               options.visibility.threads);
    } else {
        std::vector<Eigen::Vector3d> bases;
        for (const TrajectoryViewpoint& v : trajectory.viewpoints)
            bases.push_back(v.base_xyz);
        result.distances = cumulative_distance(bases);
    }
    const ChangeScorer scorer(bundle, options.visibility);
    result.detections = detect_along(bundle, scorer, trajectory, options);
    for (DetectionRecord& r : result.detections) {
        r.distance_at_detection = detection_distance(r, result.distances);
    }
    result.summary = summarize(result.detections, result.distances, options.budgets);
    for (const TrajectoryViewpoint& v : trajectory.viewpoints) {
        for (const TrajectoryCamera& c : v.cameras) {
            if (!uses(options.sensors, c.sensor)) continue;
            (c.sensor == Sensor::kWrist ? result.wrist_poses : result.chassis_poses) += 1;
        }
    }
    return result;
}

}  // namespace deltaseek
