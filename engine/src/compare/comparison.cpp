#include "deltaseek/comparison.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>

#include "deltaseek/drivable_distance.h"
#include "deltaseek/error.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/planner.h"
#include "deltaseek/planner_visibility.h"
#include "deltaseek/pose_set.h"
#include "deltaseek/replay.h"
#include "deltaseek/scenario.h"
#include "deltaseek/synthetic_storey.h"
#include "io/median.h"

namespace deltaseek {
namespace {

// What one arm setting shares over planners and seeds.
struct ArmModel {
    ArmSetting arm = ArmSetting::kAll;
    PoseSet poses;
    Eigen::MatrixXd visibility;  // nominal elements x viewpoints, options.sensors
    std::vector<int> viewpoint_site;
    std::vector<Eigen::Vector2d> viewpoint_xy;
};

// What one seed shares over planners and settings.
struct SeedScene {
    int seed = 0;
    SceneBundle bundle;
    std::unique_ptr<ChangeScorer> scorer;
};

struct Task {
    int arm = 0, distance = 0, planner = 0, seed = 0;
    int tie = 0;  // 0: index order; k: tie seed k
};

double mean_of(const std::vector<double>& v) {
    double sum = 0.0;
    for (const double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

// numpy.std (population, ddof 0).
double population_sd(const std::vector<double>& v) {
    if (v.empty()) return 0.0;
    const double m = mean_of(v);
    double sum = 0.0;
    for (const double x : v) sum += (x - m) * (x - m);
    return std::sqrt(sum / static_cast<double>(v.size()));
}

// numpy.linspace(0, budget, n): start + k * step, the last point exactly `budget`.
std::vector<double> linspace(double budget, int n) {
    std::vector<double> g(n);
    const double step = budget / static_cast<double>(n - 1);
    for (int k = 0; k < n; ++k) g[k] = static_cast<double>(k) * step;
    g[n - 1] = budget;
    return g;
}

Robot with_postures(const Robot& robot, ArmSetting arm) {
    if (arm == ArmSetting::kAll) return robot;
    Robot forward = robot;
    forward.postures.clear();
    for (const Posture& p : robot.postures) {
        if (p.name == "forward") forward.postures.push_back(p);
    }
    if (forward.postures.empty()) {
        throw InputError(robot.path.empty() ? "--arm" : robot.path,
                         "the robot has no `forward` posture");
    }
    return forward;
}

// The route's viewpoints as a trajectory: each one's active cameras, wrist first.
Trajectory route_trajectory(const RouteResult& route, const ArmModel& model,
                            Configuration sensors) {
    Trajectory trajectory;
    trajectory.id = "route";
    for (const RouteStation& station : route.stations) {
        const Viewpoint& v = model.poses.viewpoints[station.viewpoint];
        const BasePose& base = model.poses.candidates.base_pose(v.base_pose);
        std::vector<TrajectoryCamera> cameras;
        for (const Sensor sensor : {Sensor::kWrist, Sensor::kChassis}) {
            if (!uses(sensors, sensor)) continue;
            const int column = model.poses.column(sensor, station.viewpoint);
            if (column < 0) continue;
            cameras.push_back(
                {sensor, model.poses.poses(sensor)[column].world_from_camera});
        }
        trajectory.viewpoints.push_back(
            viewpoint_at(base.xy, base.yaw, std::move(cameras)));
    }
    return trajectory;
}

}  // namespace

SceneBundle storey_scene(long long seed) {
    StoreyOptions storey;
    storey.seed = seed;
    SceneBundle bundle;
    bundle.nominal = generate_storey(storey);
    bundle.actual = bundle.nominal;
    bundle.name = "storey_seed_" + std::to_string(seed);
    return bundle;
}

const char* to_string(ArmSetting arm) {
    return arm == ArmSetting::kAll ? "all" : "forward";
}

std::vector<int> tie_order(int n, int seed) {
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    for (int i = n - 1; i > 0; --i) {
        const int j = static_cast<int>(rng() % static_cast<std::uint64_t>(i + 1));
        std::swap(order[i], order[j]);
    }
    std::vector<int> rank(n);
    for (int r = 0; r < n; ++r) rank[order[r]] = r;
    return rank;
}

ComparisonResult run_comparison(const SceneBundle& bundle, const Robot& robot,
                                const ComparisonOptions& options) {
    const std::vector<std::string> planner_list =
        options.planners.empty() ? planner_names() : options.planners;
    std::vector<std::unique_ptr<Planner>> planners;
    for (const std::string& name : planner_list) {
        try {
            planners.push_back(make_planner(name));
        } catch (const ArgumentError& e) {
            throw InputError("--planners", e.message());
        }
    }
    if (options.sample_scenarios && options.seeds.empty())
        throw InputError("--seeds", "the seed range is empty");
    if (!(options.budget > 0.0) || !std::isfinite(options.budget))
        throw InputError("--budget", "must be a positive number of metres");
    if (options.tie_break == TieBreak::kRandom && options.tie_seeds < 1)
        throw InputError("--tie-seeds", "must be at least 1");
    if (options.arms.empty() || options.distances.empty())
        throw InputError("--arm", "no arm setting or distance model to run");
    const int threads = std::max(1, options.threads);

    ComparisonResult result;
    result.scene = bundle.name;
    result.budget = options.budget;

    // The arm settings: pose set and planner visibility on the nominal model, once.
    VisibilityOptions visibility = options.visibility;
    visibility.threads = threads;
    // Progress from the caller's thread only (docs/architecture.md).
    const auto report = [&](const char* stage, std::int64_t done, std::int64_t total) {
        if (options.progress) options.progress(stage, done, total);
    };
    std::vector<ArmModel> models;
    const auto arm_count = static_cast<std::int64_t>(options.arms.size());
    report("pose visibility", 0, arm_count);
    for (const ArmSetting arm : options.arms) {
        ArmModel model;
        model.arm = arm;
        model.poses =
            build_pose_set(generate_candidates(bundle.nominal, options.candidates),
                           with_postures(robot, arm));
        if (model.poses.candidates.positions.empty()) {
            throw InputError(
                bundle.nominal.path.empty() ? bundle.name : bundle.nominal.path,
                "no free base position in the scene");
        }
        model.visibility =
            planner_visibility(bundle.nominal, model.poses, options.camera, visibility)
                .of(options.sensors);
        model.viewpoint_xy = model.poses.viewpoint_xy();
        model.viewpoint_site = viewpoint_sites(model.viewpoint_xy).viewpoint_site;
        models.push_back(std::move(model));
        report("pose visibility", static_cast<std::int64_t>(models.size()), arm_count);
    }
    const std::vector<Eigen::Vector2d> sites =
        viewpoint_sites(models[0].viewpoint_xy).sites;  // the same for every arm
    const std::vector<Eigen::Vector2d>& positions = models[0].poses.candidates.positions;
    result.positions = static_cast<int>(positions.size());
    result.base_poses = static_cast<int>(models[0].poses.candidates.base_pose_count());

    OccupancyGridOptions grid_options;
    grid_options.inflation = options.candidates.inflation;
    const DrivableDistance drivable(OccupancyGrid(bundle.nominal, grid_options));

    // The start: a base position (§11 step 5).
    int start = 0;
    if (options.start) {
        const Eigen::Vector2d& p = *options.start;
        require_free_start(drivable, p, "--start");
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i < static_cast<int>(positions.size()); ++i) {
            const double d = (positions[i] - p).squaredNorm();
            if (d < best) best = d, start = i;
        }
    } else {
        for (int i = 1; i < static_cast<int>(positions.size()); ++i) {
            const Eigen::Vector2d& a = positions[i];
            const Eigen::Vector2d& b = positions[start];
            if (a.x() < b.x() || (a.x() == b.x() && std::abs(a.y()) < std::abs(b.y())))
                start = i;
        }
    }
    result.start = positions[start];

    std::vector<TravelCosts> costs;
    for (const TravelModel model : options.distances) {
        costs.push_back(model == TravelModel::kGrid ? TravelCosts::grid(sites, drivable)
                                                    : TravelCosts::euclidean(sites));
        costs.back().precompute(threads);
    }

    // The seeds' scenes: the nominal model is the bundle's, the scenario sampled.
    std::vector<SeedScene> scenes;
    const std::vector<int> seeds = comparison_seeds(bundle, options);
    VisibilityOptions scoring = options.visibility;
    scoring.threads = 1;
    const auto seed_count = static_cast<std::int64_t>(seeds.size());
    report("scenarios", 0, seed_count);
    for (const int seed : seeds) {
        SeedScene scene;
        scene.seed = seed;
        scene.bundle = bundle;
        if (options.sample_scenarios) {
            SamplerOptions sampler = options.sampler;
            sampler.seed = seed;
            scene.bundle.scenario = sample_changes(bundle.nominal, sampler);
            scene.bundle.actual = apply_scenario(bundle.nominal, scene.bundle.scenario);
        }
        scene.scorer = std::make_unique<ChangeScorer>(scene.bundle, scoring);
        scenes.push_back(std::move(scene));
        report("scenarios", static_cast<std::int64_t>(scenes.size()), seed_count);
    }
    result.seeds = seeds;

    // Every (arm, distance, planner, seed, tie order) is one task.
    const int ties = random_tie_orders(options);
    std::vector<Task> tasks;
    for (int a = 0; a < static_cast<int>(models.size()); ++a)
        for (int d = 0; d < static_cast<int>(costs.size()); ++d)
            for (int p = 0; p < static_cast<int>(planners.size()); ++p)
                for (int s = 0; s < static_cast<int>(scenes.size()); ++s)
                    for (int t = 0; t <= ties; ++t) tasks.push_back({a, d, p, s, t});
    std::vector<std::vector<int>> viewpoint_ranks(ties + 1), site_ranks(ties + 1);
    for (int t = 1; t <= ties; ++t) {
        viewpoint_ranks[t] =
            tie_order(static_cast<int>(models[0].viewpoint_xy.size()), t);
        site_ranks[t] = tie_order(static_cast<int>(sites.size()), t);
    }
    const std::vector<double> grid = linspace(options.budget, kCurvePoints);

    std::vector<ComparisonRun> runs(tasks.size());
    std::mutex cache_mutex;
    std::map<std::vector<int>, std::shared_ptr<const std::vector<DetectionRecord>>> cache;
    const auto run_task = [&](const Task& task) {
        const ArmModel& model = models[task.arm];
        const Planner& planner = *planners[task.planner];
        const SeedScene& scene = scenes[task.seed];
        PlanningProblem problem;
        problem.visibility = &model.visibility;
        problem.viewpoint_site = model.viewpoint_site;
        problem.costs = &costs[task.distance];
        problem.start = positions[start];
        problem.budget = options.budget;
        if (task.tie > 0) {
            problem.tie_rank =
                planner.name() == "deviation-seeking"
                    ? (model.viewpoint_xy.size() == viewpoint_ranks[task.tie].size()
                           ? viewpoint_ranks[task.tie]
                           : tie_order(static_cast<int>(model.viewpoint_xy.size()),
                                       task.tie))
                    : site_ranks[task.tie];
        }
        const PlanResult plan = planner.solve(problem);

        ComparisonRun run;
        run.planner = planner.name();
        run.arm = model.arm;
        run.distance = options.distances[task.distance];
        run.seed = scene.seed;
        run.tie_seed = task.tie;
        run.status = to_string(plan.status);
        run.spent = plan.route.budget_used;
        run.deviations = static_cast<int>(scene.bundle.scenario.changes.size());
        run.viewpoints = static_cast<int>(plan.route.stations.size());

        for (const RouteStation& station : plan.route.stations) {
            const Eigen::Vector2d& xy = model.viewpoint_xy[station.viewpoint];
            if (run.bases.empty() || run.bases.back() != xy) run.bases.push_back(xy);
        }
        std::vector<DetectionRecord> records;
        std::vector<double> distances;
        if (!plan.route.stations.empty()) {
            ReplayOptions replay;
            replay.sensors = options.sensors;
            replay.distance = run.distance;
            replay.camera = options.camera;
            replay.visibility = scoring;
            // The detections depend only on the viewpoints visited (the arm setting and
            // the seed fixed): routes that recur (other distance models, tie orders)
            // are replayed once. A race may replay one twice; the result is the same.
            std::vector<int> key{task.arm, task.seed};
            for (const RouteStation& station : plan.route.stations)
                key.push_back(station.viewpoint);
            std::shared_ptr<const std::vector<DetectionRecord>> cached;
            {
                const std::lock_guard<std::mutex> lock(cache_mutex);
                const auto found = cache.find(key);
                if (found != cache.end()) cached = found->second;
            }
            if (!cached) {
                const Trajectory trajectory =
                    route_trajectory(plan.route, model, options.sensors);
                cached = std::make_shared<const std::vector<DetectionRecord>>(
                    detect_along(scene.bundle, *scene.scorer, trajectory, replay));
                const std::lock_guard<std::mutex> lock(cache_mutex);
                cache.emplace(std::move(key), cached);
            }
            records = *cached;
            for (const RouteStation& station : plan.route.stations)
                distances.push_back(station.cumulative);
        }
        const ReplaySummary summary = summarize(records, distances);
        std::vector<double> at_detection;
        for (const DetectionRecord& r : records) {
            if (!r.detected || !r.first_viewpoint) continue;
            at_detection.push_back(std::round(distances[*r.first_viewpoint] * 1e6) / 1e6);
        }
        run.found = static_cast<int>(at_detection.size());
        for (int k = 0; k < 4; ++k) {
            const double limit = options.budget * kCompareShares[k] + 1e-9;
            run.at_budget[k] =
                static_cast<int>(std::count_if(at_detection.begin(), at_detection.end(),
                                               [limit](double d) { return d <= limit; }));
        }
        run.curve.resize(grid.size(), 0.0);
        for (std::size_t g = 0; g < grid.size() && run.deviations > 0; ++g) {
            const auto n = std::count_if(at_detection.begin(), at_detection.end(),
                                         [&](double d) { return d <= grid[g]; });
            run.curve[g] =
                100.0 * static_cast<double>(n) / static_cast<double>(run.deviations);
        }
        run.final_rate = 100.0 * summary.detection_rate;
        return run;
    };

    std::atomic<std::size_t> next{0};
    std::atomic<std::int64_t> finished{0};
    const auto task_count = static_cast<std::int64_t>(tasks.size());
    const std::thread::id caller = std::this_thread::get_id();
    report("runs", 0, task_count);
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    const auto worker = [&] {
        for (;;) {
            const std::size_t i = next.fetch_add(1);
            if (i >= tasks.size() || failed.load()) return;
            try {
                runs[i] = run_task(tasks[i]);
                const std::int64_t done = finished.fetch_add(1) + 1;
                if (std::this_thread::get_id() == caller)
                    report("runs", done, task_count);
            } catch (...) {
                if (!failed.exchange(true)) failure = std::current_exception();
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    const int workers = std::min<int>(threads, static_cast<int>(tasks.size()));
    for (int w = 1; w < workers; ++w) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    report("runs", task_count, task_count);

    // The runs in task order (index order only in runs[]), then what they summarise to.
    const int per_setting = static_cast<int>(scenes.size()) * (ties + 1);
    for (std::size_t first = 0; first < tasks.size(); first += per_setting) {
        for (int s = 0; s < static_cast<int>(scenes.size()); ++s) {
            for (int t = 0; t <= ties; ++t) {
                const ComparisonRun& run = runs[first + s * (ties + 1) + t];
                (t == 0 ? result.runs : result.tie_runs).push_back(run);
            }
        }
    }
    summarize_comparison(result, ties);
    return result;
}

void summarize_comparison(ComparisonResult& result, int ties) {
    const std::size_t seeds = result.seeds.size();
    if (seeds == 0 || result.runs.size() % seeds != 0 ||
        result.tie_runs.size() != result.runs.size() * static_cast<std::size_t>(ties)) {
        throw std::invalid_argument(
            "summarize_comparison: " + std::to_string(result.runs.size()) + " runs and " +
            std::to_string(result.tie_runs.size()) + " tie runs for " +
            std::to_string(seeds) + " seeds and " + std::to_string(ties) + " tie seeds");
    }
    const std::vector<double> grid = linspace(result.budget, kCurvePoints);
    result.summary.clear();
    for (std::size_t first = 0; first < result.runs.size(); first += seeds) {
        ComparisonSummary summary;
        const ComparisonRun& head = result.runs[first];
        summary.planner = head.planner;
        summary.arm = head.arm;
        summary.distance = head.distance;
        summary.grid = grid;
        std::vector<double> finals;
        std::vector<std::vector<double>> tie_finals(ties + 1);
        for (std::size_t s = 0; s < seeds; ++s) {
            finals.push_back(result.runs[first + s].final_rate);
            for (int t = 1; t <= ties; ++t) {
                tie_finals[t].push_back(
                    result.tie_runs[(first + s) * ties + (t - 1)].final_rate);
            }
        }
        summary.final_mean = mean_of(finals);
        summary.final_sd = population_sd(finals);
        for (std::size_t g = 0; g < grid.size(); ++g) {
            std::vector<double> values;
            for (std::size_t s = 0; s < seeds; ++s)
                values.push_back(result.runs[first + s].curve[g]);
            summary.curve_mean.push_back(mean_of(values));
            summary.curve_sd.push_back(population_sd(values));
        }
        if (ties > 0) {
            std::vector<double> means;
            for (int t = 1; t <= ties; ++t) means.push_back(mean_of(tie_finals[t]));
            summary.tie_spread = TieSpread{*std::min_element(means.begin(), means.end()),
                                           median(means).value_or(0.0),
                                           *std::max_element(means.begin(), means.end())};
        }
        result.summary.push_back(std::move(summary));
    }
}

std::vector<int> comparison_seeds(const SceneBundle& bundle,
                                  const ComparisonOptions& options) {
    return options.sample_scenarios ? options.seeds
                                    : std::vector<int>{bundle.scenario.seed};
}

int random_tie_orders(const ComparisonOptions& options) {
    return options.tie_break == TieBreak::kRandom ? options.tie_seeds : 0;
}

}  // namespace deltaseek
