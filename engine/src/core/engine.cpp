#include <cmath>
#include <map>
#include <mutex>

#include "deltaseek/core.h"
#include "deltaseek/planner_visibility.h"
#include "deltaseek/route_paths.h"

namespace deltaseek {
namespace {

CandidateOptions candidate_options(const SceneBundle& bundle, const Robot& robot,
                                   const EngineOptions& options) {
    CandidateOptions candidates;
    candidates.spacing = options.spacing;
    candidates.yaws = options.yaws;
    candidates.inflation = robot.circumscribed_radius;
    candidates.room = bundle.defaults.room;
    if (bundle.defaults.start) candidates.start_hint = *bundle.defaults.start;
    return candidates;
}

void check_options(const EngineOptions& options) {
    if (options.threads < 1) throw ArgumentError("threads", "must be >= 1");
    if (!(options.spacing > 0.0) || !std::isfinite(options.spacing)) {
        throw ArgumentError("spacing", "must be a finite number > 0");
    }
    if (options.yaws < 1) throw ArgumentError("yaws", "must be >= 1");
}

OccupancyGrid occupancy(const SceneBundle& bundle, const Robot& robot,
                        OccupancyGridOptions options) {
    options.inflation = robot.circumscribed_radius;
    return OccupancyGrid(bundle.nominal, options);
}

void check_configuration(Configuration configuration) {
    const int value = static_cast<int>(configuration);
    if (value < 0 || value > static_cast<int>(Configuration::kBoth)) {
        throw ArgumentError("configuration", std::to_string(value) +
                                                 " is not a Configuration (0 chassis, "
                                                 "1 wrist, 2 both)");
    }
}

void check_point(const Eigen::Vector2d& xy, const std::string& argument,
                 std::int64_t index = -1) {
    if (!xy.allFinite()) throw ArgumentError(argument, index, "non-finite coordinates");
}

}  // namespace

struct Engine::Impl {
    Impl(SceneBundle bundle_in, Robot robot_in, EngineOptions options_in)
        : bundle(std::move(bundle_in)),
          robot(std::move(robot_in)),
          options((check_options(options_in), std::move(options_in))),
          camera(camera_preset(robot, options.camera)),
          scorer(bundle, VisibilityOptions{.threads = options.threads}),
          poses(build_pose_set(
              generate_candidates(bundle.nominal,
                                  candidate_options(bundle, robot, options)),
              robot)),
          distance(occupancy(bundle, robot, options.grid), options.distance),
          viewpoint_xy(poses.viewpoint_xy()),
          sites(viewpoint_sites(viewpoint_xy)),
          grid_costs(TravelCosts::grid(sites.sites, distance)),
          straight_costs(TravelCosts::euclidean(sites.sites)) {
        for (std::size_t i = 0; i < bundle.actual.elements.size(); ++i) {
            element_index.emplace(bundle.actual.elements[i].id, static_cast<int>(i));
        }
    }

    SceneBundle bundle;
    Robot robot;
    EngineOptions options;
    CameraIntrinsics camera;
    ChangeScorer scorer;  // the actual scene's engine and the change evidence
    std::map<std::string, int> element_index;
    PoseSet poses;
    DrivableDistance distance;
    std::vector<Eigen::Vector2d> viewpoint_xy;  // of the candidate viewpoints
    ViewpointSites sites;
    TravelCosts grid_costs;  // between the candidate positions, rows kept
    TravelCosts straight_costs;

    // Built on first use; std::call_once keeps the const queries thread-safe.
    mutable std::once_flag envelope_once;
    mutable EnvelopeReport envelope;
    mutable std::once_flag planner_once;
    mutable Eigen::MatrixXd planner[3];  // by Configuration

    const Eigen::MatrixXd& planner_matrix(Configuration configuration) const {
        check_configuration(configuration);
        std::call_once(planner_once, [this] {
            const PlannerVisibility v = deltaseek::planner_visibility(
                bundle.nominal, poses, camera, {.threads = options.threads});
            for (const Configuration c :
                 {Configuration::kChassis, Configuration::kWrist, Configuration::kBoth})
                planner[static_cast<int>(c)] = v.of(c);
        });
        return planner[static_cast<int>(configuration)];
    }

    // The changes' evidence is prepared once, in the scorer; other targets per call.
    EvidenceCounts score(const std::vector<ChangeEvidence>* elements,
                         std::span<const Eigen::Isometry3d> cameras) const {
        if (cameras.empty()) {
            const auto rows = static_cast<Eigen::Index>(
                elements ? elements->size() : scorer.evidence().size());
            return {Eigen::MatrixXi(rows, 0), Eigen::MatrixXi(rows, 0)};
        }
        if (elements == nullptr) return scorer.score(cameras, camera);
        return score_evidence(*elements, scorer.engine(), cameras, camera_model(camera));
    }

    PlannedRoute plan(const Eigen::MatrixXd& visibility,
                      const std::vector<int>& viewpoint_site,
                      const std::vector<Eigen::Vector2d>& xy, const TravelCosts& costs,
                      const PlanOptions& options) const {
        const std::unique_ptr<Planner> planner =
            make_planner(options.planner, options.route);
        for (const auto& [name, value] : options.parameters)
            planner->set_parameter(name, value);
        PlanningProblem problem;
        problem.visibility = &visibility;
        problem.viewpoint_site = viewpoint_site;
        problem.costs = &costs;
        problem.start = options.start.value_or(poses.candidates.start());
        problem.budget = options.budget.value_or(bundle.defaults.budget);
        if (!(problem.budget > 0.0) || !std::isfinite(problem.budget)) {
            throw ArgumentError("budget", "must be a finite number > 0");
        }
        check_point(problem.start, "start");
        PlanResult result = planner->solve(problem);

        PlannedRoute planned;
        planned.planner = options.planner;
        planned.configuration = options.configuration;
        planned.distance = options.distance;
        planned.status = result.status;
        planned.info = std::move(result.info);
        planned.route = std::move(result.route);
        if (options.distance == TravelModel::kGrid) {
            planned.legs = driven_legs(planned.route, xy, problem.start, distance);
        }
        for (const RouteStation& station : planned.route.stations)
            planned.station_xy.push_back(xy[station.viewpoint]);
        return planned;
    }

    std::vector<ChangeEvidence> element_evidence(
        std::span<const std::string> elements) const {
        std::vector<ChangeEvidence> evidence;
        evidence.reserve(elements.size());
        for (std::size_t i = 0; i < elements.size(); ++i) {
            const auto found = element_index.find(elements[i]);
            if (found == element_index.end()) {
                throw ArgumentError(
                    "elements", static_cast<std::int64_t>(i),
                    "no element '" + elements[i] + "' in the actual scene");
            }
            evidence.push_back(
                {elements[i], {scorer.engine().element_samples(found->second)}});
        }
        return evidence;
    }
};

Engine Engine::from_scene_folder(const std::string& dir, const std::string& robot,
                                 EngineOptions options) {
    SceneBundle bundle = load_scene_folder(dir);
    std::string robot_path = robot;
    if (robot_path.empty()) robot_path = bundle.robot_path;
    if (robot_path.empty()) robot_path = default_robot_path();
    return Engine(std::move(bundle), load_robot(robot_path), std::move(options));
}

Engine Engine::from_files(const std::string& manifest, const std::string& scenario,
                          const std::string& robot, EngineOptions options) {
    return Engine(load_scene_files(manifest, scenario),
                  load_robot(robot.empty() ? default_robot_path() : robot),
                  std::move(options));
}

Engine::Engine(SceneBundle bundle, Robot robot, EngineOptions options)
    : impl_(std::make_unique<Impl>(std::move(bundle), std::move(robot),
                                   std::move(options))) {}

Engine::~Engine() = default;
Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;

const SceneBundle& Engine::bundle() const { return impl_->bundle; }
const Robot& Engine::robot() const { return impl_->robot; }
const EngineOptions& Engine::options() const { return impl_->options; }
const CameraIntrinsics& Engine::camera() const { return impl_->camera; }

std::vector<std::string> Engine::change_ids() const {
    std::vector<std::string> ids;
    for (const ChangeEvidence& e : impl_->scorer.evidence()) ids.push_back(e.change_id);
    return ids;
}

std::vector<std::string> Engine::element_ids() const {
    std::vector<std::string> ids;
    for (const Element& e : impl_->bundle.actual.elements) ids.push_back(e.id);
    return ids;
}

EvidenceCounts Engine::score_changes(const PoseArray& poses) const {
    const std::vector<Eigen::Isometry3d> cameras = read_poses(poses);
    return impl_->score(nullptr, cameras);
}

EvidenceCounts Engine::score_changes(std::span<const Eigen::Isometry3d> poses,
                                     CameraFrame frame) const {
    check_poses(poses);
    if (frame == CameraFrame::kLink) return impl_->score(nullptr, poses);
    return impl_->score(nullptr, to_link(poses));
}

EvidenceCounts Engine::score_elements(std::span<const std::string> elements,
                                      const PoseArray& poses) const {
    const std::vector<ChangeEvidence> evidence = impl_->element_evidence(elements);
    const std::vector<Eigen::Isometry3d> cameras = read_poses(poses);
    return impl_->score(&evidence, cameras);
}

EvidenceCounts Engine::score_elements(std::span<const std::string> elements,
                                      std::span<const Eigen::Isometry3d> poses,
                                      CameraFrame frame) const {
    const std::vector<ChangeEvidence> evidence = impl_->element_evidence(elements);
    check_poses(poses);
    if (frame == CameraFrame::kLink) return impl_->score(&evidence, poses);
    return impl_->score(&evidence, to_link(poses));
}

const PoseSet& Engine::candidate_poses() const { return impl_->poses; }

const EnvelopeReport& Engine::envelope() const {
    std::call_once(impl_->envelope_once, [this] {
        impl_->envelope = vertical_envelope(
            impl_->robot, impl_->camera, &impl_->bundle.nominal, &impl_->bundle.scenario);
    });
    return impl_->envelope;
}

std::optional<double> Engine::distance(const Eigen::Vector2d& from,
                                       const Eigen::Vector2d& to) const {
    check_point(from, "from");
    check_point(to, "to");
    return impl_->distance.distance(from, to);
}

std::vector<std::optional<double>> Engine::distances(
    const Eigen::Vector2d& from, std::span<const Eigen::Vector2d> to) const {
    check_point(from, "from");
    for (std::size_t i = 0; i < to.size(); ++i)
        check_point(to[i], "to", static_cast<std::int64_t>(i));
    return impl_->distance.distances_from(from, to);
}

std::optional<DistanceField> Engine::distance_field(const Eigen::Vector2d& from) const {
    check_point(from, "from");
    const std::optional<GridLocation> source = impl_->distance.locate(from);
    if (!source) return std::nullopt;
    const OccupancyGrid& grid = impl_->distance.grid();
    DistanceField field;
    field.origin = grid.origin();
    field.resolution = grid.resolution();
    field.rows = grid.rows();
    field.cols = grid.cols();
    field.source = from;
    field.snap = source->snap;
    field.metres = impl_->distance.field(source->free_cell);
    return field;
}

std::optional<DrivenPath> Engine::driven_path(const Eigen::Vector2d& from,
                                              const Eigen::Vector2d& to) const {
    check_point(from, "from");
    check_point(to, "to");
    return impl_->distance.path(from, to);
}

const OccupancyGrid& Engine::grid() const { return impl_->distance.grid(); }

const Eigen::MatrixXd& Engine::planner_visibility(Configuration configuration) const {
    return impl_->planner_matrix(configuration);
}

std::vector<std::string> Engine::planners() { return planner_names(); }

const TravelCosts& Engine::travel_costs(TravelModel model) const {
    if (model != TravelModel::kGrid && model != TravelModel::kEuclidean) {
        throw ArgumentError("model", std::to_string(static_cast<int>(model)) +
                                         " is not a TravelModel (0 grid, 1 euclidean)");
    }
    return model == TravelModel::kGrid ? impl_->grid_costs : impl_->straight_costs;
}

PlannedRoute Engine::plan_route(const PlanOptions& options) const {
    return impl_->plan(impl_->planner_matrix(options.configuration),
                       impl_->sites.viewpoint_site, impl_->viewpoint_xy,
                       travel_costs(options.distance), options);
}

PlannedRoute Engine::plan_route(const Eigen::MatrixXd& visibility,
                                std::span<const Eigen::Vector2d> viewpoint_xy,
                                const PlanOptions& options) const {
    for (std::size_t i = 0; i < viewpoint_xy.size(); ++i)
        check_point(viewpoint_xy[i], "viewpoint_xy", static_cast<std::int64_t>(i));
    ViewpointSites sites = viewpoint_sites(viewpoint_xy);
    const TravelCosts costs =
        options.distance == TravelModel::kGrid
            ? TravelCosts::grid(std::move(sites.sites), impl_->distance)
            : TravelCosts::euclidean(std::move(sites.sites));
    return impl_->plan(
        visibility, sites.viewpoint_site,
        std::vector<Eigen::Vector2d>(viewpoint_xy.begin(), viewpoint_xy.end()), costs,
        options);
}

}  // namespace deltaseek
