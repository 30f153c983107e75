// The paper's greedy planner (docs/model.md §7, reference-pipeline §9
// plan_deviation_seeking): expected information per drivable metre.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "route/planner_common.h"
#include "route/planners.h"

namespace deltaseek {
namespace {

double binary_entropy_bits(double p) {
    return -p * std::log2(p) - (1.0 - p) * std::log2(1.0 - p);
}

class DeviationSeekingPlanner final : public Planner {
  public:
    DeviationSeekingPlanner() {
        const RouteOptions defaults;
        declare("prior", {defaults.prior, 0.0, 1.0, true, true});
        declare("min_gain", {defaults.min_gain, 0.0, 1e9});
        declare("min_step", {defaults.min_step, 0.0, 1e9, true});
        declare("v_min", {defaults.v_min, 0.0, 1.0});
        declare("v_span", {defaults.v_span, 0.0, 1.0, true});
    }

    std::string name() const override { return "deviation-seeking"; }

    PlanResult solve(const PlanningProblem& problem) const override {
        planning::check_problem(problem, true);
        const std::vector<int> rank = planning::tie_rank(
            problem, static_cast<int>(problem.viewpoint_site.size()), "viewpoints");
        const Eigen::MatrixXd& visibility = *problem.visibility;
        const int elements = static_cast<int>(visibility.rows());
        const int viewpoints = static_cast<int>(visibility.cols());
        const double min_gain = value("min_gain");
        const double min_step = value("min_step");

        // docs/model.md §7: r(e, v) = clip((V - 0.05) / 0.30, 0, 1).
        const Eigen::MatrixXd resolution =
            ((visibility.array() - value("v_min")) / value("v_span"))
                .cwiseMax(0.0)
                .cwiseMin(1.0);
        const double entropy = binary_entropy_bits(value("prior"));
        Eigen::VectorXd residual = Eigen::VectorXd::Ones(elements);
        Eigen::VectorXd weight =
            Eigen::VectorXd::Constant(elements, entropy);  // H * residual

        const std::vector<double> from_start = problem.costs->from_point(problem.start);
        std::shared_ptr<const std::vector<double>> here;  // costs from the current site
        RouteResult route;
        std::vector<std::uint8_t> visited(viewpoints, 0);
        while (true) {
            const std::vector<double>& step = here ? *here : from_start;
            int best = -1;
            double best_score = 0.0;
            double best_gain = 0.0;
            for (int v = 0; v < viewpoints; ++v) {
                const double s = step[problem.viewpoint_site[v]];
                if (visited[v] || !std::isfinite(s) ||
                    route.budget_used + s > problem.budget)
                    continue;
                // One plain loop for every column: equal columns give equal gains, so
                // the tie-break below sees them as ties.
                const double* r = resolution.col(v).data();
                double gain = 0.0;
                for (int e = 0; e < elements; ++e) gain += weight[e] * r[e];
                if (gain < min_gain) continue;
                const double score = gain / std::max(s, min_step);
                if (best < 0 || score > best_score ||
                    (score == best_score && rank[v] < rank[best])) {
                    best = v;
                    best_score = score;
                    best_gain = gain;
                }
            }
            if (best < 0) break;

            const double s = step[problem.viewpoint_site[best]];
            const double cumulative =
                route.stations.empty() ? 0.0 : route.stations.back().cumulative + s;
            route.stations.push_back({best, s, cumulative, best_gain});
            route.budget_used += s;
            visited[best] = 1;
            for (int e = 0; e < elements; ++e) {
                residual[e] *= 1.0 - resolution(e, best);
                weight[e] = entropy * residual[e];
            }
            here = problem.costs->from_site(problem.viewpoint_site[best]);
        }
        return planning::finish(problem, from_start, std::move(route));
    }
};

}  // namespace

std::unique_ptr<Planner> make_deviation_seeking_planner() {
    return std::make_unique<DeviationSeekingPlanner>();
}

}  // namespace deltaseek
