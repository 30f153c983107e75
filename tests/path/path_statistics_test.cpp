#include "deltaseek/path_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/manifest.h"
#include "deltaseek/provenance.h"
#include "deltaseek/reports.h"
#include "relaxed_field.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

OccupancyGrid grid_from_text(const std::vector<std::string>& rows) {
    std::vector<std::uint8_t> cells;
    for (const std::string& row : rows) {
        for (const char c : row) cells.push_back(c == '#' ? 1 : 0);
    }
    return OccupancyGrid::from_cells(
        Eigen::Vector2d::Zero(), 1.0, static_cast<int>(rows.size()),
        static_cast<int>(rows.front().size()), std::move(cells));
}

void expect_identical(const PathStatistics& got, const PathStatistics& expected) {
    EXPECT_EQ(got.pairs, expected.pairs);
    EXPECT_EQ(got.unreachable_pairs, expected.unreachable_pairs);
    EXPECT_EQ(got.coincident_pairs, expected.coincident_pairs);
    EXPECT_EQ(got.mean_ratio, expected.mean_ratio);  // exactly
    EXPECT_EQ(got.sd_ratio, expected.sd_ratio);
    EXPECT_EQ(got.min_ratio, expected.min_ratio);
    EXPECT_EQ(got.max_ratio, expected.max_ratio);
    EXPECT_EQ(got.max_pair_first, expected.max_pair_first);
    EXPECT_EQ(got.max_pair_second, expected.max_pair_second);
    EXPECT_EQ(got.resolution, expected.resolution);
    EXPECT_EQ(got.inflation, expected.inflation);
}

std::string hall_b_manifest() { return test::hall_b_dir() + "/nominal.yaml"; }

TEST(PathStatistics, OpenLineIsRatioOne) {
    const DrivableDistance distance(OccupancyGrid::from_cells(
        Eigen::Vector2d::Zero(), 0.1, 3, 12, std::vector<std::uint8_t>(36, 0)));
    const std::vector<Eigen::Vector2d> positions = {{0.0, 0.0}, {0.3, 0.0}, {0.9, 0.0}};
    const PathStatistics stats = path_statistics(positions, distance);
    EXPECT_EQ(stats.pairs, 3);
    EXPECT_NEAR(stats.mean_ratio, 1.0, 1e-12);
    EXPECT_NEAR(stats.sd_ratio, 0.0, 1e-7);
    EXPECT_NEAR(stats.min_ratio, 1.0, 1e-12);
    EXPECT_NEAR(stats.max_ratio, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(stats.resolution, 0.1);
    EXPECT_DOUBLE_EQ(stats.inflation, 0.0);
}

TEST(PathStatistics, WallDetourByHand) {
    const DrivableDistance distance(grid_from_text({
        "...#...",
        "...#...",
        "...#...",
        "...#...",
        ".......",
    }));
    // A (0, 0), B (0, 2), C (6, 2); the gap is at (x 3, y 4).
    const std::vector<Eigen::Vector2d> positions = {{0.0, 0.0}, {0.0, 2.0}, {6.0, 2.0}};
    const double ab = 1.0;                                     // 2 m straight
    const double ac = (2.0 + 5.0 * kSqrt2) / std::sqrt(40.0);  // via the gap
    const double bc = (2.0 + 4.0 * kSqrt2) / 6.0;              // via the gap
    const double mean = (ab + ac + bc) / 3.0;
    const double sd = std::sqrt(((ab - mean) * (ab - mean) + (ac - mean) * (ac - mean) +
                                 (bc - mean) * (bc - mean)) /
                                3.0);  // population
    const PathStatistics stats = path_statistics(positions, distance);
    EXPECT_EQ(stats.pairs, 3);
    EXPECT_NEAR(stats.mean_ratio, mean, 1e-12);
    EXPECT_NEAR(stats.sd_ratio, sd, 1e-12);
    EXPECT_NEAR(stats.min_ratio, 1.0, 1e-12);
    EXPECT_NEAR(stats.max_ratio, ac, 1e-12);
    EXPECT_EQ(stats.max_pair_first, 0);
    EXPECT_EQ(stats.max_pair_second, 2);
}

TEST(PathStatistics, LeavesOutUnreachableAndCoincidentPairs) {
    const DrivableDistance distance(grid_from_text({
        "..#..",
        "..#..",
    }));
    const std::vector<Eigen::Vector2d> positions = {
        {0.0, 0.0}, {1.0, 0.0}, {4.0, 0.0}, {0.0, 0.0}};
    const PathStatistics stats = path_statistics(positions, distance);
    // (0,1) (1,3): ratio 1; (0,3): coincident; (0,2) (1,2) (2,3): unreachable.
    EXPECT_EQ(stats.pairs, 2);
    EXPECT_EQ(stats.coincident_pairs, 1);
    EXPECT_EQ(stats.unreachable_pairs, 3);
    EXPECT_NEAR(stats.mean_ratio, 1.0, 1e-12);

    const PathStatistics none = path_statistics({}, distance);
    EXPECT_EQ(none.pairs, 0);
    EXPECT_EQ(none.mean_ratio, 0.0);
    EXPECT_EQ(none.max_pair_first, -1);
}

// Every pair unreachable (each position in its own pocket): no ratio at all, every
// figure finite, and the JSON says so with nulls.
TEST(PathStatistics, EveryPairUnreachable) {
    const DrivableDistance distance(grid_from_text({
        ".#.#.",
        ".#.#.",
    }));
    const std::vector<Eigen::Vector2d> positions = {{0.0, 0.0}, {2.0, 1.0}, {4.0, 0.0}};
    for (const int threads : {1, 2}) {
        const PathStatistics stats =
            path_statistics(positions, distance, {.threads = threads});
        EXPECT_EQ(stats.pairs, 0);
        EXPECT_EQ(stats.unreachable_pairs, 3);
        EXPECT_EQ(stats.coincident_pairs, 0);
        for (const double v :
             {stats.mean_ratio, stats.sd_ratio, stats.min_ratio, stats.max_ratio}) {
            EXPECT_EQ(v, 0.0);
        }
        EXPECT_EQ(stats.max_pair_first, -1);
        EXPECT_EQ(stats.max_pair_second, -1);
    }
    const auto doc = nlohmann::json::parse(
        paths_json(Provenance{"paths", {}, {}}, path_statistics(positions, distance)));
    EXPECT_EQ(doc["pairs"], 0);
    EXPECT_EQ(doc["unreachable_pairs"], 3);
    EXPECT_EQ(doc["ratios_over"], "reachable_pairs");
    for (const char* key : {"ratio_mean", "ratio_sd", "ratio_min", "ratio_max"}) {
        EXPECT_TRUE(doc[key].is_null()) << key;
    }
    // One reachable pair among unreachable ones: the ratios are that pair's.
    const std::vector<Eigen::Vector2d> some = {{0.0, 0.0}, {4.0, 0.0}, {0.0, 1.0}};
    const PathStatistics one = path_statistics(some, distance);
    EXPECT_EQ(one.pairs, 1);
    EXPECT_EQ(one.unreachable_pairs, 2);
    EXPECT_NEAR(one.mean_ratio, 1.0, 1e-12);
    EXPECT_EQ(one.sd_ratio, 0.0);
    const auto with_one =
        nlohmann::json::parse(paths_json(Provenance{"paths", {}, {}}, one));
    EXPECT_DOUBLE_EQ(with_one["ratio_mean"].get<double>(), 1.0);
    EXPECT_EQ(with_one["unreachable_pairs"], 2);
}

using test_support::relaxed_field;

// Brute force: every pair's grid distance by relaxation to a fixed point over plain
// double sums (no Dijkstra, no cache), on random grids with walls, snapped points,
// unreachable pockets and coincident positions; any thread count gives the same.
TEST(PathStatistics, MatchesBruteForceAtAnyThreadCount) {
    std::mt19937 rng(23);
    for (int trial = 0; trial < 4; ++trial) {
        const int rows = 30;
        const int cols = 26;
        const double resolution = 0.1;
        std::bernoulli_distribution occupied(0.25);
        std::vector<std::uint8_t> cells(rows * cols);
        for (auto& c : cells) c = occupied(rng) ? 1 : 0;
        for (int row = 0; row < rows; ++row) cells[row * cols + 13] = 1;  // a wall
        const DrivableDistance distance(
            OccupancyGrid::from_cells({0.0, 0.0}, resolution, rows, cols, cells),
            {.snap_radius = 0.25});
        const OccupancyGrid& grid = distance.grid();
        std::uniform_real_distribution<double> x(-0.1, 2.6);
        std::uniform_real_distribution<double> y(-0.1, 3.0);
        std::vector<Eigen::Vector2d> positions;
        for (int k = 0; k < 24; ++k) positions.emplace_back(x(rng), y(rng));
        positions.push_back(positions[3]);                                  // coincident
        positions.emplace_back(positions[5] + Eigen::Vector2d(0.01, 0.0));  // same cell

        // Brute force, the documented rules written out.
        std::vector<double> ratios;
        int unreachable = 0;
        int coincident = 0;
        for (std::size_t i = 0; i < positions.size(); ++i) {
            const std::optional<GridLocation> a = distance.locate(positions[i]);
            const std::vector<double> field =
                a ? relaxed_field(grid, a->free_cell) : std::vector<double>();
            for (std::size_t j = i + 1; j < positions.size(); ++j) {
                const double straight = (positions[i] - positions[j]).norm();
                if (straight == 0.0) {
                    ++coincident;
                    continue;
                }
                const std::optional<GridLocation> b = distance.locate(positions[j]);
                std::optional<double> drivable;
                if (a && b && a->cell == b->cell) {
                    drivable = straight;
                } else if (a && b && !std::isinf(field[grid.index(b->free_cell)])) {
                    drivable = a->snap + field[grid.index(b->free_cell)] + b->snap;
                }
                if (!drivable) {
                    ++unreachable;
                    continue;
                }
                ratios.push_back(*drivable / straight);
            }
        }
        ASSERT_FALSE(ratios.empty());
        double mean = 0.0;
        for (const double r : ratios) mean += r;
        mean /= static_cast<double>(ratios.size());
        double squares = 0.0;
        for (const double r : ratios) squares += (r - mean) * (r - mean);
        const double sd = std::sqrt(squares / static_cast<double>(ratios.size()));

        const PathStatistics stats = path_statistics(positions, distance);
        EXPECT_EQ(stats.pairs, static_cast<int>(ratios.size())) << "trial " << trial;
        EXPECT_EQ(stats.unreachable_pairs, unreachable) << "trial " << trial;
        EXPECT_EQ(stats.coincident_pairs, coincident) << "trial " << trial;
        EXPECT_GT(stats.unreachable_pairs, 0) << "trial " << trial;  // the wall
        EXPECT_NEAR(stats.mean_ratio, mean, 1e-9) << "trial " << trial;
        EXPECT_NEAR(stats.sd_ratio, sd, 1e-9) << "trial " << trial;
        EXPECT_NEAR(stats.min_ratio, *std::min_element(ratios.begin(), ratios.end()),
                    1e-9);
        EXPECT_NEAR(stats.max_ratio, *std::max_element(ratios.begin(), ratios.end()),
                    1e-9);
        for (const int threads : {2, 3, 8}) {
            distance.clear_cache();
            expect_identical(path_statistics(positions, distance, {.threads = threads}),
                             stats);
        }
    }
}

// The fields are gathered a block of sources at a time (at most 1024): with 1,500
// positions there are two blocks, and the figures are still those of one pass over
// every pair in i-major order, bit for bit, at any thread count.
TEST(PathStatistics, BlockedGatherIsOnePassBitForBit) {
    const int rows = 40;
    const int cols = 40;
    std::vector<std::uint8_t> cells(rows * cols, 0);
    for (int row = 5; row < 35; ++row) cells[row * cols + 20] = 1;  // a wall
    const DrivableDistance distance(
        OccupancyGrid::from_cells({0.0, 0.0}, 0.1, rows, cols, cells));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(0.0, 3.9);
    std::vector<Eigen::Vector2d> positions;
    for (int k = 0; k < 1500; ++k)
        positions.emplace_back(coordinate(rng), coordinate(rng));

    std::vector<double> ratios;
    double lo = 0.0, hi = 0.0;
    for (std::size_t i = 0; i + 1 < positions.size(); ++i) {
        const std::vector<std::optional<double>> d =
            distance.distances_from(positions[i], std::span(positions).subspan(i + 1));
        for (std::size_t k = 0; k < d.size(); ++k) {
            const double straight = (positions[i] - positions[i + 1 + k]).norm();
            if (straight == 0.0 || !d[k]) continue;
            const double r = *d[k] / straight;
            if (ratios.empty() || r < lo) lo = r;
            if (ratios.empty() || r > hi) hi = r;
            ratios.push_back(r);
        }
    }
    double sum = 0.0;
    for (const double r : ratios) sum += r;
    const double mean = sum / static_cast<double>(ratios.size());
    double squares = 0.0;
    for (const double r : ratios) squares += (r - mean) * (r - mean);
    const double sd = std::sqrt(squares / static_cast<double>(ratios.size()));
    for (const int threads : {1, 2, 3}) {
        const PathStatistics stats =
            path_statistics(positions, distance, {.threads = threads});
        EXPECT_EQ(stats.pairs, static_cast<int>(ratios.size()));
        EXPECT_EQ(stats.mean_ratio, mean) << threads;
        EXPECT_EQ(stats.sd_ratio, sd) << threads;
        EXPECT_EQ(stats.min_ratio, lo) << threads;
        EXPECT_EQ(stats.max_ratio, hi) << threads;
    }
}

TEST(PathStatistics, RejectsFewerThanOneThread) {
    const DrivableDistance distance(OccupancyGrid::from_cells(
        Eigen::Vector2d::Zero(), 0.1, 2, 2, std::vector<std::uint8_t>(4, 0)));
    const std::vector<Eigen::Vector2d> positions = {{0.0, 0.0}, {0.1, 0.1}};
    EXPECT_THROW(path_statistics(positions, distance, {.threads = 0}),
                 std::invalid_argument);
    EXPECT_THROW(path_statistics(positions, distance, {.threads = -2}),
                 std::invalid_argument);
    EXPECT_EQ(path_statistics(positions, distance, {.threads = 4}).pairs, 1);
}

TEST(PathStatistics, HallBCandidatePositions) {
    const Scene nominal = load_manifest(hall_b_manifest());
    CandidateOptions options;
    options.room = std::array<double, 4>{2.9, -6.2, 9.9, 6.3};
    const CandidateSet candidates = generate_candidates(nominal, options);
    ASSERT_EQ(candidates.positions.size(), 60u);

    const DrivableDistance distance{OccupancyGrid(nominal)};
    const PathStatistics stats = path_statistics(candidates.positions, distance);
    // Two threads, cold and warm cache: the same figures, bit for bit.
    const DrivableDistance cold{OccupancyGrid(nominal)};
    expect_identical(path_statistics(candidates.positions, cold, {.threads = 2}), stats);
    EXPECT_EQ(cold.cached_fields(), 59u);
    expect_identical(path_statistics(candidates.positions, cold, {.threads = 2}), stats);
    expect_identical(path_statistics(candidates.positions, distance, {.threads = 3}),
                     stats);
    // Every Hall B field is stored at 2 bytes a cell: 59 of them fit exactly.
    const DrivableDistance compact(
        OccupancyGrid(nominal),
        {.cache_bytes = 59 * std::size_t{269 * 181} * sizeof(std::uint16_t)});
    expect_identical(path_statistics(candidates.positions, compact), stats);
    EXPECT_EQ(compact.cached_fields(), 59u);
    EXPECT_EQ(stats.pairs, 1770);
    EXPECT_EQ(stats.unreachable_pairs, 0);
    EXPECT_EQ(stats.coincident_pairs, 0);
    EXPECT_EQ(distance.cached_fields(), 59u);
    // docs/model.md §6: about 1.045 / 0.037 / 1.39.
    EXPECT_NEAR(stats.mean_ratio, 1.045, 0.005);
    EXPECT_NEAR(stats.sd_ratio, 0.037, 0.005);
    EXPECT_NEAR(stats.max_ratio, 1.39, 0.02);
    // What an independent script over the same rules gives (docs/paths.md).
    EXPECT_NEAR(stats.mean_ratio, 1.0447422, 1e-6);
    EXPECT_NEAR(stats.sd_ratio, 0.0373425, 1e-6);
    EXPECT_NEAR(stats.max_ratio, 1.3927922, 1e-6);
    EXPECT_NEAR(stats.min_ratio, 0.96, 1e-6);
    // The worst pair: (4.796, 4.681) to (5.796, 5.681), 1.97 m for 1.41 m.
    ASSERT_GE(stats.max_pair_first, 0);
    EXPECT_NEAR(candidates.positions[stats.max_pair_first].x(), 4.796055, 1e-6);
    EXPECT_NEAR(candidates.positions[stats.max_pair_first].y(), 4.681207, 1e-6);
    EXPECT_NEAR(candidates.positions[stats.max_pair_second].x(), 5.796055, 1e-6);
    EXPECT_NEAR(candidates.positions[stats.max_pair_second].y(), 5.681207, 1e-6);
    EXPECT_DOUBLE_EQ(stats.resolution, 0.06);
    EXPECT_DOUBLE_EQ(stats.inflation, std::hypot(0.495, 0.349));
}

}  // namespace
}  // namespace deltaseek
