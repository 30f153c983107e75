#include "deltaseek/greedy_route.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace deltaseek {
namespace {

// H(0.15), binary, bits.
const double kEntropy = -0.15 * std::log2(0.15) - 0.85 * std::log2(0.85);

// Free floor, 0.25 m cells from (0, -0.5): points on y = 0 at multiples of 0.25 are
// cell centres, and distances along x are exact.
DrivableDistance open_floor() {
    return DrivableDistance(OccupancyGrid::from_cells(
        {0.0, -0.5}, 0.25, 5, 81, std::vector<std::uint8_t>(5 * 81, 0)));
}

Eigen::MatrixXd matrix(int rows, int cols, std::initializer_list<double> row_major) {
    Eigen::MatrixXd m(rows, cols);
    auto it = row_major.begin();
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) m(r, c) = *it++;
    }
    return m;
}

std::vector<int> viewpoints_of(const RouteResult& route) {
    std::vector<int> out;
    for (const RouteStation& s : route.stations) out.push_back(s.viewpoint);
    return out;
}

TEST(GreedyRoute, HandWorkedGainsStepsAndTies) {
    const DrivableDistance distance = open_floor();
    // Elements (rows) x viewpoints (columns). V = 0.35 resolves an element fully
    // (exactly 1 in floating point too).
    const Eigen::MatrixXd v = matrix(2, 3,
                                     {0.35, 0.35, 0.35,  //
                                      0.00, 0.35, 0.00});
    const std::vector<Eigen::Vector2d> xy = {{2.0, 0.0}, {4.0, 0.0}, {6.0, 0.0}};
    // From x = 0 the scores are H / 2, 2H / 4 and H / 6: v0 and v1 tie exactly and
    // the lower index wins. Then e0 is resolved, v2 has no gain left (skipped), and
    // v1 scores H / 2.
    const RouteResult route = plan_greedy_route(v, xy, {0.0, 0.0}, distance);
    ASSERT_EQ(viewpoints_of(route), (std::vector<int>{0, 1}));
    EXPECT_DOUBLE_EQ(route.stations[0].step, 2.0);
    EXPECT_DOUBLE_EQ(route.stations[0].cumulative, 0.0);
    EXPECT_NEAR(route.stations[0].gain, kEntropy, 1e-12);
    EXPECT_DOUBLE_EQ(route.stations[1].step, 2.0);
    EXPECT_DOUBLE_EQ(route.stations[1].cumulative, 2.0);
    EXPECT_NEAR(route.stations[1].gain, kEntropy, 1e-12);
    EXPECT_DOUBLE_EQ(route.budget_used, 4.0);
    EXPECT_TRUE(route.unreachable_viewpoints.empty());

    // The same two views listed the other way round: the tie now goes to the far
    // one, which resolves both elements and leaves nothing.
    const Eigen::MatrixXd swapped = matrix(2, 2,
                                           {0.35, 0.35,  //
                                            0.35, 0.00});
    const std::vector<Eigen::Vector2d> swapped_xy = {{4.0, 0.0}, {2.0, 0.0}};
    const RouteResult other =
        plan_greedy_route(swapped, swapped_xy, {0.0, 0.0}, distance);
    ASSERT_EQ(viewpoints_of(other), (std::vector<int>{0}));
    EXPECT_NEAR(other.stations[0].gain, 2.0 * kEntropy, 1e-12);
    EXPECT_DOUBLE_EQ(other.budget_used, 4.0);
}

TEST(GreedyRoute, EqualViewpointsKeepTheLowestIndexAndShareABase) {
    const DrivableDistance distance = open_floor();
    // Two postures at one base with the same view, half resolving one element: the
    // first goes first, the second still gains a quarter of H at a step of 0.
    const Eigen::MatrixXd v = matrix(1, 3, {0.0, 0.2, 0.2});
    const std::vector<Eigen::Vector2d> xy = {{1.0, 0.0}, {3.0, 0.0}, {3.0, 0.0}};
    const RouteResult route = plan_greedy_route(v, xy, {0.0, 0.0}, distance);
    ASSERT_EQ(viewpoints_of(route), (std::vector<int>{1, 2}));
    EXPECT_DOUBLE_EQ(route.stations[0].step, 3.0);
    EXPECT_DOUBLE_EQ(route.stations[1].step, 0.0);
    EXPECT_DOUBLE_EQ(route.stations[1].cumulative, 0.0);
    EXPECT_NEAR(route.stations[1].gain, 0.25 * kEntropy, 1e-12);
    EXPECT_DOUBLE_EQ(route.budget_used, 3.0);
}

TEST(GreedyRoute, BudgetCutsOffAndIncludesTheFirstDrive) {
    const DrivableDistance distance = open_floor();
    const Eigen::MatrixXd v = matrix(3, 3,
                                     {0.35, 0.35, 0.00,  //
                                      0.35, 0.00, 0.35,  //
                                      0.35, 0.00, 0.00});
    const std::vector<Eigen::Vector2d> xy = {{6.0, 0.0}, {3.0, 0.0}, {5.0, 0.0}};
    // Budget 5: v0 (3H, 6 m) never fits; v1 (H / 3) beats v2 (H / 5); from x = 3, v2
    // takes the total to exactly 5 (allowed) and v0 would make it 6.
    const RouteResult route =
        plan_greedy_route(v, xy, {0.0, 0.0}, distance, {.budget = 5.0});
    ASSERT_EQ(viewpoints_of(route), (std::vector<int>{1, 2}));
    EXPECT_DOUBLE_EQ(route.stations[1].step, 2.0);
    EXPECT_DOUBLE_EQ(route.stations[1].cumulative, 2.0);
    EXPECT_DOUBLE_EQ(route.budget_used, 5.0);

    // Budget 4.75: v2 no longer fits after v1.
    const RouteResult shorter =
        plan_greedy_route(v, xy, {0.0, 0.0}, distance, {.budget = 4.75});
    EXPECT_EQ(viewpoints_of(shorter), (std::vector<int>{1}));
    // Budget 0: only viewpoints at the start's base.
    EXPECT_TRUE(
        plan_greedy_route(v, xy, {0.0, 0.0}, distance, {.budget = 0.0}).stations.empty());
}

TEST(GreedyRoute, MinimumStepFloorsTheDenominator) {
    const DrivableDistance distance = open_floor();
    // v0 at the start (step 0) gains H; v1 0.25 m away gains 1.5H. With the 0.25 m
    // floor the scores are 4H and 6H: v1 first, then v0 at 4H.
    const Eigen::MatrixXd v = matrix(3, 2,
                                     {0.35, 0.00,  //
                                      0.00, 0.35,  //
                                      0.00, 0.20});
    const std::vector<Eigen::Vector2d> xy = {{0.0, 0.0}, {0.25, 0.0}};
    const RouteResult route = plan_greedy_route(v, xy, {0.0, 0.0}, distance);
    ASSERT_EQ(viewpoints_of(route), (std::vector<int>{1, 0}));
    EXPECT_DOUBLE_EQ(route.stations[0].step, 0.25);
    EXPECT_DOUBLE_EQ(route.stations[1].step, 0.25);
    EXPECT_DOUBLE_EQ(route.budget_used, 0.5);

    // A smaller floor lets the zero step win.
    const RouteResult tiny =
        plan_greedy_route(v, xy, {0.0, 0.0}, distance, {.min_step = 0.1});
    EXPECT_EQ(viewpoints_of(tiny), (std::vector<int>{0, 1}));
}

TEST(GreedyRoute, ZeroAndTinyGainViewpointsAreSkipped) {
    const DrivableDistance distance = open_floor();
    // V below 0.05 resolves nothing; V = 0.0502 gains H * 0.0002 / 0.30 = 4.1e-4 bits,
    // under the 1e-3 threshold.
    const Eigen::MatrixXd v = matrix(2, 2,
                                     {0.04, 0.0502,  //
                                      0.00, 0.0000});
    const std::vector<Eigen::Vector2d> xy = {{0.0, 0.0}, {1.0, 0.0}};
    EXPECT_TRUE(plan_greedy_route(v, xy, {0.0, 0.0}, distance).stations.empty());
    const RouteResult lower =
        plan_greedy_route(v, xy, {0.0, 0.0}, distance, {.min_gain = 1e-4});
    ASSERT_EQ(viewpoints_of(lower), (std::vector<int>{1}));
    EXPECT_NEAR(lower.stations[0].gain, kEntropy * 0.0002 / 0.30, 1e-12);
}

TEST(GreedyRoute, UnreachableViewpointsAreListedAndNeverChosen) {
    std::vector<std::uint8_t> cells(3 * 9, 0);
    for (int row = 0; row < 3; ++row) cells[row * 9 + 4] = 1;  // a wall at x = 4
    const DrivableDistance distance(
        OccupancyGrid::from_cells({0.0, 0.0}, 1.0, 3, 9, std::move(cells)));
    const Eigen::MatrixXd v = matrix(1, 3, {0.10, 0.40, 0.40});
    const std::vector<Eigen::Vector2d> xy = {{2.0, 1.0}, {6.0, 1.0}, {40.0, 1.0}};
    const RouteResult route = plan_greedy_route(v, xy, {0.0, 1.0}, distance);
    EXPECT_EQ(viewpoints_of(route), (std::vector<int>{0}));
    EXPECT_EQ(route.unreachable_viewpoints, (std::vector<int>{1, 2}));

    // A start that cannot be located: nothing is reachable.
    const RouteResult lost = plan_greedy_route(v, xy, {-40.0, 1.0}, distance);
    EXPECT_TRUE(lost.stations.empty());
    EXPECT_EQ(lost.unreachable_viewpoints, (std::vector<int>{0, 1, 2}));
    EXPECT_DOUBLE_EQ(lost.budget_used, 0.0);
}

TEST(GreedyRoute, BadInputThrows) {
    const DrivableDistance distance = open_floor();
    const Eigen::MatrixXd v = Eigen::MatrixXd::Zero(2, 3);
    const std::vector<Eigen::Vector2d> xy(2, Eigen::Vector2d::Zero());
    try {
        plan_greedy_route(v, xy, {0.0, 0.0}, distance);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("3 viewpoint columns"), std::string::npos) << what;
        EXPECT_NE(what.find("2 positions"), std::string::npos) << what;
    }
    const std::vector<Eigen::Vector2d> xy3(3, Eigen::Vector2d::Zero());
    EXPECT_THROW(plan_greedy_route(v, xy3, {0.0, 0.0}, distance, {.min_step = 0.0}),
                 std::invalid_argument);
    EXPECT_THROW(plan_greedy_route(v, xy3, {0.0, 0.0}, distance, {.prior = 1.0}),
                 std::invalid_argument);
    EXPECT_THROW(plan_greedy_route(v, xy3, {0.0, 0.0}, distance, {.v_span = 0.0}),
                 std::invalid_argument);
    Eigen::MatrixXd nan = v;
    nan(0, 0) = std::nan("");
    EXPECT_THROW(plan_greedy_route(nan, xy3, {0.0, 0.0}, distance),
                 std::invalid_argument);
}

// Independent check: the rules written out plainly, one distance() call per
// candidate and per round, no fields shared.
std::vector<int> naive_route(const Eigen::MatrixXd& v,
                             const std::vector<Eigen::Vector2d>& xy, Eigen::Vector2d at,
                             const DrivableDistance& distance, double budget) {
    std::vector<double> residual(v.rows(), 1.0);
    std::vector<bool> visited(v.cols(), false);
    std::vector<int> route;
    double used = 0.0;
    for (;;) {
        int best = -1;
        double best_score = -1.0;
        for (int j = 0; j < v.cols(); ++j) {
            if (visited[j]) continue;
            const std::optional<double> step = distance.distance(at, xy[j]);
            if (!step || used + *step > budget) continue;
            double gain = 0.0;
            for (int e = 0; e < v.rows(); ++e) {
                gain += kEntropy * residual[e] *
                        std::clamp((v(e, j) - 0.05) / 0.30, 0.0, 1.0);
            }
            if (gain < 1e-3) continue;
            const double score = gain / std::max(*step, 0.25);
            if (score > best_score) {
                best = j;
                best_score = score;
            }
        }
        if (best < 0) return route;
        used += *distance.distance(at, xy[best]);
        for (int e = 0; e < v.rows(); ++e) {
            residual[e] *= 1.0 - std::clamp((v(e, best) - 0.05) / 0.30, 0.0, 1.0);
        }
        visited[best] = true;
        at = xy[best];
        route.push_back(best);
    }
}

TEST(GreedyRoute, MatchesNaivePlannerOnRandomInputs) {
    std::mt19937 rng(42);
    std::bernoulli_distribution occupied(0.12);
    std::uniform_real_distribution<double> visibility(0.0, 0.5);
    for (int trial = 0; trial < 8; ++trial) {
        std::vector<std::uint8_t> cells(30 * 30);
        for (auto& c : cells) c = occupied(rng) ? 1 : 0;
        const DrivableDistance distance(
            OccupancyGrid::from_cells({0.0, 0.0}, 0.25, 30, 30, std::move(cells)));
        std::uniform_real_distribution<double> coordinate(0.0, 7.25);
        std::vector<Eigen::Vector2d> xy;
        for (int base = 0; base < 15; ++base) {
            const Eigen::Vector2d p(coordinate(rng), coordinate(rng));
            for (int posture = 0; posture < 3; ++posture) xy.push_back(p);
        }
        Eigen::MatrixXd v(12, static_cast<int>(xy.size()));
        for (int e = 0; e < v.rows(); ++e) {
            for (int j = 0; j < v.cols(); ++j) {
                v(e, j) = visibility(rng) < 0.3 ? 0.0 : visibility(rng);
            }
        }
        const Eigen::Vector2d start(coordinate(rng), coordinate(rng));
        const RouteResult route =
            plan_greedy_route(v, xy, start, distance, {.budget = 12.0});
        EXPECT_EQ(viewpoints_of(route), naive_route(v, xy, start, distance, 12.0))
            << "trial " << trial;
        EXPECT_LE(route.budget_used, 12.0);
        // Deterministic.
        const RouteResult again =
            plan_greedy_route(v, xy, start, distance, {.budget = 12.0});
        EXPECT_EQ(viewpoints_of(again), viewpoints_of(route));
        EXPECT_EQ(again.budget_used, route.budget_used);
    }
}

}  // namespace
}  // namespace deltaseek
