// Drivable distance on Hall B (reference-model §6) and the greedy route (§7).
//   path_bench --benchmark_filter=HallB
#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/drivable_distance.h"
#include "deltaseek/greedy_route.h"
#include "deltaseek/manifest.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/path_statistics.h"

namespace deltaseek {
namespace {

class HallB : public benchmark::Fixture {
  public:
    void SetUp(const benchmark::State&) override {
        nominal_ = load_manifest(DELTASEEK_SOURCE_DIR "/scenes/hall_b/nominal.yaml");
        CandidateOptions options;
        options.room = std::array<double, 4>{2.9, -6.2, 9.9, 6.3};
        options.start_hint = {6.4, 4.5};
        const CandidateSet candidates = generate_candidates(nominal_, options);
        positions_ = candidates.positions;
        start_ = candidates.start();
        distance_ = std::make_unique<DrivableDistance>(OccupancyGrid(nominal_));
        // Warm-up: one of each timed operation.
        benchmark::DoNotOptimize(OccupancyGrid(nominal_));
        benchmark::DoNotOptimize(path_statistics(positions_, *distance_));
        distance_->clear_cache();
    }
    void TearDown(const benchmark::State&) override { distance_.reset(); }

  protected:
    Scene nominal_;
    std::vector<Eigen::Vector2d> positions_;
    Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
    std::unique_ptr<DrivableDistance> distance_;
};

BENCHMARK_DEFINE_F(HallB, GridBuild)(benchmark::State& state) {
    int cells = 0;
    for (auto _ : state) {
        const OccupancyGrid grid(nominal_);
        cells = grid.cell_count();
        benchmark::DoNotOptimize(grid.occupied_count());
    }
    state.SetItemsProcessed(state.iterations() * cells);
}
BENCHMARK_REGISTER_F(HallB, GridBuild)->Unit(benchmark::kMicrosecond);

BENCHMARK_DEFINE_F(HallB, DistanceField)(benchmark::State& state) {
    const GridCell source = distance_->locate(start_)->free_cell;
    for (auto _ : state) {
        distance_->clear_cache();
        benchmark::DoNotOptimize(distance_->field(source));
    }
    state.SetItemsProcessed(state.iterations() * distance_->grid().cell_count());
}
BENCHMARK_REGISTER_F(HallB, DistanceField)->Unit(benchmark::kMillisecond);

// All 1,770 pairs of the 60 positions, cold cache: 59 fields.
BENCHMARK_DEFINE_F(HallB, AllPairsColdCache)(benchmark::State& state) {
    int pairs = 0;
    for (auto _ : state) {
        distance_->clear_cache();
        const PathStatistics stats = path_statistics(positions_, *distance_);
        pairs = stats.pairs;
        benchmark::DoNotOptimize(stats.mean_ratio);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, AllPairsColdCache)->Unit(benchmark::kMillisecond);

// Baseline: no cache, one Dijkstra run per pair; the pairs of the first 12 positions
// (66), so a run stays short. Compare items_per_second (pairs/s).
BENCHMARK_DEFINE_F(HallB, AllPairsNoCacheBaseline)(benchmark::State& state) {
    const DrivableDistance uncached(distance_->grid(), {.cache_bytes = 0});
    int pairs = 0;
    for (auto _ : state) {
        pairs = 0;
        double sum = 0.0;
        const std::size_t n = std::min<std::size_t>(12, positions_.size());
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t j = i + 1; j < n; ++j) {
                sum += *uncached.distance(positions_[i], positions_[j]);
                ++pairs;
            }
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, AllPairsNoCacheBaseline)->Unit(benchmark::kMillisecond);

// The route at the stated upper sizes: 20,000 viewpoints (1,000 bases x 20) and 150
// elements, synthetic V, on Hall B's grid, cold cache.
BENCHMARK_DEFINE_F(HallB, GreedyRoute20kViewpoints)(benchmark::State& state) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(2.9, 9.9);
    std::uniform_real_distribution<double> y(-6.2, 6.3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Eigen::Vector2d> xy;
    while (xy.size() < 20000) {
        const Eigen::Vector2d p(x(rng), y(rng));
        if (!distance_->grid().is_free(distance_->grid().nearest_cell(p))) continue;
        for (int k = 0; k < 20; ++k) xy.push_back(p);
    }
    Eigen::MatrixXd v(150, static_cast<int>(xy.size()));
    for (int e = 0; e < v.rows(); ++e) {
        for (int j = 0; j < v.cols(); ++j)
            v(e, j) = unit(rng) < 0.9 ? 0.0 : 0.5 * unit(rng);
    }
    std::size_t stations = 0;
    for (auto _ : state) {
        distance_->clear_cache();
        const RouteResult route = plan_greedy_route(v, xy, start_, *distance_);
        stations = route.stations.size();
        benchmark::DoNotOptimize(route.budget_used);
    }
    state.counters["stations"] = static_cast<double>(stations);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(xy.size()));
}
BENCHMARK_REGISTER_F(HallB, GreedyRoute20kViewpoints)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace deltaseek

BENCHMARK_MAIN();
