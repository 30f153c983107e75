// The seeded change sampler (reference-pipeline §4) on the ERS storey's 131 elements:
// drawing a scenario, writing its YAML, both together, and as a baseline the bare
// CPython-random stream (seeding plus as many random() calls as the draw makes).
//   sampler_bench
//   sampler_bench --benchmark_repetitions=5
// The manifest is read once per fixture (SetUp), outside the timed loop.
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "deltaseek/change_sampler.h"
#include "deltaseek/manifest.h"
#include "deltaseek/scenario_writer.h"
#include "generate/python_random.h"

namespace deltaseek {
namespace {

// In ../shared/reference/deltaseek beside the checkout (tests/test_paths.cpp).
std::string ers_nominal() {
    return std::string(DELTASEEK_SOURCE_DIR) +
           "/../shared/reference/deltaseek/generated/ers/ers_nominal.yaml";
}

class ErsSampler : public benchmark::Fixture {
  public:
    void SetUp(const benchmark::State& state) override {
        if (!std::filesystem::exists(ers_nominal())) return;
        nominal_ = load_manifest(ers_nominal());
        options_.seed = 1;
        options_.density = state.range(0) / 100.0;
        options_.unexpected_rate = 0.05;
        options_.id = "ers_d20_s1";
        scenario_ = sample_changes(nominal_, options_);  // warm-up
    }

  protected:
    bool missing(benchmark::State& state) {
        if (!nominal_.elements.empty()) return false;
        state.SkipWithError(("no " + ers_nominal()).c_str());
        return true;
    }

    Scene nominal_;
    SamplerOptions options_;
    Scenario scenario_;
};

BENCHMARK_DEFINE_F(ErsSampler, Sample)(benchmark::State& state) {
    if (missing(state)) return;
    for (auto _ : state) {
        Scenario scenario = sample_changes(nominal_, options_);
        benchmark::DoNotOptimize(scenario);
    }
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(scenario_.changes.size()));
}

BENCHMARK_DEFINE_F(ErsSampler, WriteYaml)(benchmark::State& state) {
    if (missing(state)) return;
    for (auto _ : state) {
        std::string text = scenario_yaml(scenario_);
        benchmark::DoNotOptimize(text);
    }
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(scenario_.changes.size()));
}

BENCHMARK_DEFINE_F(ErsSampler, SampleAndWriteYaml)(benchmark::State& state) {
    if (missing(state)) return;
    for (auto _ : state) {
        std::string text = scenario_yaml(sample_changes(nominal_, options_));
        benchmark::DoNotOptimize(text);
    }
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(scenario_.changes.size()));
}

// density 0.2 (the reference scenario, 33 deviations) and 1.0 (138).
BENCHMARK_REGISTER_F(ErsSampler, Sample)
    ->Arg(20)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_REGISTER_F(ErsSampler, WriteYaml)
    ->Arg(20)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_REGISTER_F(ErsSampler, SampleAndWriteYaml)
    ->Arg(20)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);

// Baseline: seeding MT19937 and `state.range(0)` random() calls, about what one
// density-0.2 scenario draws (33 deviations of 2-5 uniforms each, and the sample).
void BaselineStream(benchmark::State& state) {
    for (auto _ : state) {
        PythonRandom rng(1);
        double sum = 0.0;
        for (std::int64_t i = 0; i < state.range(0); ++i) sum += rng.random();
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BaselineStream)->Arg(150)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
