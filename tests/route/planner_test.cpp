// The four planners behind one interface (planner.h): the reference's planning tests
// (reference-pipeline §9, test_planning.py) and hand-built problems with known routes.
#include "deltaseek/planner.h"

#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "deltaseek/error.h"

namespace deltaseek {
namespace {

const double kEntropy = -0.15 * std::log2(0.15) - 0.85 * std::log2(0.85);

struct Line {
    std::vector<Eigen::Vector2d> xy;
    TravelCosts costs;
    ViewpointSites sites;
};

// Viewpoints at the given x on y = 0 (one per base), Euclidean travel.
Line line(std::initializer_list<double> xs) {
    std::vector<Eigen::Vector2d> xy;
    for (double x : xs) xy.emplace_back(x, 0.0);
    ViewpointSites sites = viewpoint_sites(xy);
    TravelCosts costs = TravelCosts::euclidean(sites.sites);
    return {xy, std::move(costs), std::move(sites)};
}

PlanningProblem problem(const Line& l, const Eigen::MatrixXd* v, double budget,
                        Eigen::Vector2d start = {0.0, 0.0}) {
    PlanningProblem p;
    p.visibility = v;
    p.viewpoint_site = l.sites.viewpoint_site;
    p.costs = &l.costs;
    p.start = start;
    p.budget = budget;
    return p;
}

std::vector<int> order(const PlanResult& result) {
    std::vector<int> out;
    for (const RouteStation& s : result.route.stations) out.push_back(s.viewpoint);
    return out;
}

TEST(Planners, NamesAndUnknownPlanner) {
    EXPECT_EQ(planner_names(), (std::vector<std::string>{"deviation-seeking", "coverage",
                                                         "frontier", "goal-directed"}));
    for (const std::string& name : planner_names())
        EXPECT_EQ(make_planner(name)->name(), name);
    try {
        make_planner("random");
        FAIL();
    } catch (const ArgumentError& e) {
        EXPECT_STREQ(e.what(),
                     "planner: unknown 'random' (known: deviation-seeking, coverage, "
                     "frontier, goal-directed)");
    }
}

TEST(Planners, ParametersByNameWithTheReferenceDefaults) {
    const auto greedy = make_planner("deviation-seeking");
    EXPECT_EQ(greedy->parameter("prior"), 0.15);
    EXPECT_EQ(greedy->parameter("min_gain"), 1e-3);
    EXPECT_EQ(greedy->parameter("min_step"), 0.25);
    EXPECT_EQ(greedy->parameter("v_min"), 0.05);
    EXPECT_EQ(greedy->parameter("v_span"), 0.30);
    EXPECT_EQ(make_planner("frontier")->parameter("sensor_range"), 4.0);
    EXPECT_EQ(make_planner("frontier")->parameter("cell"), 1.0);
    EXPECT_EQ(make_planner("goal-directed")->parameter("detour"), 1.15);
    EXPECT_TRUE(make_planner("coverage")->parameter_names().empty());
    try {
        greedy->set_parameter("prior", 1.0);
        FAIL();
    } catch (const ArgumentError& e) {
        EXPECT_STREQ(e.what(), "prior: must be in (0, 1)");
    }
    EXPECT_THROW(greedy->set_parameter("detour", 2.0), ArgumentError);
    greedy->set_parameter("prior", 0.5);
    EXPECT_EQ(greedy->parameter("prior"), 0.5);
}

TEST(Planners, EuclideanCostIsFive) {
    const TravelCosts costs = TravelCosts::euclidean({{3.0, 4.0}});
    EXPECT_EQ(costs.from_point({0.0, 0.0})[0], 5.0);
}

// test_planning.py: the resolution ramp r(0) = 0, r(0.04) = 0, r(0.5) = 1, r(0.2) = 0.5,
// seen through the gain of the one viewpoint each V gives.
TEST(Planners, ResolutionRamp) {
    const Line l = line({1.0});
    for (const auto& [v, r] : std::vector<std::pair<double, double>>{
             {0.0, 0.0}, {0.04, 0.0}, {0.5, 1.0}, {0.2, 0.5}}) {
        const Eigen::MatrixXd m = Eigen::MatrixXd::Constant(1, 1, v);
        const PlanResult result =
            make_planner("deviation-seeking")->solve(problem(l, &m, 50));
        if (r == 0.0) {
            EXPECT_EQ(result.status, PlanStatus::kNothingToGain) << v;
        } else {
            ASSERT_EQ(result.route.stations.size(), 1u) << v;
            EXPECT_NEAR(result.route.stations[0].gain, kEntropy * r, 1e-12) << v;
        }
    }
}

// test_planning.py: Belief(2) with fractions [1, 0]: the gain falls to 0 after the
// update, so a second identical view is not taken.
TEST(Planners, AResolvedElementGivesNoMoreGain) {
    const Line l = line({1.0, 2.0});
    Eigen::MatrixXd v(2, 2);
    v << 1.0, 1.0, 0.0, 0.0;
    const PlanResult result =
        make_planner("deviation-seeking")->solve(problem(l, &v, 50));
    EXPECT_EQ(order(result), std::vector<int>{0});
}

// test_planning.py: viewpoints at (1, 0) and (1.2, 0) with rows [1, 0] and [1, 1],
// budget 50: the first pick is index 1.
TEST(Planners, FirstPickIsTheRicherView) {
    const Line l = line({1.0, 1.2});
    Eigen::MatrixXd v(2, 2);  // elements x viewpoints
    v << 1.0, 1.0, 0.0, 1.0;
    const PlanResult result =
        make_planner("deviation-seeking")->solve(problem(l, &v, 50));
    ASSERT_FALSE(result.route.stations.empty());
    EXPECT_EQ(result.route.stations[0].viewpoint, 1);
}

// test_planning.py: 20 viewpoints at x = 0, 2, ..., 38, an all-ones matrix over 3
// elements, budget 10: deviation-seeking, coverage and goal-directed stay within 10.
TEST(Planners, EveryPlannerKeepsTheBudget) {
    Line l =
        line({0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32, 34, 36, 38});
    const Eigen::MatrixXd v = Eigen::MatrixXd::Ones(3, 20);
    for (const std::string& name : planner_names()) {
        const PlanResult result = make_planner(name)->solve(problem(l, &v, 10));
        EXPECT_LE(result.route.budget_used, 10.0) << name;
        EXPECT_EQ(result.status, PlanStatus::kPlanned) << name;
    }
    // Coverage walks the line: 0, 2, ..., 10 (six bases, 10 m).
    EXPECT_EQ(order(make_planner("coverage")->solve(problem(l, &v, 10))),
              (std::vector<int>{0, 1, 2, 3, 4, 5}));
    // Goal-directed: the goal is x = 38; every base lies on the way, in order.
    const PlanResult goal = make_planner("goal-directed")->solve(problem(l, &v, 10));
    EXPECT_EQ(goal.info.at("goal_site"), 19.0);
    EXPECT_EQ(order(goal), (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

// test_planning.py: budget 0 with viewpoints at x = 5 and 9: no route.
TEST(Planners, ZeroBudgetGivesNothingAffordable) {
    const Line l = line({5.0, 9.0});
    const Eigen::MatrixXd v = Eigen::MatrixXd::Ones(1, 2);
    for (const std::string& name : planner_names()) {
        const PlanResult result = make_planner(name)->solve(problem(l, &v, 0.0));
        EXPECT_TRUE(result.route.stations.empty()) << name;
        EXPECT_EQ(result.status, PlanStatus::kNothingAffordable) << name;
    }
}

TEST(Planners, AStartOffTheGridIsUnreachable) {
    const DrivableDistance distance(OccupancyGrid::from_cells(
        {0.0, 0.0}, 0.5, 4, 4, std::vector<std::uint8_t>(16, 0)));
    const std::vector<Eigen::Vector2d> xy{{0.5, 0.5}, {1.0, 1.0}};
    ViewpointSites sites = viewpoint_sites(xy);
    const TravelCosts costs = TravelCosts::grid(sites.sites, distance);
    const Eigen::MatrixXd v = Eigen::MatrixXd::Ones(1, 2);
    PlanningProblem p;
    p.visibility = &v;
    p.viewpoint_site = sites.viewpoint_site;
    p.costs = &costs;
    p.start = {50.0, 50.0};
    p.budget = 10.0;
    for (const std::string& name : planner_names()) {
        const PlanResult result = make_planner(name)->solve(p);
        EXPECT_EQ(result.status, PlanStatus::kStartUnreachable) << name;
        EXPECT_EQ(result.route.unreachable_viewpoints, (std::vector<int>{0, 1})) << name;
    }
}

// Viewpoints sharing a base are one site; coverage visits all of a base's viewpoints
// with the step paid once.
TEST(Planners, ViewpointsOfOneBaseAreOneSite) {
    const std::vector<Eigen::Vector2d> xy{{1, 0}, {1, 0}, {3, 0}, {3, 0}, {1, 0}};
    const ViewpointSites sites = viewpoint_sites(xy);
    EXPECT_EQ(sites.sites.size(), 2u);
    EXPECT_EQ(sites.viewpoint_site, (std::vector<int>{0, 0, 1, 1, 0}));
    const TravelCosts costs = TravelCosts::euclidean(sites.sites);
    PlanningProblem p;
    p.viewpoint_site = sites.viewpoint_site;
    p.costs = &costs;
    p.budget = 10.0;
    const PlanResult result = make_planner("coverage")->solve(p);
    EXPECT_EQ(order(result), (std::vector<int>{0, 1, 4, 2, 3}));
    EXPECT_EQ(result.route.stations[0].step, 1.0);
    EXPECT_EQ(result.route.stations[1].step, 0.0);
    EXPECT_EQ(result.route.stations[3].step, 2.0);
    EXPECT_EQ(result.route.budget_used, 3.0);
}

// Two bases equidistant from the start: the lower index wins, or the lower tie rank.
TEST(Planners, TiesGoToTheLowestIndexOrRank) {
    const std::vector<Eigen::Vector2d> xy{{-2, 0}, {2, 0}};
    const ViewpointSites sites = viewpoint_sites(xy);
    const TravelCosts costs = TravelCosts::euclidean(sites.sites);
    const Eigen::MatrixXd v = Eigen::MatrixXd::Ones(1, 2);
    PlanningProblem p;
    p.visibility = &v;
    p.viewpoint_site = sites.viewpoint_site;
    p.costs = &costs;
    p.budget = 2.0;
    for (const std::string& name : planner_names()) {
        if (name == "goal-directed") continue;  // its goal is the first farthest base
        EXPECT_EQ(order(make_planner(name)->solve(p)), std::vector<int>{0}) << name;
        p.tie_rank = {1, 0};
        EXPECT_EQ(order(make_planner(name)->solve(p)), std::vector<int>{1}) << name;
        p.tie_rank = {0, 0};
        EXPECT_THROW(make_planner(name)->solve(p), ArgumentError) << name;
        p.tie_rank.clear();
    }
}

// Frontier: 1 m cells revealed within 4 m of travel. From x = 0, bases at 0..9 on a line:
// the base at 0 reveals cells 0..4 (5 cells, step floored at 0.25), then the base at 5
// reveals 5..9 for a step of 5 (score 1) against the base at 1 with one new cell (5)
// for a step of 1 (score 1): the tie keeps the lower index, 1. Then 2 (cell 6), ...
TEST(Planners, FrontierRevealsCellsPerMetre) {
    const Line l = line({0, 1, 2, 3, 4, 5, 6, 7, 8, 9});
    const PlanResult result = make_planner("frontier")->solve(problem(l, nullptr, 100));
    EXPECT_EQ(order(result), (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(result.info.at("revealed_cells"), 10.0);
    EXPECT_EQ(result.info.at("cells"), 10.0);
    EXPECT_EQ(result.route.budget_used, 5.0);
}

TEST(Planners, IllFormedProblemsAreArgumentErrors) {
    const Line l = line({1.0, 2.0});
    const Eigen::MatrixXd wrong = Eigen::MatrixXd::Ones(1, 3);
    EXPECT_THROW(make_planner("deviation-seeking")->solve(problem(l, nullptr, 5)),
                 ArgumentError);
    EXPECT_THROW(make_planner("deviation-seeking")->solve(problem(l, &wrong, 5)),
                 ArgumentError);
    EXPECT_THROW(make_planner("coverage")->solve(problem(l, nullptr, -1)), ArgumentError);
    PlanningProblem p = problem(l, nullptr, 5);
    p.viewpoint_site[1] = 7;
    try {
        make_planner("coverage")->solve(p);
        FAIL();
    } catch (const ArgumentError& e) {
        EXPECT_STREQ(e.what(), "viewpoint_site[1]: no site 7 (2 sites)");
    }
}

}  // namespace
}  // namespace deltaseek
