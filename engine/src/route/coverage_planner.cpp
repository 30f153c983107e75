// Plain coverage (reference-pipeline §9 plan_coverage): the nearest unvisited base,
// every viewpoint there, until the next base does not fit the budget.
#include <cmath>

#include "route/planner_common.h"
#include "route/planners.h"

namespace deltaseek {
namespace {

class CoveragePlanner final : public Planner {
  public:
    std::string name() const override { return "coverage"; }

    PlanResult solve(const PlanningProblem& problem) const override {
        planning::check_problem(problem, false);
        const int sites = problem.costs->size();
        const std::vector<int> rank = planning::tie_rank(problem, sites, "sites");
        const std::vector<std::vector<int>> members = planning::site_members(problem);
        const std::vector<double> from_start = problem.costs->from_point(problem.start);
        std::shared_ptr<const std::vector<double>> here;

        RouteResult route;
        std::vector<char> visited(sites, 0);
        while (true) {
            const std::vector<double>& cost = here ? *here : from_start;
            int nearest = -1;
            for (int s = 0; s < sites; ++s) {
                if (visited[s] || members[s].empty()) continue;
                if (nearest < 0 || cost[s] < cost[nearest] ||
                    (cost[s] == cost[nearest] && rank[s] < rank[nearest])) {
                    nearest = s;
                }
            }
            // The nearest base does not fit (or none is reachable): stop, farther
            // bases are not tried.
            if (nearest < 0 || !std::isfinite(cost[nearest]) ||
                route.budget_used + cost[nearest] > problem.budget) {
                break;
            }
            planning::visit_site(members[nearest], cost[nearest], &route);
            visited[nearest] = 1;
            here = problem.costs->from_site(nearest);
        }
        return planning::finish(problem, from_start, std::move(route));
    }
};

}  // namespace

std::unique_ptr<Planner> make_coverage_planner() {
    return std::make_unique<CoveragePlanner>();
}

}  // namespace deltaseek
