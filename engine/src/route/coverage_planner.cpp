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
        const planning::SiteProblem site = planning::site_problem(problem);
        const int sites = problem.costs->size();
        std::shared_ptr<const std::vector<double>> here;

        RouteResult route;
        std::vector<char> visited(sites, 0);
        while (true) {
            const std::vector<double>& cost = here ? *here : site.from_start;
            int nearest = -1;
            for (int s = 0; s < sites; ++s) {
                if (visited[s] || site.members[s].empty()) continue;
                if (nearest < 0 || cost[s] < cost[nearest] ||
                    (cost[s] == cost[nearest] && site.rank[s] < site.rank[nearest])) {
                    nearest = s;
                }
            }
            // The nearest base does not fit (or none is reachable): stop, farther
            // bases are not tried.
            if (nearest < 0 || !std::isfinite(cost[nearest]) ||
                route.budget_used + cost[nearest] > problem.budget) {
                break;
            }
            planning::visit_site(site.members[nearest], cost[nearest], &route);
            visited[nearest] = 1;
            here = problem.costs->from_site(nearest);
        }
        return planning::finish(problem, site.from_start, std::move(route));
    }
};

}  // namespace

std::unique_ptr<Planner> make_coverage_planner() {
    return std::make_unique<CoveragePlanner>();
}

}  // namespace deltaseek
