#include "deltaseek/greedy_route.h"

#include "deltaseek/planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace deltaseek {
namespace {

void check_inputs(const Eigen::MatrixXd& visibility,
                  std::span<const Eigen::Vector2d> viewpoint_xy,
                  const RouteOptions& options) {
    if (static_cast<std::size_t>(visibility.cols()) != viewpoint_xy.size()) {
        throw std::invalid_argument("plan_greedy_route: visibility has " +
                                    std::to_string(visibility.cols()) +
                                    " viewpoint columns, viewpoint_xy has " +
                                    std::to_string(viewpoint_xy.size()) + " positions");
    }
    if (!visibility.allFinite()) {
        throw std::invalid_argument("plan_greedy_route: visibility is not finite");
    }
    if (!(options.budget >= 0.0) || !(options.min_step > 0.0) ||
        !(options.v_span > 0.0) || !(options.prior > 0.0 && options.prior < 1.0)) {
        throw std::invalid_argument(
            "plan_greedy_route: options need budget >= 0, min_step > 0, v_span > 0 and "
            "0 < prior < 1");
    }
}

}  // namespace

RouteResult plan_greedy_route(const Eigen::MatrixXd& visibility,
                              std::span<const Eigen::Vector2d> viewpoint_xy,
                              const Eigen::Vector2d& start,
                              const DrivableDistance& distance,
                              const RouteOptions& options) {
    check_inputs(visibility, viewpoint_xy, options);
    ViewpointSites sites = viewpoint_sites(viewpoint_xy);
    const TravelCosts costs = TravelCosts::grid(std::move(sites.sites), distance);
    const std::unique_ptr<Planner> planner = make_planner("deviation-seeking", options);
    PlanningProblem problem;
    problem.visibility = &visibility;
    problem.viewpoint_site = std::move(sites.viewpoint_site);
    problem.costs = &costs;
    problem.start = start;
    problem.budget = options.budget;
    return planner->solve(problem).route;
}

}  // namespace deltaseek
