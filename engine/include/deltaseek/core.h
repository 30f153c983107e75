#pragma once

// The scoring backend in one header: load a scene and a robot, build the engine once,
// then ask it anything a view planner needs. It includes no report, figure or file
// writer code (those are deltaseek/study_api.h). Units: metres and radians, world
// frame. Camera poses are world_from_camera in the ROS `*_link` body frame (+x optical
// axis, +y left, +z up, docs/model.md §3) unless a call is told CameraFrame::kOptical
// (+z optical axis, +x right, +y down: OpenCV, Open3D; docs/frames.md).
//
// Every const member is thread-safe: call one Engine from many threads at once.
// Bad arguments throw ArgumentError naming the argument and the index
// ("poses[17]: non-finite translation"; an index argument out of range: "pose: 99999
// is out of range [0, 240)"); bad files throw InputError
// ("FILE:LINE: message"). Expected outcomes of a query (an unreachable goal, a
// planner that finds nothing affordable) are values, not exceptions.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/change_scoring.h"
#include "deltaseek/configuration.h"
#include "deltaseek/drivable_distance.h"
#include "deltaseek/envelope.h"
#include "deltaseek/error.h"
#include "deltaseek/greedy_route.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/planner.h"
#include "deltaseek/pose_array.h"
#include "deltaseek/pose_set.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/version.h"

namespace deltaseek {

// How an Engine is built. Defaults give the paper's model (docs/model.md).
struct EngineOptions {
    int threads = 1;                   // kernel threads per scoring call (>= 1)
    std::string camera = "paper";      // a camera preset of the robot
    double spacing = 1.0;              // candidate grid step, metres
    int yaws = 4;                      // candidate headings per position
    OccupancyGridOptions grid;         // drivable-distance grid (inflation: robot's)
    DrivableDistanceOptions distance;  // snap radius, field cache
};

// One distance field: the drivable distance from a source to every grid cell,
// metres from the cell driving starts in (add `snap` for the query point), row-major
// (rows x cols), +infinity at occupied and unreachable cells.
struct DistanceField {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // centre of cell (0, 0)
    double resolution = 0.0;                           // cell pitch, metres
    int rows = 0;
    int cols = 0;
    Eigen::Vector2d source = Eigen::Vector2d::Zero();  // the query point
    double snap = 0.0;  // metres from the query point to the cell driving starts in
    // rows * cols, shared with the engine's field cache (no copy).
    std::shared_ptr<const std::vector<double>> metres;
};

// A planned route and what it cost, over the engine's candidate viewpoints.
struct PlannedRoute {
    std::string planner;  // "deviation-seeking", "coverage", "frontier", "goal-directed"
    Configuration configuration = Configuration::kChassis;
    TravelModel distance = TravelModel::kGrid;
    // kPlanned, or why there is no station (start unreachable, nothing affordable,
    // nothing to gain): an expected outcome, not an error.
    PlanStatus status = PlanStatus::kPlanned;
    RouteResult route;                   // stations (viewpoint indices), budget used
    std::map<std::string, double> info;  // planner-specific figures (planner.h)
    std::vector<DrivenPath> legs;  // legs[i] ends at station i; empty for kEuclidean
    std::vector<Eigen::Vector2d> station_xy;
};

struct PlanOptions {
    std::string planner = "deviation-seeking";  // the paper's greedy planner; planners()
    Configuration configuration = Configuration::kChassis;
    TravelModel distance = TravelModel::kGrid;  // drivable, or straight-line travel
    std::optional<Eigen::Vector2d> start;       // default: the scene's start
    std::optional<double> budget;               // metres; default: the scene's budget
    // Deviation-seeking: prior, gain floor, step floor, ramp (not route.budget: above).
    RouteOptions route;
    // Any planner's parameters by name (Planner::set_parameter), applied last.
    std::map<std::string, double> parameters;
};

// A scene with its changes and a robot, ready to score. Build once, query often.
class Engine {
  public:
    // A scene folder (DIR/scene.yaml) and its robot; `robot` overrides the folder's.
    static Engine from_scene_folder(const std::string& dir, const std::string& robot = "",
                                    EngineOptions options = {});
    // A manifest and a scenario ("" for none); `robot` "" is the shipped robot.
    static Engine from_files(const std::string& manifest, const std::string& scenario,
                             const std::string& robot = "", EngineOptions options = {});
    // Scenes and robots already in memory.
    Engine(SceneBundle bundle, Robot robot, EngineOptions options = {});

    ~Engine();
    Engine(Engine&&) noexcept;
    Engine& operator=(Engine&&) noexcept;

    const SceneBundle& bundle() const;
    const Robot& robot() const;
    const EngineOptions& options() const;
    const CameraIntrinsics& camera() const;  // the preset EngineOptions::camera names
    // Change ids in scenario order: the rows of score_changes().
    std::vector<std::string> change_ids() const;
    // Element ids of the actual scene (what score_elements() accepts), scene order.
    std::vector<std::string> element_ids() const;

    // Exact evidence of every change (rows, scenario order) from every pose (columns):
    // visible samples and samples in all; V = visible / total, admissible when
    // 20 * visible >= total (docs/model.md §5). The poses are in poses.frame, or in
    // `frame` for isometries (converted to the link frame, exactly).
    EvidenceCounts score_changes(const PoseArray& poses) const;
    EvidenceCounts score_changes(std::span<const Eigen::Isometry3d> poses,
                                 CameraFrame frame = CameraFrame::kLink) const;

    // The same for elements of the actual scene by id, each as its own target with
    // itself left out of the occluders (a box never hides itself). ArgumentError
    // "elements[2]: no element 'wall_9' in the actual scene".
    EvidenceCounts score_elements(std::span<const std::string> elements,
                                  const PoseArray& poses) const;
    EvidenceCounts score_elements(std::span<const std::string> elements,
                                  std::span<const Eigen::Isometry3d> poses,
                                  CameraFrame frame = CameraFrame::kLink) const;

    // The candidate sensor poses of the scene (grid, room, start and yaws of the
    // options): base poses, viewpoints, chassis and wrist camera poses (link frame;
    // PoseSet::cameras(sensor, CameraFrame::kOptical) for the optical frame). Built once.
    const PoseSet& candidate_poses() const;
    // The vertical envelope of both cameras over this scene (docs/model.md §8).
    const EnvelopeReport& envelope() const;

    // Drivable distance around the nominal scene's obstacles (docs/model.md §6):
    // nullopt when no path exists or a point is farther than the snap radius from
    // every free cell.
    std::optional<double> distance(const Eigen::Vector2d& from,
                                   const Eigen::Vector2d& to) const;
    std::vector<std::optional<double>> distances(
        const Eigen::Vector2d& from, std::span<const Eigen::Vector2d> to) const;
    // The whole field from `from`; nullopt when `from` is off every free cell.
    std::optional<DistanceField> distance_field(const Eigen::Vector2d& from) const;
    std::optional<DrivenPath> driven_path(const Eigen::Vector2d& from,
                                          const Eigen::Vector2d& to) const;
    const OccupancyGrid& grid() const;

    // Plans a route over candidate_poses() with the named planner, with the nominal
    // scene's elements as the planner's model (docs/model.md §7). The travel costs
    // between candidate positions are kept, so repeated plans share them. ArgumentError
    // for an unknown planner ("planner: unknown 'foo' (known: deviation-seeking,
    // coverage, frontier, goal-directed)") or parameter.
    PlannedRoute plan_route(const PlanOptions& options = {}) const;
    // The same over any viewpoints and any planner model: visibility(e, i) is the V
    // the planner assumes of target e from viewpoint i, viewpoint_xy[i] where it is
    // (options.configuration is not read). ArgumentError when the sizes disagree or a
    // value is not finite.
    PlannedRoute plan_route(const Eigen::MatrixXd& visibility,
                            std::span<const Eigen::Vector2d> viewpoint_xy,
                            const PlanOptions& options = {}) const;
    // V of every nominal element (rows, scene order) from every candidate viewpoint
    // (columns) for a configuration: what plan_route() assumes. Built once per
    // configuration. ArgumentError for a value that is not a Configuration (as for
    // PlanOptions::configuration and travel_costs()'s model).
    const Eigen::MatrixXd& planner_visibility(Configuration configuration) const;
    // The planners plan_route() knows, by name (planner_names()).
    static std::vector<std::string> planners();
    // The travel costs between the candidate positions (sites in first-appearance
    // order of the viewpoints), as plan_route() uses them.
    const TravelCosts& travel_costs(TravelModel model) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace deltaseek
