// The core.h facade: scoring Hall B's wrist poses against its 8 changes, in one batch
// and one pose per call (issue 12: a single-pose call at most 5 us more than the same
// pose in a batch). Engine defaults: candidate spacing 1.0 m, 4 yaws, 1 thread: 240 base
// poses x 5 postures, the too-low cameras left out.
// Run: build/release/bench/core_bench (bench/python_bench.py runs it beside Python).
#include <benchmark/benchmark.h>

#include <vector>

#include <deltaseek/core.h>

#include "cpu/sample_culling.h"  // kernels/cpu: what count_visible redoes per call

namespace {

using namespace deltaseek;

// The wrist poses as (N, 4, 4) row-major doubles, the layout numpy hands over.
std::vector<double> matrices_of(const std::vector<SensorPose>& poses) {
    std::vector<double> values;
    values.reserve(poses.size() * 16);
    for (const SensorPose& pose : poses) {
        const Eigen::Matrix4d& m = pose.world_from_camera.matrix();
        for (int r = 0; r < 4; ++r) {
            for (int c = 0; c < 4; ++c) values.push_back(m(r, c));
        }
    }
    return values;
}

class HallB : public benchmark::Fixture {
  public:
    void SetUp(const benchmark::State&) override {
        if (engine_) return;
        engine_ =
            std::make_unique<Engine>(Engine::from_scene_folder(default_scene_dir()));
        values_ = matrices_of(engine_->candidate_poses().wrist);
        benchmark::DoNotOptimize(engine_->score_changes(all()));  // warm-up
    }

  protected:
    static PoseArray all() { return {values_, PoseLayout::kMatrix4x4}; }
    static PoseArray one(std::size_t i) {
        return {std::span<const double>(values_).subspan(16 * i, 16),
                PoseLayout::kMatrix4x4};
    }
    static std::size_t count() { return values_.size() / 16; }

    static std::unique_ptr<Engine> engine_;  // built once for all the benchmarks
    static std::vector<double> values_;
};
std::unique_ptr<Engine> HallB::engine_;
std::vector<double> HallB::values_;

void per_pose(benchmark::State& state, std::size_t poses) {
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * poses));
    state.counters["poses"] = static_cast<double>(poses);
    state.counters["us_per_pose"] =
        benchmark::Counter(static_cast<double>(state.iterations() * poses) * 1e-6,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Every wrist pose in one call.
BENCHMARK_DEFINE_F(HallB, BM_ScoreWristBatch)(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(engine_->score_changes(all()));
    per_pose(state, count());
}

// The same poses, one call each: us_per_pose is the time of a single-pose call.
BENCHMARK_DEFINE_F(HallB, BM_ScoreSinglePose)(benchmark::State& state) {
    for (auto _ : state) {
        for (std::size_t i = 0; i < count(); ++i) {
            benchmark::DoNotOptimize(engine_->score_changes(one(i)));
        }
    }
    per_pose(state, count());
}

// The batch again, read per pose: what a pose costs inside a batch (batch time / N).
BENCHMARK_DEFINE_F(HallB, BM_ScoreSinglePoseInBatch)(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(engine_->score_changes(all()));
    per_pose(state, count());
}

// What laying out the change targets costs (bounding spheres, samples sorted by face, a
// structure-of-arrays copy): a count_visible call over raw targets pays it every time;
// ChangeScorer prepares its evidence once, so BM_ScoreSinglePose does not (it paid about
// 12 us a call before, docs/library.md).
BENCHMARK_DEFINE_F(HallB, BM_PrepareChangeTargets)(benchmark::State& state) {
    const ChangeScorer scorer(engine_->bundle());
    std::vector<kernels::TargetSamples> targets;
    for (const ChangeEvidence& e : scorer.evidence()) {
        for (const SurfaceSamples& t : e.targets)
            targets.push_back({t.points, t.normals, t.excluded_geometry});
    }
    for (auto _ : state) benchmark::DoNotOptimize(kernels::cpu::prepare_targets(targets));
    per_pose(state, 1);
}

BENCHMARK_REGISTER_F(HallB, BM_ScoreWristBatch)->Unit(benchmark::kMillisecond);
BENCHMARK_REGISTER_F(HallB, BM_ScoreSinglePose)->Unit(benchmark::kMillisecond);
BENCHMARK_REGISTER_F(HallB, BM_ScoreSinglePoseInBatch)->Unit(benchmark::kMillisecond);
BENCHMARK_REGISTER_F(HallB, BM_PrepareChangeTargets)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
