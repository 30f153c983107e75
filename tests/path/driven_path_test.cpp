// DrivableDistance::path and sample_path (docs/paths.md, "The driven path").
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/drivable_distance.h"
#include "deltaseek/manifest.h"
#include "deltaseek/synthetic_storey.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// Rows of text, row 0 first; '#' occupied, anything else free.
OccupancyGrid grid_from_text(const std::vector<std::string>& rows,
                             double resolution = 1.0) {
    const int cols = static_cast<int>(rows.front().size());
    std::vector<std::uint8_t> cells;
    for (const std::string& row : rows) {
        for (const char c : row) cells.push_back(c == '#' ? 1 : 0);
    }
    return OccupancyGrid::from_cells(Eigen::Vector2d::Zero(), resolution,
                                     static_cast<int>(rows.size()), cols,
                                     std::move(cells));
}

// Every property of a path from a to b that does not depend on which shortest path
// it is.
void expect_valid_path(const DrivableDistance& distance, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b, const std::string& what) {
    const std::optional<double> d = distance.distance(a, b);
    const std::optional<DrivenPath> path = distance.path(a, b);
    ASSERT_EQ(d.has_value(), path.has_value()) << what;
    if (!path) return;
    const OccupancyGrid& grid = distance.grid();
    const double res = grid.resolution();
    EXPECT_EQ(path->length, *d) << what;  // exactly
    ASSERT_GE(path->points.size(), 2u) << what;
    ASSERT_EQ(path->charged.size(), path->points.size()) << what;
    EXPECT_EQ(path->points.front(), a) << what;
    EXPECT_EQ(path->points.back(), b) << what;
    EXPECT_EQ(path->charged.front(), 0.0) << what;
    EXPECT_EQ(path->charged.back(), path->length) << what;
    for (std::size_t i = 1; i < path->charged.size(); ++i)
        EXPECT_LE(path->charged[i - 1], path->charged[i]) << what << " point " << i;
    const GridLocation la = *distance.locate(a);
    const GridLocation lb = *distance.locate(b);
    if (la.cell == lb.cell) {
        EXPECT_EQ(path->points.size(), 2u) << what;
        EXPECT_EQ(path->unpaid_offsets, 0.0) << what;
    } else {
        EXPECT_EQ(path->points[1], grid.cell_centre(la.free_cell)) << what;
        EXPECT_EQ(path->points[path->points.size() - 2], grid.cell_centre(lb.free_cell))
            << what;
        // Inner points: free cell centres, 8-neighbours of each other.
        for (std::size_t i = 1; i + 1 < path->points.size(); ++i) {
            const GridCell c = grid.nearest_cell(path->points[i]);
            EXPECT_TRUE(grid.is_free(c)) << what << " point " << i;
            EXPECT_EQ(grid.cell_centre(c), path->points[i]) << what;
            if (i >= 2) {
                const GridCell p = grid.nearest_cell(path->points[i - 1]);
                EXPECT_EQ(std::max(std::abs(c.row - p.row), std::abs(c.col - p.col)), 1)
                    << what << " point " << i;
                EXPECT_LE((path->points[i] - path->points[i - 1]).norm(),
                          res * kSqrt2 + 1e-12);
            }
        }
        // The snap legs are charged their length, the in-cell offsets nothing.
        EXPECT_EQ(path->charged[1], la.snap) << what;
        EXPECT_NEAR(path->charged.back() - path->charged[path->charged.size() - 2],
                    lb.snap, 1e-12)
            << what;
        double unpaid = 0.0;
        if (!la.snapped()) unpaid += (a - grid.cell_centre(la.cell)).norm();
        if (!lb.snapped()) unpaid += (b - grid.cell_centre(lb.cell)).norm();
        EXPECT_DOUBLE_EQ(path->unpaid_offsets, unpaid) << what;
    }
    // Charged vs geometric: they differ by the unpaid in-cell offsets exactly (up to
    // rounding), so never by more than those.
    const double geometric = path->geometric_length();
    EXPECT_NEAR(geometric - path->length, path->unpaid_offsets, 1e-9) << what;
    EXPECT_LE(std::abs(geometric - path->length), path->unpaid_offsets + 1e-9) << what;
}

std::vector<Eigen::Vector2d> hall_b_positions(const Scene& nominal) {
    CandidateOptions options;
    options.room = std::array<double, 4>{2.9, -6.2, 9.9, 6.3};
    options.start_hint = {6.4, 4.5};
    return generate_candidates(nominal, options).positions;
}

TEST(DrivenPath, HallBAllPairsHaveTheChargedLengthExactly) {
    const Scene nominal = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    const DrivableDistance distance{OccupancyGrid(nominal)};
    const std::vector<Eigen::Vector2d> positions = hall_b_positions(nominal);
    ASSERT_EQ(positions.size(), 60u);
    int pairs = 0;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        for (std::size_t j = 0; j < positions.size(); ++j) {
            if (i == j) continue;
            expect_valid_path(distance, positions[i], positions[j],
                              std::to_string(i) + " -> " + std::to_string(j));
            ++pairs;
        }
    }
    EXPECT_EQ(pairs, 3540);
    // Candidate positions sit off the 0.06 m cell centres: the offsets are unpaid.
    const DrivenPath p = *distance.path(positions[0], positions[59]);
    EXPECT_GT(p.unpaid_offsets, 0.0);
    EXPECT_NE(p.geometric_length(), p.length);
}

TEST(DrivenPath, StoreyRandomPairsIncludingSnappedPoints) {
    StoreyOptions options;
    options.seed = 1;
    const Scene storey = generate_storey(options);
    const DrivableDistance distance{OccupancyGrid(storey)};
    const OccupancyGrid& grid = distance.grid();
    const Eigen::Vector2d lo = grid.cell_centre({0, 0});
    const Eigen::Vector2d hi = grid.cell_centre({grid.rows() - 1, grid.cols() - 1});
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> x(lo.x(), hi.x()), y(lo.y(), hi.y());
    std::vector<Eigen::Vector2d> points;
    int snapped = 0;
    while (points.size() < 40) {
        const Eigen::Vector2d p(x(rng), y(rng));
        const std::optional<GridLocation> at = distance.locate(p);
        if (!at) continue;
        if (at->snapped()) ++snapped;
        points.push_back(p);
    }
    EXPECT_GT(snapped, 0);
    int reachable = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        for (std::size_t j = 0; j < points.size(); ++j) {
            if (i == j) continue;
            expect_valid_path(distance, points[i], points[j],
                              std::to_string(i) + " -> " + std::to_string(j));
            if (distance.distance(points[i], points[j])) ++reachable;
        }
    }
    EXPECT_GT(reachable, 0);
}

TEST(DrivenPath, TiesFollowTheFixedNeighbourOrder) {
    // From cell (0, 0) to (1, 2): one edge and one diagonal step, two shortest paths.
    // Walking back from (1, 2) W comes before the diagonals: through (1, 1).
    const DrivableDistance distance(grid_from_text({"....", "....", "...."}));
    const OccupancyGrid& grid = distance.grid();
    const DrivenPath p =
        *distance.path(grid.cell_centre({0, 0}), grid.cell_centre({1, 2}));
    ASSERT_EQ(p.points.size(), 5u);
    EXPECT_EQ(p.points[1], grid.cell_centre({0, 0}));
    EXPECT_EQ(p.points[2], grid.cell_centre({1, 1}));
    EXPECT_EQ(p.points[3], grid.cell_centre({1, 2}));
    EXPECT_EQ(p.length, 1.0 + kSqrt2);
    EXPECT_EQ(p.charged[2], kSqrt2);
    // Backwards the field is (1, 2)'s: from (0, 0), E comes first: through (0, 1).
    const DrivenPath q =
        *distance.path(grid.cell_centre({1, 2}), grid.cell_centre({0, 0}));
    EXPECT_EQ(q.points[2], grid.cell_centre({0, 1}));
    EXPECT_EQ(q.length, p.length);
}

TEST(DrivenPath, GoesThroughTheGapAroundAWall) {
    const DrivableDistance distance(grid_from_text({
        ".....",
        ".###.",
        ".....",
    }));
    const DrivenPath p = *distance.path({2.0, 0.0}, {2.0, 2.0});
    EXPECT_EQ(p.length, *distance.distance({2.0, 0.0}, {2.0, 2.0}));
    for (const Eigen::Vector2d& q : p.points)
        EXPECT_TRUE(distance.grid().is_free(distance.grid().nearest_cell(q)));
}

TEST(DrivenPath, DeterministicAcrossCallsInstancesAndThreads) {
    const Scene nominal = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    const DrivableDistance distance{OccupancyGrid(nominal)};
    const std::vector<Eigen::Vector2d> positions = hall_b_positions(nominal);
    const auto all = [&](const DrivableDistance& d) {
        std::vector<std::vector<Eigen::Vector2d>> out;
        for (std::size_t j = 1; j < positions.size(); ++j)
            out.push_back(d.path(positions[0], positions[j])->points);
        return out;
    };
    const auto first = all(distance);
    EXPECT_EQ(all(distance), first);  // cached fields
    distance.clear_cache();
    EXPECT_EQ(all(distance), first);
    std::vector<std::vector<std::vector<Eigen::Vector2d>>> got(2);
    std::vector<std::thread> threads;
    distance.clear_cache();
    for (int t = 0; t < 2; ++t) threads.emplace_back([&, t] { got[t] = all(distance); });
    for (std::thread& t : threads) t.join();
    EXPECT_EQ(got[0], first);
    EXPECT_EQ(got[1], first);
}

TEST(DrivenPath, UnreachableAndUnlocatableAreNullopt) {
    const DrivableDistance distance(grid_from_text({"..#..", "..#..", "..#.."}),
                                    {.snap_radius = 0.5});
    EXPECT_FALSE(distance.path({0.0, 0.0}, {4.0, 0.0}));
    EXPECT_FALSE(distance.path({0.0, 0.0}, {2.0, 1.0}));  // no free cell within 0.5
    EXPECT_FALSE(distance.path({0.0, 0.0}, {std::nan(""), 1.0}));
    EXPECT_TRUE(distance.path({0.0, 0.0}, {1.0, 2.0}));
}

TEST(DrivenPath, SameCellIsTheStraightSegment) {
    const DrivableDistance distance(grid_from_text({"...", "...", "..."}));
    const DrivenPath p = *distance.path({1.1, 0.9}, {0.8, 1.2});
    ASSERT_EQ(p.points.size(), 2u);
    EXPECT_EQ(p.points[0], Eigen::Vector2d(1.1, 0.9));
    EXPECT_EQ(p.points[1], Eigen::Vector2d(0.8, 1.2));
    EXPECT_EQ(p.length, *distance.distance({1.1, 0.9}, {0.8, 1.2}));
    EXPECT_EQ(p.geometric_length(), p.length);
    const DrivenPath still = *distance.path({1.0, 1.0}, {1.0, 1.0});
    EXPECT_EQ(still.length, 0.0);
    EXPECT_EQ(sample_path(still, 0.1).size(), 1u);
}

TEST(DrivenPath, SnapLegIsChargedTheInCellOffsetIsNot) {
    // (1, 1) is occupied: a point there snaps (ties: lowest row, then column, to
    // (0, 1)... whichever locate() picks), charged its snap; the other end, off its
    // centre by (0.3, 0.2), is not charged the offset.
    const DrivableDistance distance(grid_from_text({".....", ".#...", "....."}));
    const Eigen::Vector2d a(1.0, 1.0), b(4.3, 1.2);
    const DrivenPath p = *distance.path(a, b);
    const GridLocation la = *distance.locate(a);
    ASSERT_TRUE(la.snapped());
    EXPECT_EQ(p.charged[1], la.snap);
    EXPECT_EQ(p.charged[1], (p.points[1] - p.points[0]).norm());
    EXPECT_EQ(p.charged.back(), p.charged[p.charged.size() - 2]);  // b not snapped
    EXPECT_DOUBLE_EQ(p.unpaid_offsets, std::hypot(0.3, 0.2));
    EXPECT_NEAR(p.geometric_length() - p.length, std::hypot(0.3, 0.2), 1e-12);
}

TEST(DrivenPath, LongFieldsWithoutStoredCountsReconstructToo) {
    // A field with more than 65,535 edge steps is stored as doubles (no counts); the
    // path runs the counts again. A 1 x 70,000 corridor.
    const int cols = 70000;
    const DrivableDistance distance(OccupancyGrid::from_cells(
        Eigen::Vector2d::Zero(), 0.06, 1, cols, std::vector<std::uint8_t>(cols, 0)));
    const Eigen::Vector2d a = distance.grid().cell_centre({0, 0});
    const Eigen::Vector2d b = distance.grid().cell_centre({0, cols - 1});
    const DrivenPath p = *distance.path(a, b);
    EXPECT_EQ(p.length, *distance.distance(a, b));
    EXPECT_EQ(p.points.size(), static_cast<std::size_t>(cols) + 2);
    EXPECT_EQ(p.charged[cols], p.length);
}

// ---- sample_path ------------------------------------------------------------------

TEST(SamplePath, ArclengthEndsAtLengthAndIsNonDecreasing) {
    const Scene nominal = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    const DrivableDistance distance{OccupancyGrid(nominal)};
    const std::vector<Eigen::Vector2d> positions = hall_b_positions(nominal);
    for (std::size_t j = 1; j < positions.size(); j += 7) {
        const DrivenPath p = *distance.path(positions[0], positions[j]);
        for (const double step : {0.06, 0.25, 1.0}) {
            const std::vector<PathSample> s = sample_path(p, step);
            ASSERT_FALSE(s.empty());
            EXPECT_EQ(s.front().xy, p.points.front());
            EXPECT_EQ(s.front().arclength, 0.0);
            EXPECT_EQ(s.back().xy, p.points.back());
            EXPECT_EQ(s.back().arclength, p.length);
            EXPECT_EQ(s.size(), static_cast<std::size_t>(std::ceil(p.length / step)) + 1);
            for (std::size_t k = 1; k < s.size(); ++k) {
                EXPECT_LE(s[k - 1].arclength, s[k].arclength);
                if (k + 1 < s.size()) {
                    EXPECT_EQ(s[k].arclength, k * step);
                }
                // Driving, a sample moves no further than its charged arclength.
                EXPECT_LE((s[k].xy - s[k - 1].xy).norm(),
                          s[k].arclength - s[k - 1].arclength + 0.05);
                EXPECT_TRUE(std::isfinite(s[k].yaw));
            }
        }
    }
}

TEST(SamplePath, StraightCorridorPositionsAndHeading) {
    const DrivableDistance distance(grid_from_text({"........."}, 0.5));
    // From 0.1 m right of cell 0's centre to cell 8's centre: 8 edge steps, 4 m.
    const DrivenPath p = *distance.path({0.1, 0.0}, {4.0, 0.0});
    EXPECT_EQ(p.length, 4.0);
    const std::vector<PathSample> s = sample_path(p, 1.5);
    ASSERT_EQ(s.size(), 4u);  // 0, 1.5, 3, 4
    EXPECT_EQ(s[0].xy, Eigen::Vector2d(0.1, 0.0));
    // The in-cell offset leg (0.1 back to 0) is charged nothing: 1.5 m is at x = 1.5.
    EXPECT_NEAR(s[1].xy.x(), 1.5, 1e-12);
    EXPECT_NEAR(s[2].xy.x(), 3.0, 1e-12);
    EXPECT_EQ(s[3].xy, Eigen::Vector2d(4.0, 0.0));
    for (const PathSample& q : s) EXPECT_EQ(q.yaw, 0.0);  // the uncharged leg skipped
    const std::vector<PathSample> back =
        sample_path(*distance.path({4.0, 0.0}, {0.1, 0.0}), 1.5);
    EXPECT_NEAR(back[1].xy.x(), 2.5, 1e-12);
    EXPECT_NEAR(std::abs(back[1].yaw), std::numbers::pi, 1e-12);
    EXPECT_NEAR(std::abs(back.back().yaw), std::numbers::pi, 1e-12);
}

TEST(SamplePath, DiagonalHeading) {
    const DrivableDistance distance(grid_from_text({"...", "...", "..."}));
    const std::vector<PathSample> s =
        sample_path(*distance.path({0.0, 0.0}, {2.0, 2.0}), 0.5);
    ASSERT_GT(s.size(), 2u);
    for (const PathSample& q : s) EXPECT_NEAR(q.yaw, std::numbers::pi / 4, 1e-12);
    EXPECT_EQ(s.back().arclength, 2.0 * kSqrt2);
}

TEST(SamplePath, RejectsBadStepsAndMalformedPaths) {
    const DrivableDistance distance(grid_from_text({"..."}));
    const DrivenPath p = *distance.path({0.0, 0.0}, {2.0, 0.0});
    for (const double step :
         {0.0, -0.1, std::nan(""), std::numeric_limits<double>::infinity()})
        EXPECT_THROW(sample_path(p, step), std::invalid_argument) << step;
    DrivenPath bad = p;
    bad.charged.pop_back();
    EXPECT_THROW(sample_path(bad, 0.1), std::invalid_argument);
    EXPECT_THROW(sample_path(DrivenPath{}, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace deltaseek
