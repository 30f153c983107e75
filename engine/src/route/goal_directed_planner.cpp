// Goal-directed (reference-pipeline §9 plan_goal_directed): drive towards the base
// farthest from the start, through the bases within a detour factor of the way.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "route/planner_common.h"
#include "route/planners.h"

namespace deltaseek {
namespace {

class GoalDirectedPlanner final : public Planner {
  public:
    GoalDirectedPlanner() { declare("detour", {1.15, 1.0, 1e9}); }

    std::string name() const override { return "goal-directed"; }

    PlanResult solve(const PlanningProblem& problem) const override {
        planning::check_problem(problem, false);
        const int sites = problem.costs->size();
        const std::vector<int> rank = planning::tie_rank(problem, sites, "sites");
        const std::vector<std::vector<int>> members = planning::site_members(problem);
        const std::vector<double> from_start = problem.costs->from_point(problem.start);

        // The goal: the base with the largest cost from the start, the first in site
        // order (viewpoint-list order) on a tie; an unreachable base (infinite cost)
        // wins, and then every base passes the corridor test (inf <= inf).
        int goal = -1;
        for (int s = 0; s < sites; ++s) {
            if (members[s].empty()) continue;
            if (goal < 0 || from_start[s] > from_start[goal]) goal = s;
        }
        RouteResult route;
        PlanResult result;
        if (goal >= 0) {
            const double limit = value("detour") * from_start[goal];
            std::vector<int> corridor;
            for (int s = 0; s < sites; ++s) {
                if (members[s].empty()) continue;
                const double via = from_start[s] + (*problem.costs->from_site(s))[goal];
                if (via <= limit) corridor.push_back(s);
            }
            std::stable_sort(corridor.begin(), corridor.end(), [&](int a, int b) {
                return from_start[a] < from_start[b] ||
                       (from_start[a] == from_start[b] && rank[a] < rank[b]);
            });
            std::shared_ptr<const std::vector<double>> here;
            for (const int s : corridor) {
                const double step = here ? (*here)[s] : from_start[s];
                if (!std::isfinite(step) || route.budget_used + step > problem.budget)
                    break;
                planning::visit_site(members[s], step, &route);
                here = problem.costs->from_site(s);
            }
        }
        result = planning::finish(problem, from_start, std::move(route));
        if (goal >= 0) result.info["goal_site"] = goal;
        return result;
    }
};

}  // namespace

std::unique_ptr<Planner> make_goal_directed_planner() {
    return std::make_unique<GoalDirectedPlanner>();
}

}  // namespace deltaseek
