#include "deltaseek/planner.h"

#include <cmath>
#include <cstdio>

#include "deltaseek/error.h"
#include "route/planner_common.h"
#include "route/planners.h"

namespace deltaseek {
namespace {

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

const char* to_string(PlanStatus status) {
    switch (status) {
        case PlanStatus::kPlanned:
            return "planned";
        case PlanStatus::kStartUnreachable:
            return "start unreachable";
        case PlanStatus::kNothingAffordable:
            return "nothing affordable";
        case PlanStatus::kNothingToGain:
            return "nothing to gain";
    }
    return "unknown";
}

std::vector<std::string> Planner::parameter_names() const { return order_; }

double Planner::parameter(const std::string& name) const {
    const auto found = parameters_.find(name);
    if (found == parameters_.end()) {
        throw ArgumentError(name, "not a parameter of the " + this->name() + " planner");
    }
    return found->second.value;
}

void Planner::set_parameter(const std::string& name, double value) {
    const auto found = parameters_.find(name);
    if (found == parameters_.end()) {
        throw ArgumentError(name, "not a parameter of the " + this->name() + " planner");
    }
    Parameter& p = found->second;
    const bool above = p.open_min ? value > p.min : value >= p.min;
    const bool below = p.open_max ? value < p.max : value <= p.max;
    if (!std::isfinite(value) || !above || !below) {
        throw ArgumentError(name, std::string("must be in ") + (p.open_min ? "(" : "[") +
                                      number(p.min) + ", " + number(p.max) +
                                      (p.open_max ? ")" : "]"));
    }
    p.value = value;
}

void Planner::declare(const std::string& name, Parameter parameter) {
    parameters_[name] = parameter;
    order_.push_back(name);
}

const std::vector<std::string>& planner_names() {
    static const std::vector<std::string> names{"deviation-seeking", "coverage",
                                                "frontier", "goal-directed"};
    return names;
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
    if (name == "deviation-seeking") return make_deviation_seeking_planner();
    if (name == "coverage") return make_coverage_planner();
    if (name == "frontier") return make_frontier_planner();
    if (name == "goal-directed") return make_goal_directed_planner();
    std::string known;
    for (const std::string& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
    throw ArgumentError("planner", "unknown '" + name + "' (known: " + known + ")");
}

std::unique_ptr<Planner> make_planner(const std::string& name,
                                      const RouteOptions& route) {
    std::unique_ptr<Planner> planner = make_planner(name);
    if (name == "deviation-seeking") {
        planner->set_parameter("prior", route.prior);
        planner->set_parameter("min_gain", route.min_gain);
        planner->set_parameter("min_step", route.min_step);
        planner->set_parameter("v_min", route.v_min);
        planner->set_parameter("v_span", route.v_span);
    }
    return planner;
}

ViewpointSites viewpoint_sites(std::span<const Eigen::Vector2d> viewpoint_xy) {
    ViewpointSites result;
    for (const Eigen::Vector2d& xy : viewpoint_xy) {
        // Viewpoints of one base share its position exactly (postures, yaws); the last
        // site is the likeliest match, so search backwards.
        int site = -1;
        for (int s = static_cast<int>(result.sites.size()) - 1; s >= 0; --s) {
            if (result.sites[s] == xy) {
                site = s;
                break;
            }
        }
        if (site < 0) {
            site = static_cast<int>(result.sites.size());
            result.sites.push_back(xy);
        }
        result.viewpoint_site.push_back(site);
    }
    return result;
}

namespace planning {

void check_problem(const PlanningProblem& problem, bool needs_visibility) {
    if (problem.costs == nullptr) throw ArgumentError("costs", "missing");
    if (needs_visibility && problem.visibility == nullptr) {
        throw ArgumentError("visibility", "missing (this planner scores views)");
    }
    const auto viewpoints = problem.viewpoint_site.size();
    if (problem.visibility != nullptr) {
        if (static_cast<std::size_t>(problem.visibility->cols()) != viewpoints) {
            throw ArgumentError("visibility", std::to_string(problem.visibility->cols()) +
                                                  " columns for " +
                                                  std::to_string(viewpoints) +
                                                  " viewpoints");
        }
        if (!problem.visibility->allFinite()) {
            throw ArgumentError("visibility", "non-finite value");
        }
    }
    for (std::size_t v = 0; v < viewpoints; ++v) {
        const int site = problem.viewpoint_site[v];
        if (site < 0 || site >= problem.costs->size()) {
            throw ArgumentError("viewpoint_site", static_cast<std::int64_t>(v),
                                "no site " + std::to_string(site) + " (" +
                                    std::to_string(problem.costs->size()) + " sites)");
        }
    }
    if (!problem.start.allFinite())
        throw ArgumentError("start", "non-finite coordinates");
    if (!(problem.budget >= 0.0) || !std::isfinite(problem.budget)) {
        throw ArgumentError("budget", "must be a finite number >= 0");
    }
}

std::vector<int> tie_rank(const PlanningProblem& problem, int count, const char* what) {
    if (problem.tie_rank.empty()) {
        std::vector<int> rank(count);
        for (int i = 0; i < count; ++i) rank[i] = i;
        return rank;
    }
    std::vector<int> seen(count, 0);
    const bool permutation = static_cast<int>(problem.tie_rank.size()) == count && [&] {
        for (const int r : problem.tie_rank) {
            if (r < 0 || r >= count || seen[r]++) return false;
        }
        return true;
    }();
    if (!permutation) {
        throw ArgumentError("tie_rank", std::string("must be a permutation of the ") +
                                            std::to_string(count) + " " + what);
    }
    return problem.tie_rank;
}

std::vector<std::vector<int>> site_members(const PlanningProblem& problem) {
    std::vector<std::vector<int>> members(problem.costs->size());
    for (std::size_t v = 0; v < problem.viewpoint_site.size(); ++v)
        members[problem.viewpoint_site[v]].push_back(static_cast<int>(v));
    return members;
}

SiteProblem site_problem(const PlanningProblem& problem) {
    check_problem(problem, false);
    return {tie_rank(problem, problem.costs->size(), "sites"), site_members(problem),
            problem.costs->from_point(problem.start)};
}

void visit_site(const std::vector<int>& members, double step, RouteResult* route) {
    bool first = true;
    for (const int v : members) {
        const double s = first ? step : 0.0;
        const double cumulative =
            route->stations.empty() ? 0.0 : route->stations.back().cumulative + s;
        route->stations.push_back({v, s, cumulative, 0.0});
        first = false;
    }
    route->budget_used += step;
}

std::vector<int> unreachable_viewpoints(const PlanningProblem& problem,
                                        const std::vector<double>& from_start) {
    std::vector<int> unreachable;
    for (std::size_t v = 0; v < problem.viewpoint_site.size(); ++v) {
        if (!std::isfinite(from_start[problem.viewpoint_site[v]]))
            unreachable.push_back(static_cast<int>(v));
    }
    return unreachable;
}

PlanStatus empty_status(const PlanningProblem& problem,
                        const std::vector<double>& from_start) {
    bool reachable = false;
    for (const int site : problem.viewpoint_site) {
        if (!std::isfinite(from_start[site])) continue;
        reachable = true;
        if (from_start[site] <= problem.budget) return PlanStatus::kNothingToGain;
    }
    return reachable ? PlanStatus::kNothingAffordable : PlanStatus::kStartUnreachable;
}

PlanResult finish(const PlanningProblem& problem, const std::vector<double>& from_start,
                  RouteResult route) {
    PlanResult result;
    route.unreachable_viewpoints = unreachable_viewpoints(problem, from_start);
    result.status =
        route.stations.empty() ? empty_status(problem, from_start) : PlanStatus::kPlanned;
    result.route = std::move(route);
    return result;
}

}  // namespace planning
}  // namespace deltaseek
