// End-to-end capability sweeps on Hall B (Release): every change against every
// distinct pose of both cameras, Embree against the exact scalar backend in the same
// run. Run: build/release/bench/sweep_bench
#include <benchmark/benchmark.h>

#include <deltaseek/deltaseek.h>

namespace {

using namespace deltaseek;

struct Workload {
    SceneBundle scene = load_scene_folder(default_scene_dir());
    Robot robot = load_robot(default_robot_path());
    CandidateSet candidates(double spacing, int yaws) const {
        CandidateOptions options;
        options.spacing = spacing;
        options.yaws = yaws;
        options.room = scene.defaults.room;
        options.start_hint = *scene.defaults.start;
        return generate_candidates(scene.nominal, options);
    }
};

const Workload& workload() {
    static const Workload w;
    return w;
}

// args: backend (0 embree, 1 scalar), threads, dense (0: 1 m grid x 4 yaws = 1,440
// poses; 1: 0.5 m grid x 16 yaws, both sensors).
void SweepHallB(benchmark::State& state) {
    const auto backend =
        state.range(0) == 0 ? VisibilityBackend::kEmbree : VisibilityBackend::kScalar;
    const int threads = static_cast<int>(state.range(1));
    const bool dense = state.range(2) == 1;
    const Workload& w = workload();
    const CandidateSet candidates = dense ? w.candidates(0.5, 16) : w.candidates(1.0, 4);
    const VisibilityEngine actual(w.scene.actual, {backend, threads});
    std::int64_t rays = 0;
    std::size_t poses = 0;
    // Warm-up outside the timed loop.
    benchmark::DoNotOptimize(sweep_capability(w.scene, w.robot, candidates,
                                              Sensor::kChassis, actual, w.robot.camera));
    for (auto _ : state) {
        rays = 0;
        poses = 0;
        for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
            const Capability c = sweep_capability(w.scene, w.robot, candidates, sensor,
                                                  actual, w.robot.camera);
            rays += c.stats.rays;
            poses += c.poses.size();
            benchmark::DoNotOptimize(c.admissible_counts.data());
        }
    }
    state.counters["poses"] = static_cast<double>(poses);
    state.counters["rays"] = static_cast<double>(rays);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * poses));
}

BENCHMARK(SweepHallB)
    ->ArgNames({"scalar", "threads", "dense"})
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({1, 1, 0})
    ->Args({1, 2, 0})
    ->Args({0, 2, 1})
    ->Args({1, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The whole study: three configurations, exhaustive counts, path statistics; with
// continuous sensing (continuous = 1) its routes are also sensed every 0.06 m and
// every 5 degrees of turn, the stations-only study (continuous = 0) the baseline.
void StudyHallB(benchmark::State& state) {
    const Workload& w = workload();
    StudyOptions options;
    options.sensing = state.range(1) != 0 ? Sensing::kContinuous : Sensing::kStations;
    options.candidates.room = w.scene.defaults.room;
    options.candidates.start_hint = *w.scene.defaults.start;
    options.visibility.threads = static_cast<int>(state.range(0));
    options.camera = w.robot.camera;
    benchmark::DoNotOptimize(run_study(w.scene, w.robot, options));  // warm-up
    for (auto _ : state) {
        const StudyResult study = run_study(w.scene, w.robot, options);
        benchmark::DoNotOptimize(study.configurations.data());
    }
}

BENCHMARK(StudyHallB)
    ->ArgNames({"threads", "continuous"})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
