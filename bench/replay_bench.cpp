// Replay of a 10,000-viewpoint trajectory on Hall B (docs/replay.md; issue target:
// under 0.1 s). The trajectory is a serpentine over the candidate room: stops 0.1 m
// apart in rows 0.2 m apart, four headings at each (a look-around), each viewpoint with
// a wrist camera (the postures in turn) and the chassis camera, so 20,000 camera poses.
// Stops in an obstacle are left out, so the stops are 2,500 or fewer (the counter says).
//   replay_bench --benchmark_filter=Euclidean
//
// Baseline: the same trajectory scored one camera pose per kernel call, as a caller
// without a batch API would, on one thread.
#include <cmath>
#include <cstdio>
#include <vector>

#include <benchmark/benchmark.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/replay.h"
#include "deltaseek/sensor_poses.h"

namespace deltaseek {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Fixture {
    SceneBundle bundle;
    Robot robot;
    Trajectory trajectory;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture f;
        f.bundle = load_scene_folder(DELTASEEK_SOURCE_DIR "/scenes/hall_b");
        f.robot = load_robot(DELTASEEK_SOURCE_DIR "/scenes/robots/husky_a300_ur5e.yaml");
        const std::array<double, 4> room = *f.bundle.defaults.room;
        // Rows 0.2 m apart across the room, stops 0.1 m apart along each row, on
        // free ground only (nominal grid, obstacles inflated by the robot's radius).
        OccupancyGridOptions grid_options;
        grid_options.inflation = f.robot.circumscribed_radius;
        const OccupancyGrid grid(f.bundle.nominal, grid_options);
        std::vector<Eigen::Vector2d> stops;
        int row = 0;
        for (double y = room[1]; y <= room[3] && stops.size() < 2500; y += 0.2, ++row) {
            for (int k = 0; k <= 70 && stops.size() < 2500; ++k) {
                const Eigen::Vector2d xy(room[0] + 0.1 * (row % 2 == 1 ? 70 - k : k), y);
                if (grid.is_free(grid.nearest_cell(xy))) stops.push_back(xy);
            }
        }
        int posture = 0;
        for (const Eigen::Vector2d& xy : stops) {
            for (int h = 0; h < 4; ++h) {
                const BasePose base{xy, h * kPi / 2};
                std::vector<TrajectoryCamera> cameras{
                    {Sensor::kWrist,
                     world_from_camera(base, f.robot, Sensor::kWrist, posture++ % 5)},
                    {Sensor::kChassis,
                     world_from_camera(base, f.robot, Sensor::kChassis, -1)}};
                f.trajectory.viewpoints.push_back(
                    viewpoint_at(base.xy, base.yaw, std::move(cameras)));
            }
        }
        return f;
    }();
    return f;
}

ReplayOptions options_for(TravelModel distance, int threads) {
    ReplayOptions options;
    options.distance = distance;
    options.camera = fixture().robot.camera;
    options.inflation = fixture().robot.circumscribed_radius;
    options.visibility.threads = threads;
    return options;
}

void run(benchmark::State& state, TravelModel distance) {
    const Fixture& f = fixture();
    const ReplayOptions options = options_for(distance, static_cast<int>(state.range(0)));
    ReplayResult result =
        evaluate_trajectory(f.bundle, f.trajectory, options);  // warm-up
    for (auto _ : state) {
        result = evaluate_trajectory(f.bundle, f.trajectory, options);
        benchmark::DoNotOptimize(result);
    }
    state.counters["viewpoints"] = static_cast<double>(f.trajectory.viewpoints.size());
    state.counters["detected"] = result.summary.detected_count;
    state.counters["metres"] = result.summary.total_traversal_distance;
    state.SetItemsProcessed(state.iterations() *
                            (result.wrist_poses + result.chassis_poses));
}

void BM_Replay10kEuclidean(benchmark::State& state) {
    run(state, TravelModel::kEuclidean);
}
void BM_Replay10kGrid(benchmark::State& state) { run(state, TravelModel::kGrid); }

// One kernel call per camera pose, one thread: what the batch saves.
void BM_Baseline10kOnePosePerCall(benchmark::State& state) {
    const Fixture& f = fixture();
    const ChangeScorer scorer(f.bundle);
    int admissible = 0;
    for (auto _ : state) {
        admissible = 0;
        for (const TrajectoryViewpoint& v : f.trajectory.viewpoints) {
            for (const TrajectoryCamera& c : v.cameras) {
                const EvidenceCounts counts =
                    scorer.score({&c.world_from_camera, 1}, f.robot.camera);
                for (int k = 0; k < counts.changes(); ++k)
                    admissible += counts.admissible(k, 0);
            }
        }
        benchmark::DoNotOptimize(admissible);
    }
    state.counters["admissible"] = admissible;
    state.SetItemsProcessed(state.iterations() * 2 *
                            static_cast<std::int64_t>(f.trajectory.viewpoints.size()));
}

BENCHMARK(BM_Replay10kEuclidean)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Replay10kGrid)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline10kOnePosePerCall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
