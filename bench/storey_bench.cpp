// generate storey: the 110-element storey of reference-pipeline.md §5 (the LCG
// stream, the boxes, the rounding), and its manifest YAML. Baseline in the same
// binary: the stream's draws alone, so the generator's cost reads against it.
#include <string>

#include <benchmark/benchmark.h>

#include "deltaseek/manifest_writer.h"
#include "deltaseek/synthetic_storey.h"

namespace deltaseek {
namespace {

StoreyOptions seed_one() {
    StoreyOptions options;
    options.seed = 1;
    return options;
}

void BM_GenerateStorey(benchmark::State& state) {
    const StoreyOptions options = seed_one();
    benchmark::DoNotOptimize(generate_storey(options));  // warm-up
    std::size_t elements = 0;
    for (auto _ : state) {
        Scene scene = generate_storey(options);
        elements = scene.elements.size();
        benchmark::DoNotOptimize(scene);
    }
    state.counters["elements"] = static_cast<double>(elements);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(elements));
}
BENCHMARK(BM_GenerateStorey)->Unit(benchmark::kMicrosecond);

void BM_StoreyManifestYaml(benchmark::State& state) {
    const Scene scene = generate_storey(seed_one());
    std::size_t bytes = manifest_yaml(scene).size();  // warm-up
    for (auto _ : state) {
        std::string text = manifest_yaml(scene);
        bytes = text.size();
        benchmark::DoNotOptimize(text);
    }
    state.counters["bytes"] = static_cast<double>(bytes);
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(scene.elements.size()));
}
BENCHMARK(BM_StoreyManifestYaml)->Unit(benchmark::kMicrosecond);

// The 96 draws the default storey makes (4 per item, 24 items), alone.
void BM_baseline_StoreyStream(benchmark::State& state) {
    for (auto _ : state) {
        StoreyRandom rng(1);
        double sum = 0.0;
        for (int i = 0; i < 96; ++i) sum += rng.uniform(0.25, 0.85);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * 96);
}
BENCHMARK(BM_baseline_StoreyStream)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
