#pragma once

// What the four planners share: checks, tie ranks, a site's viewpoints, the statuses.
#include <vector>

#include "deltaseek/planner.h"

namespace deltaseek::planning {

// ArgumentError for an ill-formed problem (planner.h).
void check_problem(const PlanningProblem& problem, bool needs_visibility);
// problem.tie_rank checked as a permutation of `count` items, or 0..count-1 when empty.
std::vector<int> tie_rank(const PlanningProblem& problem, int count, const char* what);
// Per site, its viewpoints in index order.
std::vector<std::vector<int>> site_members(const PlanningProblem& problem);
// Appends every viewpoint of a site as a station: the first pays `step`, the others 0.
void visit_site(const std::vector<int>& members, double step, RouteResult* route);
// What the base-by-base planners (coverage, frontier, goal-directed) start from: the
// problem checked, tie ranks over the sites, each site's viewpoints, the start's costs.
struct SiteProblem {
    std::vector<int> rank;
    std::vector<std::vector<int>> members;
    std::vector<double> from_start;
};
SiteProblem site_problem(const PlanningProblem& problem);
// The status and unreachable viewpoints of a finished route.
PlanResult finish(const PlanningProblem& problem, const std::vector<double>& from_start,
                  RouteResult route);

}  // namespace deltaseek::planning
