// Drivable distance on Hall B (docs/model.md §6), the driven path (docs/paths.md) and
// the greedy route (§7).
//   path_bench --benchmark_filter=HallB
//   path_bench --benchmark_repetitions=5
//
// The Baseline* benchmarks run a verbatim copy of the path module's previous distance
// field (binary heap, std::priority_queue; `baseline_field_binary_heap` below) and of
// its serial path_statistics loop on top of it. At the end the program prints each
// benchmark's wall time as a ratio against its baseline, measured in the same run
// (median over repetitions when --benchmark_repetitions is given).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <queue>
#include <random>
#include <string>
#include <utility>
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

// ---- Baseline: the previous implementation, kept for the ratios ------------------

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The previous DrivableDistance field, verbatim: padded grid built per call,
// std::priority_queue of (key, index) with lazy deletion, integer step counts.
std::vector<double> baseline_field_binary_heap(const OccupancyGrid& grid,
                                               const GridCell& source) {
    const int rows = grid.rows();
    const int cols = grid.cols();
    const int width = cols + 2;
    const std::size_t padded = static_cast<std::size_t>(rows + 2) * width;
    std::vector<std::uint8_t> open(padded, 0);  // free and not yet settled
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
            if (grid.is_free({row, col})) open[(row + 1) * width + col + 1] = 1;
        }
    }
    std::vector<double> key(padded, kInfinity);
    std::vector<std::int32_t> edges(padded, 0);
    std::vector<std::int32_t> diagonals(padded, 0);

    using Entry = std::pair<double, int>;  // key, padded index
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    const int start = (source.row + 1) * width + source.col + 1;
    key[start] = 0.0;
    queue.push({0.0, start});

    const int offsets[8] = {-width - 1, -width + 1, width - 1, width + 1,  // diagonals
                            -width,     -1,         1,         width};
    while (!queue.empty()) {
        const int index = queue.top().second;
        queue.pop();
        if (!open[index]) continue;  // settled earlier through a shorter entry
        open[index] = 0;
        for (int n = 0; n < 8; ++n) {
            const int j = index + offsets[n];
            if (!open[j]) continue;
            const std::int32_t e = edges[index] + (n < 4 ? 0 : 1);
            const std::int32_t d = diagonals[index] + (n < 4 ? 1 : 0);
            const double candidate =
                static_cast<double>(e) + static_cast<double>(d) * kSqrt2;
            if (candidate < key[j]) {
                key[j] = candidate;
                edges[j] = e;
                diagonals[j] = d;
                queue.push({candidate, j});
            }
        }
    }

    std::vector<double> field(static_cast<std::size_t>(rows) * cols, kInfinity);
    const double resolution = grid.resolution();
    for (int row = 0; row < rows; ++row) {
        for (int col = 0; col < cols; ++col) {
            const double k = key[(row + 1) * width + col + 1];
            if (k != kInfinity)
                field[static_cast<std::size_t>(row) * cols + col] = resolution * k;
        }
    }
    return field;
}

// The previous path_statistics: serial, i-major, one baseline field per source (no
// cache; the old one held every Hall B field, so a cold run computed each once).
// `distance` is used for locate() only.
PathStatistics baseline_path_statistics(const std::vector<Eigen::Vector2d>& positions,
                                        const DrivableDistance& distance) {
    const OccupancyGrid& grid = distance.grid();
    PathStatistics stats;
    stats.resolution = grid.resolution();
    stats.inflation = grid.inflation();
    std::vector<double> ratios;
    const std::size_t n = positions.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const std::optional<GridLocation> a = distance.locate(positions[i]);
        std::vector<double> field;
        if (a) field = baseline_field_binary_heap(grid, a->free_cell);
        for (std::size_t j = i + 1; j < n; ++j) {
            const double straight = (positions[i] - positions[j]).norm();
            if (straight == 0.0) {
                ++stats.coincident_pairs;
                continue;
            }
            std::optional<double> drivable;
            const std::optional<GridLocation> b =
                a ? distance.locate(positions[j]) : std::nullopt;
            if (a && b) {
                if (a->cell == b->cell) {
                    drivable = (a->xy - b->xy).norm();
                } else {
                    const double d = field[grid.index(b->free_cell)];
                    if (d != kInfinity) drivable = a->snap + d + b->snap;
                }
            }
            if (!drivable) {
                ++stats.unreachable_pairs;
                continue;
            }
            const double ratio = *drivable / straight;
            if (ratios.empty() || ratio < stats.min_ratio) stats.min_ratio = ratio;
            if (ratios.empty() || ratio > stats.max_ratio) {
                stats.max_ratio = ratio;
                stats.max_pair_first = static_cast<int>(i);
                stats.max_pair_second = static_cast<int>(j);
            }
            ratios.push_back(ratio);
        }
    }
    stats.pairs = static_cast<int>(ratios.size());
    if (ratios.empty()) return stats;
    double sum = 0.0;
    for (const double r : ratios) sum += r;
    stats.mean_ratio = sum / static_cast<double>(ratios.size());
    double squares = 0.0;
    for (const double r : ratios)
        squares += (r - stats.mean_ratio) * (r - stats.mean_ratio);
    stats.sd_ratio = std::sqrt(squares / static_cast<double>(ratios.size()));
    return stats;
}

bool same_statistics(const PathStatistics& a, const PathStatistics& b) {
    return a.pairs == b.pairs && a.unreachable_pairs == b.unreachable_pairs &&
           a.coincident_pairs == b.coincident_pairs && a.mean_ratio == b.mean_ratio &&
           a.sd_ratio == b.sd_ratio && a.min_ratio == b.min_ratio &&
           a.max_ratio == b.max_ratio && a.max_pair_first == b.max_pair_first &&
           a.max_pair_second == b.max_pair_second;
}

// ---- Hall B ------------------------------------------------------------------------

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
    // The new field and figures must equal the baseline's bit for bit.
    bool matches_baseline(benchmark::State& state) {
        const GridCell source = distance_->locate(start_)->free_cell;
        if (*distance_->field(source) !=
            baseline_field_binary_heap(distance_->grid(), source)) {
            state.SkipWithError("field differs from the baseline");
            return false;
        }
        for (const int threads : {1, 2}) {
            distance_->clear_cache();
            if (!same_statistics(path_statistics(positions_, *distance_, {threads}),
                                 baseline_path_statistics(positions_, *distance_))) {
                state.SkipWithError("path_statistics differs from the baseline");
                return false;
            }
        }
        distance_->clear_cache();
        return true;
    }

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

// One distance field from the start cell, previous implementation (the old
// DrivableDistance::field on a cold cache did exactly this).
BENCHMARK_DEFINE_F(HallB, BaselineDistanceField)(benchmark::State& state) {
    const GridCell source = distance_->locate(start_)->free_cell;
    for (auto _ : state) {
        benchmark::DoNotOptimize(baseline_field_binary_heap(distance_->grid(), source));
    }
    state.SetItemsProcessed(state.iterations() * distance_->grid().cell_count());
}
BENCHMARK_REGISTER_F(HallB, BaselineDistanceField)->Unit(benchmark::kMillisecond);

// The same field as path_statistics and the route use it: distances_from the start
// to the 60 positions, cold cache (one field run, stored compactly, 60 look-ups).
BENCHMARK_DEFINE_F(HallB, DistanceField)(benchmark::State& state) {
    if (!matches_baseline(state)) return;
    for (auto _ : state) {
        distance_->clear_cache();
        benchmark::DoNotOptimize(distance_->distances_from(start_, positions_));
    }
    state.SetItemsProcessed(state.iterations() * distance_->grid().cell_count());
}
BENCHMARK_REGISTER_F(HallB, DistanceField)->Unit(benchmark::kMillisecond);

// DrivableDistance::field, cold cache: the run plus the copy out to one double per
// cell (a public accessor; the library itself reads the compact field).
BENCHMARK_DEFINE_F(HallB, DistanceFieldAsDoubles)(benchmark::State& state) {
    const GridCell source = distance_->locate(start_)->free_cell;
    for (auto _ : state) {
        distance_->clear_cache();
        benchmark::DoNotOptimize(distance_->field(source));
    }
    state.SetItemsProcessed(state.iterations() * distance_->grid().cell_count());
}
BENCHMARK_REGISTER_F(HallB, DistanceFieldAsDoubles)->Unit(benchmark::kMillisecond);

// All 1,770 pairs of the 60 positions (59 fields), previous implementation.
BENCHMARK_DEFINE_F(HallB, BaselinePathStatistics)(benchmark::State& state) {
    int pairs = 0;
    for (auto _ : state) {
        const PathStatistics stats = baseline_path_statistics(positions_, *distance_);
        pairs = stats.pairs;
        benchmark::DoNotOptimize(stats.mean_ratio);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, BaselinePathStatistics)->Unit(benchmark::kMillisecond);

// path_statistics over the same pairs, cold cache (59 fields), at 1 and 2 threads.
// Wall time; CPU time is the whole process's.
BENCHMARK_DEFINE_F(HallB, PathStatistics)(benchmark::State& state) {
    if (!matches_baseline(state)) return;
    const PathStatisticsOptions options{static_cast<int>(state.range(0))};
    int pairs = 0;
    for (auto _ : state) {
        distance_->clear_cache();
        const PathStatistics stats = path_statistics(positions_, *distance_, options);
        pairs = stats.pairs;
        benchmark::DoNotOptimize(stats.mean_ratio);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, PathStatistics)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// As a study calls it: a new DrivableDistance on the grid, then path_statistics.
BENCHMARK_DEFINE_F(HallB, PathStatisticsNewDistance)(benchmark::State& state) {
    const PathStatisticsOptions options{static_cast<int>(state.range(0))};
    int pairs = 0;
    for (auto _ : state) {
        const DrivableDistance distance(distance_->grid());
        const PathStatistics stats = path_statistics(positions_, distance, options);
        pairs = stats.pairs;
        benchmark::DoNotOptimize(stats.mean_ratio);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, PathStatisticsNewDistance)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// No cache, one field per pair; the pairs of the first 12 positions (66), so a run
// stays short. Compare items_per_second (pairs/s) with PathStatistics.
BENCHMARK_DEFINE_F(HallB, AllPairsNoCache)(benchmark::State& state) {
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
BENCHMARK_REGISTER_F(HallB, AllPairsNoCache)->Unit(benchmark::kMillisecond);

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

// ---- Driven paths: path() against distance() over the same 1,770 pairs ---------------

// All pairs i < j of the 60 positions; `each` gets (from, to).
template <typename Each>
void for_all_pairs(const std::vector<Eigen::Vector2d>& positions, Each&& each) {
    for (std::size_t i = 0; i + 1 < positions.size(); ++i) {
        for (std::size_t j = i + 1; j < positions.size(); ++j)
            each(positions[i], positions[j]);
    }
}

// Warm: the 59 fields are cached before timing, so this is the look-up (distance) or
// the look-up plus the walk back and the polyline (path) alone. Cold: the cache is
// cleared each iteration, so both include the 59 field runs.
BENCHMARK_DEFINE_F(HallB, PairsDistance)(benchmark::State& state) {
    const bool cold = state.range(0) != 0;
    for_all_pairs(positions_,
                  [&](const auto& a, const auto& b) { distance_->distance(a, b); });
    int pairs = 0;
    for (auto _ : state) {
        if (cold) distance_->clear_cache();
        pairs = 0;
        double sum = 0.0;
        for_all_pairs(positions_, [&](const auto& a, const auto& b) {
            sum += *distance_->distance(a, b);
            ++pairs;
        });
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, PairsDistance)
    ->ArgName("cold")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_DEFINE_F(HallB, PairsPath)(benchmark::State& state) {
    const bool cold = state.range(0) != 0;
    for_all_pairs(positions_,
                  [&](const auto& a, const auto& b) { distance_->distance(a, b); });
    int pairs = 0;
    std::size_t points = 0;
    for (auto _ : state) {
        if (cold) distance_->clear_cache();
        pairs = 0;
        points = 0;
        double sum = 0.0;
        for_all_pairs(positions_, [&](const auto& a, const auto& b) {
            const std::optional<DrivenPath> p = distance_->path(a, b);
            if (p->length != *distance_->distance(a, b)) {
                state.SkipWithError("path length differs from distance()");
            }
            sum += p->length;
            points += p->points.size();
            ++pairs;
        });
        benchmark::DoNotOptimize(sum);
    }
    state.counters["points"] = static_cast<double>(points);
    state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK_REGISTER_F(HallB, PairsPath)
    ->ArgName("cold")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

// path() plus sample_path at 0.06 m (a grid cell), warm cache.
BENCHMARK_DEFINE_F(HallB, PairsPathSampled)(benchmark::State& state) {
    for_all_pairs(positions_,
                  [&](const auto& a, const auto& b) { distance_->distance(a, b); });
    std::size_t samples = 0;
    for (auto _ : state) {
        samples = 0;
        for_all_pairs(positions_, [&](const auto& a, const auto& b) {
            samples += sample_path(*distance_->path(a, b), 0.06).size();
        });
        benchmark::DoNotOptimize(samples);
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.SetItemsProcessed(state.iterations() * 1770);
}
BENCHMARK_REGISTER_F(HallB, PairsPathSampled)->Unit(benchmark::kMillisecond);

// ---- Ratios against the baseline, same run -------------------------------------------

// The console output, then for each benchmark with a baseline: its median wall time
// per iteration over repetitions, the baseline's, and baseline / new. With
// --benchmark_report_aggregates_only the reported medians are used.
class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.error_occurred || run.iterations == 0) continue;
            // Per iteration for both: an aggregate's accumulated time is rescaled so
            // that dividing by its `iterations` (the repetitions) gives the statistic.
            const double seconds =
                run.real_accumulated_time / static_cast<double>(run.iterations);
            if (run.run_type == Run::RT_Iteration) {
                seconds_[run.run_name.str()].push_back(seconds);
            } else if (run.aggregate_name == "median") {
                medians_[run.run_name.str()] = seconds;
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }

    void Finalize() override {
        ConsoleReporter::Finalize();
        static const std::pair<const char*, const char*> kPairs[] = {
            {"HallB/BaselineDistanceField", "HallB/DistanceField"},
            {"HallB/BaselineDistanceField", "HallB/DistanceFieldAsDoubles"},
            {"HallB/BaselinePathStatistics",
             "HallB/PathStatistics/threads:1/process_time/real_time"},
            {"HallB/BaselinePathStatistics",
             "HallB/PathStatistics/threads:2/process_time/real_time"},
            {"HallB/BaselinePathStatistics",
             "HallB/PathStatisticsNewDistance/threads:1/process_time/real_time"},
            {"HallB/BaselinePathStatistics",
             "HallB/PathStatisticsNewDistance/threads:2/process_time/real_time"},
        };
        static const std::pair<const char*, const char*> kPathPairs[] = {
            {"HallB/PairsDistance/cold:0", "HallB/PairsPath/cold:0"},
            {"HallB/PairsDistance/cold:1", "HallB/PairsPath/cold:1"},
            {"HallB/PairsDistance/cold:0", "HallB/PairsPathSampled"},
        };
        std::printf("\n%-66s %12s %12s %8s\n", "driven path (wall, median)", "path ms",
                    "distance ms", "cost");
        for (const auto& [reference, candidate] : kPathPairs) {
            const std::optional<double> tr = median_seconds(reference);
            const std::optional<double> tc = median_seconds(candidate);
            if (!tr || !tc) continue;
            std::printf("%-66s %12.3f %12.3f %7.1fx\n", candidate, 1e3 * *tc, 1e3 * *tr,
                        *tc / *tr);
        }
        std::printf("\n%-66s %12s %12s %8s\n", "benchmark (wall, median)", "new ms",
                    "baseline ms", "speed-up");
        for (const auto& [baseline, candidate] : kPairs) {
            const std::optional<double> tb = median_seconds(baseline);
            const std::optional<double> tc = median_seconds(candidate);
            if (!tb || !tc) continue;
            std::printf("%-66s %12.3f %12.3f %7.1fx\n", candidate, 1e3 * *tc, 1e3 * *tb,
                        *tb / *tc);
        }
    }

  private:
    static double median(std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const std::size_t m = v.size() / 2;
        return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
    }
    std::optional<double> median_seconds(const std::string& name) const {
        if (const auto it = seconds_.find(name); it != seconds_.end())
            return median(it->second);
        if (const auto it = medians_.find(name); it != medians_.end()) return it->second;
        return std::nullopt;
    }

    std::map<std::string, std::vector<double>> seconds_;
    std::map<std::string, double> medians_;
};

}  // namespace
}  // namespace deltaseek

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    deltaseek::RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    return 0;
}
