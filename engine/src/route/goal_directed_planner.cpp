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
        const planning::SiteProblem site = planning::site_problem(problem);
        const int sites = problem.costs->size();

        // The goal: the base with the largest cost from the start, the first in site
        // order (viewpoint-list order) on a tie; an unreachable base (infinite cost)
        // wins, and then every base passes the corridor test (inf <= inf).
        int goal = -1;
        for (int s = 0; s < sites; ++s) {
            if (site.members[s].empty()) continue;
            if (goal < 0 || site.from_start[s] > site.from_start[goal]) goal = s;
        }
        RouteResult route;
        PlanResult result;
        if (goal >= 0) {
            const double limit = value("detour") * site.from_start[goal];
            std::vector<int> corridor;
            for (int s = 0; s < sites; ++s) {
                if (site.members[s].empty()) continue;
                const double via =
                    site.from_start[s] + (*problem.costs->from_site(s))[goal];
                if (via <= limit) corridor.push_back(s);
            }
            std::stable_sort(corridor.begin(), corridor.end(), [&](int a, int b) {
                return site.from_start[a] < site.from_start[b] ||
                       (site.from_start[a] == site.from_start[b] &&
                        site.rank[a] < site.rank[b]);
            });
            std::shared_ptr<const std::vector<double>> here;
            for (const int s : corridor) {
                const double step = here ? (*here)[s] : site.from_start[s];
                if (!std::isfinite(step) || route.budget_used + step > problem.budget)
                    break;
                planning::visit_site(site.members[s], step, &route);
                here = problem.costs->from_site(s);
            }
        }
        result = planning::finish(problem, site.from_start, std::move(route));
        if (goal >= 0) result.info["goal_site"] = goal;
        return result;
    }
};

}  // namespace

std::unique_ptr<Planner> make_goal_directed_planner() {
    return std::make_unique<GoalDirectedPlanner>();
}

}  // namespace deltaseek
