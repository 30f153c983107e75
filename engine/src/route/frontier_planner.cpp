// Frontier exploration (reference-pipeline §9 plan_frontier): the base that reveals the
// most unseen 1 m cells per metre, a cell revealed when its base is within 4.0 m of
// drivable distance. Nothing to do with visibility.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include "route/planner_common.h"
#include "route/planners.h"

namespace deltaseek {
namespace {

class FrontierPlanner final : public Planner {
  public:
    FrontierPlanner() {
        declare("sensor_range", {4.0, 0.0, 1e9});
        declare("cell", {1.0, 0.0, 1e9, true});
        declare("min_step", {0.25, 0.0, 1e9, true});
    }

    std::string name() const override { return "frontier"; }

    PlanResult solve(const PlanningProblem& problem) const override {
        const planning::SiteProblem site = planning::site_problem(problem);
        const int sites = problem.costs->size();
        const double range = value("sensor_range");
        const double min_step = value("min_step");
        const std::vector<int> cell_base = cell_bases(problem, site.members);

        RouteResult route;
        std::vector<char> visited(sites, 0);
        std::vector<char> seen(cell_base.size(), 0);
        int revealed_cells = 0;
        std::shared_ptr<const std::vector<double>> here;
        while (true) {
            const std::vector<double>& cost = here ? *here : site.from_start;
            int best = -1;
            double best_score = 0.0;
            std::vector<int> best_new;
            for (int s = 0; s < sites; ++s) {
                if (visited[s] || site.members[s].empty()) continue;
                const double step = cost[s];
                if (!std::isfinite(step) || route.budget_used + step > problem.budget)
                    continue;
                const std::vector<int> fresh =
                    revealed(problem, s, cell_base, seen, range);
                if (fresh.empty()) continue;
                const double score =
                    static_cast<double>(fresh.size()) / std::max(step, min_step);
                if (best < 0 || score > best_score ||
                    (score == best_score && site.rank[s] < site.rank[best])) {
                    best = s;
                    best_score = score;
                    best_new = fresh;
                }
            }
            if (best < 0) break;
            for (const int k : best_new) seen[k] = 1;
            revealed_cells += static_cast<int>(best_new.size());
            planning::visit_site(site.members[best], cost[best], &route);
            visited[best] = 1;
            here = problem.costs->from_site(best);
        }
        PlanResult result = planning::finish(problem, site.from_start, std::move(route));
        result.info["revealed_cells"] = revealed_cells;
        result.info["cells"] = static_cast<double>(cell_base.size());
        return result;
    }

  private:
    // The grid cells of the bases, (round(x / cell), round(y / cell)) half to even,
    // each with the base that stands for it: on a collision the later base in sorted
    // (x, y) order wins, as the reference's dict built over sorted bases.
    std::vector<int> cell_bases(const PlanningProblem& problem,
                                const std::vector<std::vector<int>>& members) const {
        const std::vector<Eigen::Vector2d>& xy = problem.costs->sites();
        std::vector<int> bases;
        for (int s = 0; s < problem.costs->size(); ++s)
            if (!members[s].empty()) bases.push_back(s);
        std::stable_sort(bases.begin(), bases.end(), [&](int a, int b) {
            return std::pair(xy[a].x(), xy[a].y()) < std::pair(xy[b].x(), xy[b].y());
        });
        const double cell = value("cell");
        std::map<std::pair<double, double>, int> cells;  // key -> base
        std::vector<std::pair<double, double>> order;    // keys by first insertion
        for (const int s : bases) {
            const std::pair key(std::nearbyint(xy[s].x() / cell),
                                std::nearbyint(xy[s].y() / cell));
            if (cells.find(key) == cells.end()) order.push_back(key);
            cells[key] = s;
        }
        std::vector<int> cell_base;
        for (const auto& key : order) cell_base.push_back(cells[key]);
        return cell_base;
    }

    // Cells not yet seen whose base is within `range` of travel from site `from`.
    static std::vector<int> revealed(const PlanningProblem& problem, int from,
                                     const std::vector<int>& cell_base,
                                     const std::vector<char>& seen, double range) {
        const std::vector<double>& cost = *problem.costs->from_site(from);
        std::vector<int> fresh;
        for (std::size_t k = 0; k < cell_base.size(); ++k)
            if (!seen[k] && cost[cell_base[k]] <= range)
                fresh.push_back(static_cast<int>(k));
        return fresh;
    }
};

}  // namespace

std::unique_ptr<Planner> make_frontier_planner() {
    return std::make_unique<FrontierPlanner>();
}

}  // namespace deltaseek
