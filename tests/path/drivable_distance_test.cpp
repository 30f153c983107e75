#include "deltaseek/drivable_distance.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/manifest.h"
#include "relaxed_field.h"
#include "test_paths.h"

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

using test_support::relaxed_field;

// Independent check: Bellman-Ford style relaxation to a fixed point, plain double
// sums, on seeded random grids.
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

// Independent check, bit for bit: the binary-heap Dijkstra the module used before
// the bucket queue (std::priority_queue, lazy deletion, integer step counts),
// written out plainly with bounds checks instead of a padded grid.
std::vector<double> binary_heap_field(const OccupancyGrid& grid, const GridCell& source) {
    const double inf = std::numeric_limits<double>::infinity();
    const int n = grid.cell_count();
    std::vector<double> key(n, inf);
    std::vector<int> edges(n, 0);
    std::vector<int> diagonals(n, 0);
    std::vector<char> settled(n, 0);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    key[grid.index(source)] = 0.0;
    queue.push({0.0, grid.index(source)});
    while (!queue.empty()) {
        const int i = queue.top().second;
        queue.pop();
        if (settled[i]) continue;
        settled[i] = 1;
        const GridCell c = grid.cell_at(i);
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                const GridCell m{c.row + dr, c.col + dc};
                if ((dr == 0 && dc == 0) || grid.is_occupied(m)) continue;
                const int j = grid.index(m);
                if (settled[j]) continue;
                const bool diagonal = dr != 0 && dc != 0;
                const int e = edges[i] + (diagonal ? 0 : 1);
                const int d = diagonals[i] + (diagonal ? 1 : 0);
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
    }
    std::vector<double> field(n, inf);
    for (int i = 0; i < n; ++i) {
        if (settled[i]) field[i] = grid.resolution() * key[i];
    }
    return field;
}

// A serpentine maze: walls across every other row pair, with the gap alternating
// between the two ends, so paths are long (keys in the thousands of steps).
OccupancyGrid serpentine(int rows, int cols, double resolution) {
    std::vector<std::uint8_t> cells(static_cast<std::size_t>(rows) * cols, 0);
    for (int row = 2, k = 0; row < rows; row += 3, ++k) {
        for (int col = 0; col < cols; ++col) {
            const bool gap = k % 2 == 0 ? col >= cols - 2 : col < 2;
            if (!gap) cells[static_cast<std::size_t>(row) * cols + col] = 1;
        }
    }
    return OccupancyGrid::from_cells({0.5, -3.0}, resolution, rows, cols, cells);
}

TEST(DrivableDistance, FieldMatchesBinaryHeapBitForBit) {
    std::mt19937 rng(19);
    struct Case {
        int rows;
        int cols;
        double occupied;
        double resolution;
    };
    const Case cases[] = {{1, 1, 0.0, 0.06},   {1, 40, 0.0, 0.06}, {37, 1, 0.1, 0.5},
                          {30, 30, 0.0, 0.06}, {25, 41, 0.2, 0.1}, {64, 48, 0.35, 0.06},
                          {50, 50, 0.45, 1.0}, {90, 70, 0.3, 0.06}};
    for (const Case& c : cases) {
        std::bernoulli_distribution occupied(c.occupied);
        std::vector<std::uint8_t> cells(static_cast<std::size_t>(c.rows) * c.cols);
        for (auto& cell : cells) cell = occupied(rng) ? 1 : 0;
        const DrivableDistance distance(
            OccupancyGrid::from_cells({1.0, -2.0}, c.resolution, c.rows, c.cols, cells));
        const OccupancyGrid& grid = distance.grid();
        std::vector<GridCell> free;
        for (int i = 0; i < grid.cell_count(); ++i) {
            if (grid.is_free(grid.cell_at(i))) free.push_back(grid.cell_at(i));
        }
        if (free.empty()) continue;
        std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
        for (int k = 0; k < 4; ++k) {
            const GridCell source = free[pick(rng)];
            EXPECT_EQ(*distance.field(source), binary_heap_field(grid, source))
                << c.rows << " x " << c.cols << " source " << source.row << ", "
                << source.col;
        }
    }
}

TEST(DrivableDistance, SerpentineMatchesBinaryHeapAndRelaxation) {
    const DrivableDistance distance(serpentine(62, 45, 0.06));
    const OccupancyGrid& grid = distance.grid();
    double longest = 0.0;
    for (const GridCell source : {GridCell{0, 0}, GridCell{30, 44}, GridCell{61, 20}}) {
        ASSERT_TRUE(grid.is_free(source));
        const std::vector<double>& got = *distance.field(source);
        EXPECT_EQ(got, binary_heap_field(grid, source));
        const std::vector<double> relaxed = relaxed_field(grid, source);
        for (int i = 0; i < grid.cell_count(); ++i) {
            if (std::isinf(relaxed[i])) {
                EXPECT_TRUE(std::isinf(got[i])) << "cell " << i;
            } else {
                EXPECT_NEAR(got[i], relaxed[i], 1e-9) << "cell " << i;
                longest = std::max(longest, got[i]);
            }
        }
    }
    EXPECT_GT(longest, 0.06 * 800);  // the maze is long: > 800 steps end to end
}

TEST(DrivableDistance, VeryLongPathsKeepExactValues) {
    // ~80,000 edge steps end to end (200 corridors of ~400 cells; a shortest path
    // takes a diagonal only to change rows, so < 2 * 602 of them): more than 65,535,
    // so the field is stored as doubles.
    const DrivableDistance distance(serpentine(602, 400, 0.06));
    const OccupancyGrid& grid = distance.grid();
    const std::vector<double>& got = *distance.field({0, 0});
    EXPECT_EQ(got, binary_heap_field(grid, {0, 0}));
    EXPECT_GT(got[grid.index({601, 0})], 0.06 * (65535 + 2 * 602 * kSqrt2));
}

TEST(DrivableDistance, HallBFieldsMatchBinaryHeapBitForBit) {
    const DrivableDistance distance{
        OccupancyGrid(load_manifest(test::hall_b_dir() + "/nominal.yaml"))};
    const OccupancyGrid& grid = distance.grid();
    ASSERT_EQ(grid.rows(), 269);
    ASSERT_EQ(grid.cols(), 181);
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> cell(0, grid.cell_count() - 1);
    int checked = 0;
    while (checked < 6) {
        const GridCell source = grid.cell_at(cell(rng));
        if (grid.is_occupied(source)) continue;
        EXPECT_EQ(*distance.field(source), binary_heap_field(grid, source))
            << "source " << source.row << ", " << source.col;
        ++checked;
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
    // Fields with short paths are stored at 2 bytes a cell (drivable_distance.h).
    const std::size_t field_bytes = 400 * sizeof(std::uint16_t);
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

    // field() is kept with its entry: the same vector on every call, and it counts
    // 8 bytes a cell against the budget (here it pushes the other field out).
    const GridCell newest = small.grid().nearest_cell({0.4, 0.0});
    const auto first = small.field(newest);
    EXPECT_EQ(small.field(newest), first);
    EXPECT_EQ((*first)[small.grid().index({19, 19})],
              *distance.distance({0.4, 0.0}, {1.9, 1.9}));
    EXPECT_EQ(small.cached_fields(), 2u);
    (void)small.distance({1.0, 1.0}, {1.9, 1.9});
    EXPECT_EQ(small.cached_fields(), 1u);
    const auto uncached = none.field(newest);
    EXPECT_EQ(*uncached, *first);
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
