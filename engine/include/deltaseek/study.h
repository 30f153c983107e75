#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/capability.h"
#include "deltaseek/configuration.h"
#include "deltaseek/envelope.h"
#include "deltaseek/from_string.h"
#include "deltaseek/greedy_route.h"
#include "deltaseek/path_statistics.h"
#include "deltaseek/pose_set.h"
#include "deltaseek/robot.h"
#include "deltaseek/route_paths.h"
#include "deltaseek/scene_bundle.h"

namespace deltaseek {

// Where a route senses: at its stations only (the paper's model), or also along the
// driven path between them and while turning in place at each station
// (docs/model.md §9, continuous sensing).
enum class Sensing { kStations, kContinuous };
const char* to_string(Sensing sensing);

struct ContinuousSensingOptions {
    double sample_step = 0.06;  // metres of driven path between samples, (0, 1]
    double turn_step = 5.0 * 3.14159265358979323846 / 180.0;  // radians, (0, pi]
};

struct StudyOptions {
    Sensing sensing = Sensing::kStations;
    ContinuousSensingOptions continuous;  // read when sensing is kContinuous
    CandidateOptions candidates;          // grid, yaws, room, start hint, inflation
    RouteOptions route;                   // budget etc.
    // The route planner (planner.h, planner_names()); route's parameters other than
    // the budget apply to deviation-seeking only.
    std::string planner = "deviation-seeking";
    std::vector<Configuration> configurations{
        Configuration::kChassis, Configuration::kWrist, Configuration::kBoth};
    VisibilityOptions visibility;
    CameraIntrinsics camera;  // both cameras
    // Progress lines ("sweep chassis: 240 poses") for long runs; null for none.
    std::function<void(const std::string&)> progress;
    // Counted progress inside the long stages (the capability sweeps, the distance
    // fields): the stage's name, work done and in all. Called on the calling thread;
    // null for none. Neither changes any result.
    std::function<void(const std::string& stage, std::int64_t done, std::int64_t total)>
        work_progress;
};

// Why an undetected change was missed: no admissible pose of the configuration exists
// (kCapability, "capability"), or poses exist but the route did not reach one
// (kRouting, "routing").
enum class MissReason { kCapability, kRouting };
const char* to_string(MissReason reason);
template <>
MissReason from_string<MissReason>(std::string_view text);

// One change as one configuration's route saw it.
struct ChangeOutcome {
    std::string change_id;
    std::string observability_class;
    ChangeType type = ChangeType::kUnexpected;
    bool detected = false;
    std::optional<double> distance;     // drivable metres from the first station
    std::optional<int> station;         // index into the route's stations
    std::optional<Sensor> resolved_by;  // first camera over the threshold
    double best_visibility = 0.0;       // best V along the whole route
    std::optional<MissReason> miss;     // why it was missed; nullopt when detected
};

struct ConfigurationResult {
    Configuration configuration = Configuration::kChassis;
    RouteResult route;
    // The driven path of each station's leg (driven_legs, route_paths.h): legs[i]
    // ends at station i, legs[i].length == route.stations[i].step.
    std::vector<DrivenPath> legs;
    std::vector<ChangeOutcome> outcomes;  // scenario order
    int detected = 0;
    // Sensing along the route (Sensing::kContinuous; empty otherwise): every change as
    // the samples saw it, scenario order. `station` is the last station reached at the
    // observing sample, `distance` the driven metres from the first station there.
    std::vector<ChangeOutcome> continuous_outcomes;
    int continuous_detected = 0;
    int continuous_samples = 0;  // base poses sensed, stations and turns included
};

struct StudyResult {
    std::string scene_name;
    PoseSet poses;  // candidates, viewpoints (base pose x posture), sensor poses
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    double budget = 0.0;  // route budget, metres
    std::string planner;  // StudyOptions::planner, as run
    Sensing sensing = Sensing::kStations;
    ContinuousSensingOptions continuous;  // as run, when sensing is kContinuous
    std::vector<ConfigurationResult> configurations;
    Capability chassis_capability;  // exhaustive, distinct poses
    Capability wrist_capability;
    // Median drivable distance to first observation over the changes that both the
    // chassis and the wrist routes observe; nullopt when there are none.
    std::optional<double> median_chassis;
    std::optional<double> median_wrist;
    PathStatistics paths;
    EnvelopeReport envelope;
};

// Runs the whole study: candidate poses, exhaustive capability of both cameras,
// path statistics, and for each configuration the greedy route over the nominal
// model, scored against the actual scene. Deterministic at any thread count.
StudyResult run_study(const SceneBundle& bundle, const Robot& robot,
                      const StudyOptions& options);

}  // namespace deltaseek
