#include "deltaseek/occupancy_grid.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/footprint.h"
#include "deltaseek/manifest.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

using test::box_element;

std::string hall_b_manifest() { return test::hall_b_dir() + "/nominal.yaml"; }

TEST(OccupancyGrid, SingleBoxByHand) {
    // A 1 m cube at the origin, inflation 0.5, margin 1.5, 0.5 m cells: the grid spans
    // [-2, 2] (9 x 9 cells) and the occupied centres are |x|, |y| <= 1.0: 5 x 5.
    Scene scene;
    scene.elements.push_back(box_element("cube", {0.0, 0.0, 0.5}, {1.0, 1.0, 1.0}));
    const OccupancyGrid grid(scene, {.resolution = 0.5, .margin = 1.5, .inflation = 0.5});
    EXPECT_EQ(grid.rows(), 9);
    EXPECT_EQ(grid.cols(), 9);
    EXPECT_DOUBLE_EQ(grid.origin().x(), -2.0);
    EXPECT_DOUBLE_EQ(grid.origin().y(), -2.0);
    EXPECT_EQ(grid.occupied_count(), 25);
    EXPECT_TRUE(grid.is_occupied({2, 2}));  // centre (-1, -1): on the inflated edge
    EXPECT_TRUE(grid.is_occupied({6, 6}));
    EXPECT_FALSE(grid.is_occupied({1, 4}));  // centre (0, -1.5)
    EXPECT_FALSE(grid.is_occupied({4, 7}));
    EXPECT_DOUBLE_EQ(grid.inflation(), 0.5);
}

TEST(OccupancyGrid, DefaultCellCountUsesCeilPlusOne) {
    // Span 4.0 m at 0.06: ceil(66.67) + 1 = 68 cells.
    Scene scene;
    scene.elements.push_back(box_element("cube", {0.0, 0.0, 0.5}, {1.0, 1.0, 1.0}));
    const OccupancyGrid grid(scene);
    EXPECT_EQ(grid.cols(), 68);
    EXPECT_EQ(grid.rows(), 68);
    EXPECT_DOUBLE_EQ(grid.resolution(), 0.06);
    EXPECT_DOUBLE_EQ(grid.inflation(), std::hypot(0.495, 0.349));
}

TEST(OccupancyGrid, NonBlockingElementsWidenTheGridButStayFree) {
    // A slab (top 0.1 m) and an overhead duct (bottom 2.0 m) do not block, but the
    // bounds run over all elements.
    Scene scene;
    scene.elements.push_back(box_element("slab", {0.0, 0.0, 0.05}, {4.0, 1.0, 0.1}));
    scene.elements.push_back(box_element("duct", {0.0, 3.0, 2.5}, {1.0, 1.0, 1.0}));
    const OccupancyGrid grid(scene, {.resolution = 0.5, .margin = 1.0, .inflation = 0.6});
    EXPECT_DOUBLE_EQ(grid.origin().x(), -3.0);
    EXPECT_DOUBLE_EQ(grid.origin().y(), -1.5);
    EXPECT_EQ(grid.cols(), 13);  // (3 - -3) / 0.5 + 1
    EXPECT_EQ(grid.rows(), 13);  // (4.5 - -1.5) / 0.5 + 1
    EXPECT_EQ(grid.occupied_count(), 0);
}

TEST(OccupancyGrid, RotatedElementUsesItsYawRectangle) {
    // 2 x 0.4 box turned by 90 degrees: floor AABB 0.4 x 2; no inflation.
    Scene scene;
    scene.elements.push_back(
        box_element("beam", {0.0, 0.0, 0.5}, {2.0, 0.4, 1.0}, M_PI / 2));
    const OccupancyGrid grid(scene, {.resolution = 0.1, .margin = 0.0, .inflation = 0.0});
    EXPECT_NEAR(grid.origin().x(), -0.2, 1e-12);
    EXPECT_NEAR(grid.origin().y(), -1.0, 1e-12);
    EXPECT_TRUE(grid.is_occupied(grid.nearest_cell({0.0, 0.9})));
    EXPECT_TRUE(grid.is_occupied(grid.nearest_cell({0.1, -0.9})));
}

TEST(OccupancyGrid, NearestCellRoundsAndOutsideIsOccupied) {
    const OccupancyGrid grid = OccupancyGrid::from_cells(
        {1.0, 2.0}, 0.1, 3, 4, std::vector<std::uint8_t>(12, 0));
    EXPECT_EQ(grid.nearest_cell({1.0 + 0.149, 2.0 + 0.051}), (GridCell{1, 1}));
    EXPECT_EQ(grid.nearest_cell({1.0 + 0.151, 2.0 + 0.049}), (GridCell{0, 2}));
    EXPECT_EQ(grid.nearest_cell({0.9, 1.9}), (GridCell{-1, -1}));
    const Eigen::Vector2d centre = grid.cell_centre({2, 3});
    EXPECT_NEAR(centre.x(), 1.3, 1e-12);
    EXPECT_NEAR(centre.y(), 2.2, 1e-12);
    EXPECT_TRUE(grid.is_free({2, 3}));
    EXPECT_TRUE(grid.is_occupied({3, 0}));
    EXPECT_TRUE(grid.is_occupied({0, -1}));
    EXPECT_EQ(grid.index({2, 3}), 11);
    EXPECT_EQ(grid.cell_at(11), (GridCell{2, 3}));
}

TEST(OccupancyGrid, BadInputThrows) {
    try {
        Scene empty;
        empty.path = "empty.yaml";
        OccupancyGrid grid(empty);
        FAIL() << "built a grid of no elements";
    } catch (const InputError& error) {
        EXPECT_STREQ(error.what(),
                     "empty.yaml: the scene has no elements to build an occupancy grid "
                     "from");
    }
    Scene scene;
    scene.elements.push_back(box_element("cube", {0.0, 0.0, 0.5}, {1.0, 1.0, 1.0}));
    EXPECT_THROW(OccupancyGrid(scene, {.resolution = 0.0}), std::invalid_argument);
    try {
        OccupancyGrid::from_cells({0.0, 0.0}, 0.1, 2, 3, std::vector<std::uint8_t>(5, 0));
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("5 cells"), std::string::npos) << what;
        EXPECT_NE(what.find("6 expected"), std::string::npos) << what;
    }
}

// A scene 1.8e6 m by 4 m (1 m boxes, 1.5 m margins) would need 2e9 cells at 0.06 m:
// refused before any allocation, with the estimate, the limit and the span.
TEST(OccupancyGrid, RefusesAGridBeyondTheCellLimit) {
    Scene scene;
    scene.path = "far.yaml";
    scene.elements.push_back(box_element("a", {-9e5, 0.0, 0.5}, {1.0, 1.0, 1.0}));
    scene.elements.push_back(box_element("b", {9e5, 0.0, 0.5}, {1.0, 1.0, 1.0}));
    try {
        OccupancyGrid grid(scene);
        FAIL() << "built a grid of " << grid.rows() << " x " << grid.cols();
    } catch (const InputError& error) {
        EXPECT_EQ(std::string(error.what()),
                  "far.yaml: the occupancy grid would have 2.04e+09 cells (limit 5e+07): "
                  "the scene spans 1.8e+06 m x 4 m at 0.06 m a cell");
    }
    // The same two elements 100 m apart are fine.
    scene.elements[0].pose.xyz.x() = -50.0;
    scene.elements[1].pose.xyz.x() = 50.0;
    EXPECT_GT(OccupancyGrid(scene).cols(), 1600);
}

// Independent check: every cell against every blocking element, no bounding boxes.
TEST(OccupancyGrid, MatchesBruteForceOnRandomScenes) {
    std::mt19937 rng(20240607);
    std::uniform_real_distribution<double> position(-3.0, 3.0);
    std::uniform_real_distribution<double> extent(0.05, 2.0);
    std::uniform_real_distribution<double> height(0.0, 2.0);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int trial = 0; trial < 20; ++trial) {
        Scene scene;
        for (int k = 0; k < 6; ++k) {
            Element e = box_element("e" + std::to_string(k),
                                    {position(rng), position(rng), height(rng)},
                                    {extent(rng), extent(rng), extent(rng)}, angle(rng));
            e.pose.rpy.x() = 0.3 * angle(rng);  // tilted boxes too
            scene.elements.push_back(e);
        }
        const OccupancyGrid grid(scene,
                                 {.resolution = 0.07, .margin = 0.5, .inflation = 0.3});
        int mismatches = 0;
        for (int row = 0; row < grid.rows(); ++row) {
            for (int col = 0; col < grid.cols(); ++col) {
                bool occupied = false;
                for (const Element& e : scene.elements) {
                    occupied = occupied || (blocks_driving(e) &&
                                            is_in_inflated_footprint(
                                                e, grid.cell_centre({row, col}), 0.3));
                }
                if (occupied != grid.is_occupied({row, col})) ++mismatches;
            }
        }
        EXPECT_EQ(mismatches, 0) << "trial " << trial;
    }
}

TEST(OccupancyGrid, HallBDimensionsAndOrigin) {
    const Scene nominal = load_manifest(hall_b_manifest());
    ASSERT_EQ(nominal.elements.size(), 14u);
    const OccupancyGrid grid(nominal);
    EXPECT_EQ(grid.rows(), 269);
    EXPECT_EQ(grid.cols(), 181);
    EXPECT_NEAR(grid.origin().x(), 0.998, 5e-4);
    EXPECT_NEAR(grid.origin().y(), -8.05, 5e-4);
    // Counted by an independent script over the same rules.
    EXPECT_EQ(grid.occupied_count(), 17462);
    // Round trip: every cell centre maps back to its own cell.
    for (int row = 0; row < grid.rows(); row += 7) {
        for (int col = 0; col < grid.cols(); col += 5) {
            EXPECT_EQ(grid.nearest_cell(grid.cell_centre({row, col})),
                      (GridCell{row, col}));
        }
    }
}

}  // namespace
}  // namespace deltaseek
