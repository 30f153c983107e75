// Writing the Gazebo worlds and the ground truth of the ERS storey (131 elements, the
// reference's 33-change scenario ers_d20_s1): what `deltaseek generate world` spends
// after loading. The scene is loaded once, outside the timed loops.
//   world_bench
//   world_bench --benchmark_repetitions=5
// BaselineManifestYaml writes the same nominal scene as a manifest (yaml-cpp), so the
// figures read against the library's other writer.
#include <string>

#include <benchmark/benchmark.h>

#include "deltaseek/ground_truth.h"
#include "deltaseek/manifest_writer.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sdf_world.h"

namespace deltaseek {
namespace {

const SceneBundle& ers() {
    static const SceneBundle bundle = [] {
        const std::string dir = std::string(DELTASEEK_SOURCE_DIR) +
                                "/../shared/reference/deltaseek/generated/ers/";
        return load_scene_files(dir + "ers_nominal.yaml", dir + "ers_deviations.yaml");
    }();
    return bundle;
}

void BM_ErsBothWorlds(benchmark::State& state) {
    const SceneBundle& b = ers();
    std::size_t bytes = 0;
    for (auto _ : state) {
        SdfWorld nominal =
            sdf_world(b.nominal, b.nominal.elements, "deltaseek_ifc_nominal");
        SdfWorld deviated =
            sdf_world(b.nominal, b.actual.elements, "deltaseek_ifc_nominal_ers_d20_s1");
        bytes = nominal.sdf.size() + deviated.sdf.size();
        benchmark::DoNotOptimize(nominal.sdf.data());
        benchmark::DoNotOptimize(deviated.sdf.data());
    }
    state.SetItemsProcessed(state.iterations() *
                            (b.nominal.elements.size() + b.actual.elements.size()));
    state.SetBytesProcessed(state.iterations() * bytes);
}
BENCHMARK(BM_ErsBothWorlds)->Unit(benchmark::kMillisecond);

void BM_ErsGroundTruth(benchmark::State& state) {
    const SceneBundle& b = ers();
    for (auto _ : state) {
        std::string text = ground_truth_yaml(b.nominal, b.scenario, b.actual);
        benchmark::DoNotOptimize(text.data());
    }
    state.SetItemsProcessed(state.iterations() * b.scenario.changes.size());
}
BENCHMARK(BM_ErsGroundTruth)->Unit(benchmark::kMillisecond);

void BM_ErsAllThree(benchmark::State& state) {
    const SceneBundle& b = ers();
    for (auto _ : state) {
        SdfWorld nominal =
            sdf_world(b.nominal, b.nominal.elements, "deltaseek_ifc_nominal");
        SdfWorld deviated =
            sdf_world(b.nominal, b.actual.elements, "deltaseek_ifc_nominal_ers_d20_s1");
        std::string truth = ground_truth_yaml(b.nominal, b.scenario, b.actual);
        benchmark::DoNotOptimize(nominal.sdf.data());
        benchmark::DoNotOptimize(deviated.sdf.data());
        benchmark::DoNotOptimize(truth.data());
    }
}
BENCHMARK(BM_ErsAllThree)->Unit(benchmark::kMillisecond);

void BM_BaselineManifestYaml(benchmark::State& state) {
    const SceneBundle& b = ers();
    for (auto _ : state) {
        std::string text = manifest_yaml(b.nominal);
        benchmark::DoNotOptimize(text.data());
    }
    state.SetItemsProcessed(state.iterations() * b.nominal.elements.size());
}
BENCHMARK(BM_BaselineManifestYaml)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
