#include <algorithm>

#include "deltaseek/error.h"

#include "deltaseek/drivable_distance.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/planner.h"
#include "deltaseek/planner_visibility.h"
#include "deltaseek/study.h"
#include "io/enum_names.h"
#include "io/median.h"
#include "study/continuous_sensing.h"

namespace deltaseek {
namespace {

void say(const StudyOptions& options, const std::string& line) {
    if (options.progress) options.progress(line);
}

// Replays the route's stations against the actual scene (docs/model.md §7):
// a change is first observed at the first station whose evidence V >= 0.05, the
// wrist camera tried before the chassis camera.
ConfigurationResult score_route(Configuration configuration, RouteResult route,
                                const SceneBundle& bundle, const StudyResult& study) {
    ConfigurationResult result;
    result.configuration = configuration;
    result.route = std::move(route);
    const std::vector<Change>& changes = bundle.scenario.changes;
    for (int c = 0; c < static_cast<int>(changes.size()); ++c) {
        ChangeOutcome outcome;
        outcome.change_id = changes[c].id;
        outcome.observability_class = changes[c].observability_class;
        outcome.type = changes[c].type;
        for (int s = 0; s < static_cast<int>(result.route.stations.size()); ++s) {
            const RouteStation& station = result.route.stations[s];
            for (const Sensor sensor : {Sensor::kWrist, Sensor::kChassis}) {
                if (!uses(configuration, sensor)) continue;
                const int column = study.poses.column(sensor, station.viewpoint);
                if (column < 0) continue;
                const EvidenceCounts& counts = sensor == Sensor::kChassis
                                                   ? study.chassis_capability.counts
                                                   : study.wrist_capability.counts;
                outcome.best_visibility =
                    std::max(outcome.best_visibility, counts.visibility(c, column));
                if (!outcome.detected && counts.admissible(c, column)) {
                    outcome.detected = true;
                    outcome.distance = station.cumulative;
                    outcome.station = s;
                    outcome.resolved_by = sensor;
                }
            }
        }
        if (!outcome.detected) {
            int admissible = 0;
            if (uses(configuration, Sensor::kChassis)) {
                admissible += study.chassis_capability.admissible_counts[c];
            }
            if (uses(configuration, Sensor::kWrist)) {
                admissible += study.wrist_capability.admissible_counts[c];
            }
            outcome.miss =
                admissible == 0 ? MissReason::kCapability : MissReason::kRouting;
        }
        result.detected += outcome.detected ? 1 : 0;
        result.outcomes.push_back(std::move(outcome));
    }
    return result;
}

}  // namespace

const char* to_string(Sensing sensing) {
    return sensing == Sensing::kContinuous ? "continuous" : "stations";
}

const char* to_string(MissReason reason) {
    return reason == MissReason::kCapability ? "capability" : "routing";
}

template <>
MissReason from_string<MissReason>(std::string_view text) {
    return enum_from_string("MissReason", text,
                            {MissReason::kCapability, MissReason::kRouting});
}

StudyResult run_study(const SceneBundle& bundle, const Robot& robot,
                      const StudyOptions& options) {
    StudyResult study;
    study.scene_name = bundle.name;
    // Viewpoints in the reference order, base pose (position, yaw) then posture, and
    // every sensor pose: built once, read by every stage below.
    study.poses =
        build_pose_set(generate_candidates(bundle.nominal, options.candidates), robot);
    const CandidateSet& candidates = study.poses.candidates;
    say(options, "candidates: " + std::to_string(candidates.positions.size()) +
                     " positions, " + std::to_string(candidates.base_pose_count()) +
                     " base poses");
    if (candidates.positions.empty()) {
        throw InputError(bundle.nominal.path, "no free candidate position in the room");
    }
    study.start = candidates.start();
    study.budget = options.route.budget;
    study.planner = options.planner;
    study.sensing = options.sensing;
    study.continuous = options.continuous;

    say(options, "capability sweep: " + std::to_string(study.poses.chassis.size()) +
                     " chassis and " + std::to_string(study.poses.wrist.size()) +
                     " wrist poses");
    const VisibilityEngine actual(bundle.actual, options.visibility);
    const auto counted = [&options](const std::string& stage) {
        return options.work_progress
                   ? [&options, stage](
                         std::int64_t done,
                         std::int64_t
                             total) { options.work_progress(stage, done, total); }
                   : std::function<void(std::int64_t, std::int64_t)>{};
    };
    study.chassis_capability =
        sweep_capability(bundle, study.poses.chassis, Sensor::kChassis, actual,
                         options.camera, counted("capability sweep, chassis poses"));
    study.wrist_capability =
        sweep_capability(bundle, study.poses.wrist, Sensor::kWrist, actual,
                         options.camera, counted("capability sweep, wrist poses"));

    const std::vector<ChangeEvidence> evidence = options.sensing == Sensing::kContinuous
                                                     ? change_evidence(bundle, actual)
                                                     : std::vector<ChangeEvidence>{};

    say(options, "occupancy grid and drivable distances");
    OccupancyGridOptions grid_options;
    grid_options.inflation = options.candidates.inflation;
    const DrivableDistance distance(OccupancyGrid(bundle.nominal, grid_options));
    study.paths = path_statistics(candidates.positions, distance,
                                  {.threads = options.visibility.threads,
                                   .progress = counted("drivable-distance fields")});
    study.envelope =
        vertical_envelope(robot, options.camera, &bundle.nominal, &bundle.scenario);

    say(options, "planner visibility over the nominal model: " +
                     std::to_string(study.poses.viewpoints.size()) + " viewpoints");
    const PlannerVisibility model = planner_visibility(
        bundle.nominal, study.poses, options.camera, options.visibility);
    const std::vector<Eigen::Vector2d> viewpoint_xy = study.poses.viewpoint_xy();
    ViewpointSites sites = viewpoint_sites(viewpoint_xy);
    const TravelCosts costs = TravelCosts::grid(std::move(sites.sites), distance);
    const std::unique_ptr<Planner> planner = make_planner(options.planner, options.route);
    for (const Configuration configuration : options.configurations) {
        const Eigen::MatrixXd v = model.of(configuration);
        PlanningProblem problem;
        problem.visibility = &v;
        problem.viewpoint_site = sites.viewpoint_site;
        problem.costs = &costs;
        problem.start = study.start;
        problem.budget = options.route.budget;
        RouteResult route = planner->solve(problem).route;
        say(options, std::string("route ") + to_string(configuration) + ": " +
                         std::to_string(route.stations.size()) + " stations, " +
                         std::to_string(route.budget_used) + " m");
        std::vector<DrivenPath> legs =
            driven_legs(route, viewpoint_xy, study.start, distance);
        study.configurations.push_back(
            score_route(configuration, std::move(route), bundle, study));
        study.configurations.back().legs = std::move(legs);
        if (options.sensing == Sensing::kContinuous) {
            say(options, std::string("continuous sensing along the ") +
                             to_string(configuration) + " route");
            sense_continuously(study.configurations.back(), study, bundle, robot,
                               evidence, actual, options);
        }
    }

    const ConfigurationResult* chassis = nullptr;
    const ConfigurationResult* wrist_route = nullptr;
    for (const ConfigurationResult& r : study.configurations) {
        if (r.configuration == Configuration::kChassis) chassis = &r;
        if (r.configuration == Configuration::kWrist) wrist_route = &r;
    }
    if (chassis != nullptr && wrist_route != nullptr) {
        std::vector<double> chassis_distances, wrist_distances;
        for (std::size_t c = 0; c < chassis->outcomes.size(); ++c) {
            if (chassis->outcomes[c].detected && wrist_route->outcomes[c].detected) {
                chassis_distances.push_back(*chassis->outcomes[c].distance);
                wrist_distances.push_back(*wrist_route->outcomes[c].distance);
            }
        }
        study.median_chassis = median(chassis_distances);
        study.median_wrist = median(wrist_distances);
    }
    return study;
}

}  // namespace deltaseek
