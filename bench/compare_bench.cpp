// The building-scale planner comparison (docs/compare.md; issue 13 target: the whole
// 5-seed x 4-planner x 2-arm x 2-distance experiment under 2 s on 2 cores), against one
// planner on one seed in the same run. Each iteration is a whole run_comparison: pose
// sets, planner matrices, distance fields, scenarios and replays included.
//   compare_bench
#include <thread>

#include <benchmark/benchmark.h>

#include "deltaseek/comparison.h"
#include "deltaseek/deltaseek.h"

namespace deltaseek {
namespace {

struct Fixture {
    SceneBundle bundle;
    Robot robot;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture f;
        f.bundle = storey_scene(1);
        f.robot = load_robot(DELTASEEK_SOURCE_DIR "/scenes/robots/husky_a300_ur5e.yaml");
        return f;
    }();
    return f;
}

ComparisonOptions experiment() {
    ComparisonOptions options;
    options.camera = fixture().robot.camera;
    options.camera.far = 5.0;
    options.candidates.inflation = fixture().robot.circumscribed_radius;
    options.sensors = Configuration::kWrist;
    options.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return options;
}

void BM_CompareExperiment(benchmark::State& state) {
    ComparisonOptions options = experiment();
    options.arms = {ArmSetting::kAll, ArmSetting::kForward};
    options.distances = {TravelModel::kGrid, TravelModel::kEuclidean};
    int runs = 0;
    for (auto _ : state) {
        const ComparisonResult r =
            run_comparison(fixture().bundle, fixture().robot, options);
        runs = static_cast<int>(r.runs.size());
        benchmark::DoNotOptimize(r.summary.data());
    }
    state.counters["runs"] = runs;
}
BENCHMARK(BM_CompareExperiment)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CompareOnePlannerOneSeed(benchmark::State& state) {
    ComparisonOptions options = experiment();
    options.seeds = {5};
    options.planners = {"deviation-seeking"};
    for (auto _ : state) {
        const ComparisonResult r =
            run_comparison(fixture().bundle, fixture().robot, options);
        benchmark::DoNotOptimize(r.summary.data());
    }
}
BENCHMARK(BM_CompareOnePlannerOneSeed)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
