#include "deltaseek/path_statistics.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/manifest.h"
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

TEST(PathStatistics, HallBCandidatePositions) {
    const Scene nominal = load_manifest(hall_b_manifest());
    CandidateOptions options;
    options.room = std::array<double, 4>{2.9, -6.2, 9.9, 6.3};
    const CandidateSet candidates = generate_candidates(nominal, options);
    ASSERT_EQ(candidates.positions.size(), 60u);

    const DrivableDistance distance{OccupancyGrid(nominal)};
    const PathStatistics stats = path_statistics(candidates.positions, distance);
    EXPECT_EQ(stats.pairs, 1770);
    EXPECT_EQ(stats.unreachable_pairs, 0);
    EXPECT_EQ(stats.coincident_pairs, 0);
    EXPECT_EQ(distance.cached_fields(), 59u);
    // reference-model §6: about 1.045 / 0.037 / 1.39.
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
    EXPECT_DOUBLE_EQ(stats.inflation, 0.606);
}

}  // namespace
}  // namespace deltaseek
