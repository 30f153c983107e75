#include "deltaseek/drivable_distance.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

// Rows of text, row 0 first (lowest y); '#' occupied, anything else free.
OccupancyGrid grid_from_text(const std::vector<std::string>& rows,
                             double resolution = 1.0,
                             Eigen::Vector2d origin = Eigen::Vector2d::Zero()) {
    const int cols = static_cast<int>(rows.front().size());
    std::vector<std::uint8_t> cells;
    for (const std::string& row : rows) {
        for (const char c : row) cells.push_back(c == '#' ? 1 : 0);
    }
    return OccupancyGrid::from_cells(origin, resolution, static_cast<int>(rows.size()),
                                     cols, std::move(cells));
}

OccupancyGrid open_grid(int rows, int cols, double resolution) {
    return OccupancyGrid::from_cells(Eigen::Vector2d::Zero(), resolution, rows, cols,
                                     std::vector<std::uint8_t>(rows * cols, 0));
}

Scene cube_scene() {
    Element cube;
    cube.id = "cube";
    cube.pose.xyz = {0.0, 0.0, 0.5};
    cube.geometry.size = {1.0, 1.0, 1.0};
    Scene scene;
    scene.elements.push_back(cube);
    return scene;
}

TEST(DrivableDistance, OpenGridIsOctileBetweenCellCentres) {
    const DrivableDistance distance(open_grid(10, 10, 0.1));
    // 5 columns and 3 rows apart: 2 edge steps and 3 diagonal steps.
    const double expected = 0.1 * (2.0 + 3.0 * kSqrt2);
    EXPECT_NEAR(*distance.distance({0.0, 0.0}, {0.5, 0.3}), expected, 1e-12);
    // Offsets from the cell centres are not paid.
    EXPECT_NEAR(*distance.distance({0.02, -0.01}, {0.51, 0.33}), expected, 1e-12);
    EXPECT_NEAR(*distance.distance({0.0, 0.0}, {0.9, 0.0}), 0.9, 1e-12);
}

TEST(DrivableDistance, WallForcesADetourThroughTheGap) {
    const DrivableDistance distance(grid_from_text({
        "...#...",
        "...#...",
        "...#...",
        "...#...",
        ".......",
    }));
    // (row 2, col 0) to (row 2, col 6) through (4, 3): twice 1 edge + 2 diagonals.
    EXPECT_NEAR(*distance.distance({0.0, 2.0}, {6.0, 2.0}), 2.0 + 4.0 * kSqrt2, 1e-12);
}

TEST(DrivableDistance, SingleBoxSceneByHand) {
    // Cube of 1 m, inflation 0.5, 0.5 m cells: cells 2..6 occupied in both axes of a
    // 9 x 9 grid from -2. (-2, 0) to (2, 0) goes round through row 1 (or 7): 6 edges
    // and 4 diagonals.
    const DrivableDistance distance(OccupancyGrid(
        cube_scene(), {.resolution = 0.5, .margin = 1.5, .inflation = 0.5}));
    EXPECT_NEAR(*distance.distance({-2.0, 0.0}, {2.0, 0.0}), 0.5 * (6.0 + 4.0 * kSqrt2),
                1e-12);
    EXPECT_NEAR(*distance.distance({-2.0, 0.0}, {-2.0, 2.0}), 2.0, 1e-12);
}

TEST(DrivableDistance, CorridorIsStraight) {
    // Two walls 10 m long at y = +-1.0, 0.2 thick, default inflation 0.606: the free
    // band is |y| <= 0.294, 0.06 m cells. Along the axis the path is straight.
    Scene scene;
    for (const double y : {-1.0, 1.0}) {
        Element wall;
        wall.id = y < 0 ? "south" : "north";
        wall.pose.xyz = {0.0, y, 1.0};
        wall.geometry.size = {10.0, 0.2, 2.0};
        scene.elements.push_back(wall);
    }
    const DrivableDistance distance{OccupancyGrid(scene)};
    const OccupancyGrid& grid = distance.grid();
    const Eigen::Vector2d a = grid.cell_centre(grid.nearest_cell({-4.0, 0.0}));
    const Eigen::Vector2d b = grid.cell_centre(grid.nearest_cell({4.0, 0.0}));
    EXPECT_NEAR(*distance.distance(a, b), (b - a).norm(), 1e-9);
    // A point on the wall's centre line is 0.72 m from the nearest free centre.
    const std::optional<GridLocation> in_wall = distance.locate({0.0, 1.0});
    ASSERT_TRUE(in_wall.has_value());
    EXPECT_TRUE(in_wall->snapped());
    EXPECT_GT(in_wall->snap, 0.7);
    EXPECT_LT(in_wall->snap, 0.8);
}

TEST(DrivableDistance, SnapsToTheNearestFreeCellOfTheFirstRing) {
    const DrivableDistance distance(grid_from_text({
                                        ".....",
                                        ".###.",
                                        ".###.",
                                        ".###.",
                                        ".....",
                                    }),
                                    {.snap_radius = 2.5});
    // From the centre, ring 1 is all occupied; in ring 2, (0, 2), (2, 0), (2, 4) and
    // (4, 2) are all 2 m away: lowest row, then column, wins.
    const std::optional<GridLocation> centre = distance.locate({2.0, 2.0});
    ASSERT_TRUE(centre.has_value());
    EXPECT_EQ(centre->cell, (GridCell{2, 2}));
    EXPECT_EQ(centre->free_cell, (GridCell{0, 2}));
    EXPECT_DOUBLE_EQ(centre->snap, 2.0);
    // Shifted right by 0.2: (2, 4) at 1.8 m beats (0, 2) at 2.01 m.
    const std::optional<GridLocation> right = distance.locate({2.2, 2.0});
    ASSERT_TRUE(right.has_value());
    EXPECT_EQ(right->free_cell, (GridCell{2, 4}));
    EXPECT_NEAR(right->snap, 1.8, 1e-12);
    // The snap is paid: 1.8 + 2 edge steps from (2, 4) to (0, 4).
    EXPECT_NEAR(*distance.distance({2.2, 2.0}, {4.0, 0.0}), 3.8, 1e-12);
    // ... at both ends.
    EXPECT_NEAR(*distance.distance({4.0, 0.0}, {2.2, 2.0}), 3.8, 1e-12);
    EXPECT_NEAR(*distance.distance({2.0, 2.0}, {2.2, 2.0}), 0.2, 1e-12);  // same cell
}

TEST(DrivableDistance, FirstRingWinsOverANearerCellFurtherOut) {
    std::vector<std::string> rows(9, std::string(9, '#'));
    rows[1][1] = '.';  // ring 3 around (4, 4), a corner: 3 * sqrt(2) = 4.24 m
    rows[0][4] = '.';  // ring 4, straight below: 4 m
    const DrivableDistance distance(grid_from_text(rows), {.snap_radius = 5.0});
    const std::optional<GridLocation> at = distance.locate({4.0, 4.0});
    ASSERT_TRUE(at.has_value());
    EXPECT_EQ(at->free_cell, (GridCell{1, 1}));
    EXPECT_NEAR(at->snap, 3.0 * kSqrt2, 1e-12);
}

TEST(DrivableDistance, NoFreeCellWithinTheSnapRadius) {
    std::vector<std::string> rows(9, std::string(9, '#'));
    rows[0][4] = '.';
    const OccupancyGrid grid = grid_from_text(rows);
    EXPECT_FALSE(DrivableDistance(grid).locate({4.0, 4.0}).has_value());
    // Exactly at the radius counts.
    const std::optional<GridLocation> at =
        DrivableDistance(grid, {.snap_radius = 4.0}).locate({4.0, 4.0});
    ASSERT_TRUE(at.has_value());
    EXPECT_EQ(at->free_cell, (GridCell{0, 4}));

    // Cube scene at 0.06 m from -2.0: occupied |x|, |y| <= 1.106. Its centre is 1.12 m
    // from the nearest free centre; (0.95, 0) snaps to (1.12, -0.02).
    const DrivableDistance cube{OccupancyGrid(cube_scene())};
    EXPECT_FALSE(cube.locate({0.0, 0.0}).has_value());
    EXPECT_FALSE(cube.distance({0.0, 0.0}, {1.5, 1.5}).has_value());
    const std::optional<GridLocation> near_edge = cube.locate({0.95, 0.0});
    ASSERT_TRUE(near_edge.has_value());
    EXPECT_NEAR(near_edge->snap, std::hypot(0.17, 0.02), 1e-9);
    EXPECT_FALSE(cube.locate({std::nan(""), 0.0}).has_value());
    EXPECT_FALSE(cube.locate({100.0, 0.0}).has_value());  // far outside the grid
    EXPECT_TRUE(cube.locate({2.5, 0.0}).has_value());     // just outside: snaps in
}

TEST(DrivableDistance, SameCellIsTheStraightLine) {
    const DrivableDistance distance(open_grid(5, 5, 0.06));
    EXPECT_NEAR(*distance.distance({0.01, 0.0}, {-0.02, 0.01}), std::hypot(0.03, 0.01),
                1e-15);
    EXPECT_EQ(*distance.distance({0.1, 0.1}, {0.1, 0.1}), 0.0);
    // Also when the cell is occupied and both points snap.
    const DrivableDistance blocked(grid_from_text({"...", ".#.", "..."}));
    EXPECT_NEAR(*blocked.distance({0.9, 1.0}, {1.1, 1.2}), std::hypot(0.2, 0.2), 1e-15);
}

TEST(DrivableDistance, UnreachableIsNullopt) {
    const DrivableDistance distance(grid_from_text({
        "..#..",
        "..#..",
        "..#..",
    }));
    EXPECT_FALSE(distance.distance({0.0, 0.0}, {4.0, 0.0}).has_value());
    EXPECT_TRUE(distance.distance({0.0, 0.0}, {1.0, 2.0}).has_value());
    const std::vector<Eigen::Vector2d> targets = {{4.0, 2.0}, {1.0, 0.0}, {50.0, 0.0}};
    const std::vector<std::optional<double>> d =
        distance.distances_from({0.0, 0.0}, targets);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_FALSE(d[0].has_value());
    EXPECT_NEAR(*d[1], 1.0, 1e-12);
    EXPECT_FALSE(d[2].has_value());
    for (const auto& v : distance.distances_from({-50.0, 0.0}, targets)) {
        EXPECT_FALSE(v.has_value());
    }
    EXPECT_THROW(distance.field({0, 2}), std::invalid_argument);
    EXPECT_THROW(distance.field({0, 5}), std::invalid_argument);
}

// Independent check: Bellman-Ford style relaxation to a fixed point, plain double
// sums, on seeded random grids.
std::vector<double> relaxed_field(const OccupancyGrid& grid, const GridCell& source) {
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> d(grid.cell_count(), inf);
    d[grid.index(source)] = 0.0;
    for (bool changed = true; changed;) {
        changed = false;
        for (int i = 0; i < grid.cell_count(); ++i) {
            const GridCell c = grid.cell_at(i);
            if (grid.is_occupied(c)) continue;
            for (int dr = -1; dr <= 1; ++dr) {
                for (int dc = -1; dc <= 1; ++dc) {
                    const GridCell n{c.row + dr, c.col + dc};
                    if ((dr == 0 && dc == 0) || grid.is_occupied(n)) continue;
                    const double step =
                        grid.resolution() * (dr != 0 && dc != 0 ? kSqrt2 : 1.0);
                    if (d[grid.index(n)] + step < d[i] - 1e-12) {
                        d[i] = d[grid.index(n)] + step;
                        changed = true;
                    }
                }
            }
        }
    }
    return d;
}

TEST(DrivableDistance, MatchesRelaxationOnRandomGridsAndIsSymmetric) {
    std::mt19937 rng(7);
    std::bernoulli_distribution occupied(0.3);
    for (int trial = 0; trial < 10; ++trial) {
        const int rows = 18;
        const int cols = 23;
        std::vector<std::uint8_t> cells(rows * cols);
        for (auto& c : cells) c = occupied(rng) ? 1 : 0;
        const DrivableDistance distance(
            OccupancyGrid::from_cells({-1.0, 2.0}, 0.1, rows, cols, cells));
        const OccupancyGrid& grid = distance.grid();
        std::vector<GridCell> free;
        for (int i = 0; i < grid.cell_count(); ++i) {
            if (grid.is_free(grid.cell_at(i))) free.push_back(grid.cell_at(i));
        }
        std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
        for (int k = 0; k < 3; ++k) {
            const GridCell source = free[pick(rng)];
            const std::vector<double> expected = relaxed_field(grid, source);
            const std::vector<double>& got = *distance.field(source);
            for (int i = 0; i < grid.cell_count(); ++i) {
                if (std::isinf(expected[i])) {
                    EXPECT_TRUE(std::isinf(got[i])) << "trial " << trial << " cell " << i;
                } else {
                    EXPECT_NEAR(got[i], expected[i], 1e-9) << "trial " << trial;
                }
            }
            const GridCell target = free[pick(rng)];
            const std::optional<double> ab =
                distance.distance(grid.cell_centre(source), grid.cell_centre(target));
            const std::optional<double> ba =
                distance.distance(grid.cell_centre(target), grid.cell_centre(source));
            ASSERT_EQ(ab.has_value(), ba.has_value());
            if (ab) {
                EXPECT_EQ(*ab, *ba);  // exactly, not just nearly
            }
        }
    }
}

TEST(DrivableDistance, CachesOneFieldPerSourceCell) {
    const DrivableDistance distance(open_grid(20, 20, 0.1));
    EXPECT_EQ(distance.cached_fields(), 0u);
    (void)distance.distance({0.0, 0.0}, {1.0, 1.0});
    (void)distance.distance({0.01, 0.0}, {1.5, 1.0});  // same source cell
    EXPECT_EQ(distance.cached_fields(), 1u);
    (void)distance.distance({0.5, 0.0}, {1.0, 1.0});
    EXPECT_EQ(distance.cached_fields(), 2u);
    distance.clear_cache();
    EXPECT_EQ(distance.cached_fields(), 0u);

    // A budget of two fields keeps the newest two; none keeps none; values agree.
    const std::size_t field_bytes = 400 * sizeof(double);
    const DrivableDistance small(open_grid(20, 20, 0.1),
                                 {.cache_bytes = 2 * field_bytes});
    const DrivableDistance none(open_grid(20, 20, 0.1), {.cache_bytes = 0});
    for (int k = 0; k < 5; ++k) {
        const Eigen::Vector2d from(0.1 * k, 0.0);
        EXPECT_EQ(*small.distance(from, {1.9, 1.9}),
                  *distance.distance(from, {1.9, 1.9}));
        EXPECT_EQ(*none.distance(from, {1.9, 1.9}), *distance.distance(from, {1.9, 1.9}));
    }
    EXPECT_EQ(small.cached_fields(), 2u);
    EXPECT_EQ(none.cached_fields(), 0u);
}

TEST(DrivableDistance, ConcurrentCallersAgreeWithOneThread) {
    std::mt19937 rng(11);
    std::bernoulli_distribution occupied(0.2);
    std::vector<std::uint8_t> cells(40 * 40);
    for (auto& c : cells) c = occupied(rng) ? 1 : 0;
    const OccupancyGrid grid = OccupancyGrid::from_cells({0.0, 0.0}, 0.1, 40, 40, cells);
    std::vector<Eigen::Vector2d> points;
    std::uniform_real_distribution<double> coordinate(0.0, 3.9);
    for (int k = 0; k < 30; ++k) points.emplace_back(coordinate(rng), coordinate(rng));

    const DrivableDistance serial(grid);
    std::vector<std::optional<double>> expected;
    for (const auto& a : points) {
        for (const auto& b : points) expected.push_back(serial.distance(a, b));
    }
    const DrivableDistance shared(grid);
    std::vector<std::vector<std::optional<double>>> got(4);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            for (const auto& a : points) {
                for (const auto& b : points) got[t].push_back(shared.distance(a, b));
            }
        });
    }
    for (auto& thread : threads) thread.join();
    for (int t = 0; t < 4; ++t) EXPECT_EQ(got[t], expected) << "thread " << t;
}

}  // namespace
}  // namespace deltaseek
