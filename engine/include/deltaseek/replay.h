#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/change_scoring.h"
#include "deltaseek/configuration.h"
#include "deltaseek/drivable_distance.h"
#include "deltaseek/from_string.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/trajectory.h"
#include "deltaseek/travel_costs.h"
#include "deltaseek/visibility.h"

namespace deltaseek {

// The reference's budgets (reference-pipeline §10), as shares of the total distance.
inline constexpr std::array<double, 4> kReplayBudgets{0.25, 0.5, 0.75, 1.0};

struct ReplayOptions {
    Configuration sensors = Configuration::kBoth;  // which cameras are active
    // How the legs between consecutive bases are measured (docs/replay.md): drivable
    // distance over the nominal scene (docs/model.md §6), or the straight line in xy
    // (the reference's `evaluate_run` CLI).
    TravelModel distance = TravelModel::kGrid;
    CameraIntrinsics camera;  // both cameras; far is the axial cutoff
    // Obstacle inflation of the grid (the robot's circumscribed_radius).
    double inflation = kDefaultInflation;
    std::vector<double> budgets{kReplayBudgets.begin(), kReplayBudgets.end()};
    VisibilityOptions visibility;
};

// Which target of a change gave the detecting evidence: the actual scene's target
// (kActual, "actual") or the vacated nominal one (kNominal, "nominal").
enum class EvidenceSource { kActual, kNominal };
const char* to_string(EvidenceSource source);
template <>
EvidenceSource from_string<EvidenceSource>(std::string_view text);

// One change as the trajectory saw it (reference-pipeline §8 `detect_along` record).
struct DetectionRecord {
    std::string id;
    ChangeType type = ChangeType::kUnexpected;
    std::string element_id;     // the target; for unexpected the new element's id
    std::string element_class;  // the nominal element's ifc_class, else the actual's
    std::string observability_class;  // "unclassified" when the scenario gives none
    double severity = 0.0;
    bool detected = false;
    std::optional<int> first_viewpoint;  // index of the detecting viewpoint
    // max over the viewpoints up to and including the detecting one of V, each
    // rounded to 6 decimals (python round) when it raised the maximum.
    double best_visible_fraction = 0.0;
    std::optional<EvidenceSource> evidence;  // nullopt when undetected
    std::optional<Sensor> sensor;            // the first camera over the threshold
    // round(d[first_viewpoint], 6); set by evaluate_trajectory (and by summarize's
    // caller), nullopt when undetected.
    std::optional<double> distance_at_detection;
};

struct BudgetPoint {
    std::string key;  // "{int(100 * budget)}%": "25%"
    double budget = 0.0;
    double distance = 0.0;  // total * budget
    int detections = 0;     // distance_at_detection <= distance + 1e-9
    double detection_rate = 0.0;
};

struct CurvePoint {
    int viewpoint_index = 0;
    double distance = 0.0;  // d[i]
    int detections = 0;     // first_viewpoint <= i
    double detection_rate = 0.0;
};

struct ReplaySummary {
    int deviation_count = 0;
    int detected_count = 0;
    double detection_rate = 0.0;  // round(detected / deviations, 6); 0 with none
    int viewpoint_count = 0;
    double total_traversal_distance = 0.0;  // round(d.back(), 6)
    std::vector<BudgetPoint> at_budget;     // detection_rate_at_budget, budget order
    std::vector<CurvePoint> budget_curve;   // one per viewpoint
};

struct ReplayResult {
    std::string scenario_id;
    std::string trajectory_id;
    ReplaySummary summary;
    std::vector<DetectionRecord> detections;  // scenario order
    std::vector<double> distances;            // d[i], metres, unrounded
    int wrist_poses = 0;                      // camera poses scored, per sensor
    int chassis_poses = 0;
    int snapped_bases = 0;  // grid: bases inside an obstacle, snapped (model.md §6)
};

// reference-pipeline §8 over a trajectory's cameras: viewpoints in order, within one
// its active cameras in order, within a camera the changes in scenario order,
// skipping those already detected. A change is detected at the first camera whose
// evidence (the larger of the actual and the vacated nominal target, actual first on
// a tie) reaches V >= 0.05, decided on exact counts (is_admissible_count). Every
// active camera of one sensor is scored in one batch. distance_at_detection stays
// unset.
std::vector<DetectionRecord> detect_along(const SceneBundle& bundle,
                                          const ChangeScorer& scorer,
                                          const Trajectory& trajectory,
                                          const ReplayOptions& options);

// d[0] = 0, d[i] = d[i-1] + |xy_i - xy_{i-1}| (z ignored): reference-pipeline §10.
std::vector<double> cumulative_distance(std::span<const Eigen::Vector3d> bases);

// As above with each leg the drivable distance (snap rule of docs/model.md §6).
// Throws InputError at the trajectory's viewpoint (FILE:LINE: viewpoint i: ...) when
// a base cannot be located or a leg has no drivable path (the reference would give
// infinity). `snapped` (optional) receives the number of bases inside an obstacle.
// The legs are measured on `threads` threads; the result does not depend on it.
std::vector<double> cumulative_distance(const Trajectory& trajectory,
                                        const DrivableDistance& grid,
                                        int* snapped = nullptr, int threads = 1);

// reference-pipeline §10 `summarize`: counts over the records' first viewpoints and
// detection distances round(d[first], 6). Throws std::invalid_argument when a
// record's first viewpoint is outside `distances`.
ReplaySummary summarize(const std::vector<DetectionRecord>& records,
                        const std::vector<double>& distances,
                        std::span<const double> budgets = kReplayBudgets);

// reference-pipeline §10 `evaluate`: detect_along, cumulative_distance (grid over the
// nominal scene's OccupancyGrid inflated by options.inflation, or Euclidean),
// summarize. Deterministic at any thread count.
ReplayResult evaluate_trajectory(const SceneBundle& bundle, const Trajectory& trajectory,
                                 const ReplayOptions& options);

}  // namespace deltaseek
