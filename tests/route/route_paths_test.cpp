#include "deltaseek/route_paths.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

// 0.25 m cells from (0, 0); a wall at x = 1.0 (column 4) with a gap at the top row.
DrivableDistance walled_floor() {
    const int rows = 9, cols = 17;
    std::vector<std::uint8_t> cells(rows * cols, 0);
    for (int row = 0; row + 1 < rows; ++row) cells[row * cols + 4] = 1;
    return DrivableDistance(
        OccupancyGrid::from_cells({0.0, 0.0}, 0.25, rows, cols, std::move(cells)));
}

TEST(RoutePaths, OneLegPerStationWithTheStationsStep) {
    const DrivableDistance distance = walled_floor();
    // Each viewpoint resolves its own element; two share a base position.
    const std::vector<Eigen::Vector2d> xy = {
        {2.0, 0.5}, {3.5, 1.0}, {3.5, 1.0}, {0.5, 1.9}, {0.13, 0.41}};
    const Eigen::MatrixXd v = 0.35 * Eigen::MatrixXd::Identity(5, 5);
    const Eigen::Vector2d start(0.1, 0.1);
    const RouteResult route =
        plan_greedy_route(v, xy, start, distance, {.budget = 100.0});
    ASSERT_EQ(route.stations.size(), 5u);
    const std::vector<DrivenPath> legs = driven_legs(route, xy, start, distance);
    ASSERT_EQ(legs.size(), route.stations.size());
    bool zero_leg = false;
    for (std::size_t i = 0; i < legs.size(); ++i) {
        EXPECT_EQ(legs[i].length, route.stations[i].step) << i;  // exactly
        EXPECT_EQ(legs[i].points.front(),
                  i == 0 ? start : xy[route.stations[i - 1].viewpoint])
            << i;
        EXPECT_EQ(legs[i].points.back(), xy[route.stations[i].viewpoint]) << i;
        if (legs[i].length == 0.0) {
            zero_leg = true;
            EXPECT_EQ(legs[i].points.size(), 2u);
        }
    }
    EXPECT_TRUE(zero_leg);
    // Crossing the wall goes through the gap at the top.
    double top = 0.0;
    for (const DrivenPath& leg : legs) {
        for (const Eigen::Vector2d& p : leg.points) top = std::max(top, p.y());
    }
    EXPECT_EQ(top, 2.0);
}

TEST(RoutePaths, NoStationsNoLegs) {
    const DrivableDistance distance = walled_floor();
    EXPECT_TRUE(driven_legs(RouteResult{}, {}, {0.1, 0.1}, distance).empty());
}

TEST(RoutePaths, RejectsRoutesThatAreNotOfTheseInputs) {
    const DrivableDistance distance = walled_floor();
    const std::vector<Eigen::Vector2d> xy = {{2.0, 0.5}};
    RouteResult route;
    route.stations.push_back({3, 1.0, 0.0, 1.0});
    EXPECT_THROW(driven_legs(route, xy, {0.1, 0.1}, distance), std::invalid_argument);
    route.stations[0].viewpoint = 0;
    // A start inside the wall, beyond the snap radius of any free cell: no path.
    const DrivableDistance tight(
        OccupancyGrid::from_cells({0.0, 0.0}, 0.25, 1, 3, {0, 1, 0}),
        {.snap_radius = 0.1});
    EXPECT_THROW(
        driven_legs(route, std::vector<Eigen::Vector2d>{{0.5, 0.0}}, {0.25, 0.0}, tight),
        std::invalid_argument);
}

}  // namespace
}  // namespace deltaseek
