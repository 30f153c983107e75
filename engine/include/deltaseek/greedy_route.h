#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/drivable_distance.h"

namespace deltaseek {

// Paper-mode defaults (docs/model.md §7).
struct RouteOptions {
    double budget = 25.0;    // metres of driving, the drive from the start included
    double min_gain = 1e-3;  // bits; a viewpoint below this is not eligible
    double min_step = 0.25;  // metres; floor of the step in gain / step
    double prior = 0.15;     // change prior per element; entropy H(prior) in bits
    double v_min = 0.05;     // resolution = clip((V - v_min) / v_span, 0, 1)
    double v_span = 0.30;
};

struct RouteStation {
    int viewpoint = -1;       // column of the visibility matrix
    double step = 0.0;        // drivable metres from the previous station (first: start)
    double cumulative = 0.0;  // drivable metres from the FIRST station (0 there)
    double gain = 0.0;        // bits of expected information when it was chosen
};

struct RouteResult {
    std::vector<RouteStation> stations;  // in visiting order
    double budget_used = 0.0;  // sum of steps, the drive from the start included
    // Viewpoints with no drivable distance from the start (no free cell within the
    // snap radius, or another connected component), ascending; never eligible.
    std::vector<int> unreachable_viewpoints;
};

// Open-loop greedy route over given visibility (docs/model.md §7); no kernel
// calls. visibility(e, v) is V in [0, 1] of nominal element e from viewpoint v;
// viewpoint_xy[v] is v's base position, world frame, metres (viewpoints sharing a
// base, e.g. arm postures, are a step of 0 apart).
//
// Every element starts with entropy H(prior) bits and residual 1; a viewpoint
// resolves element e by r(e, v) = clip((V - v_min) / v_span, 0, 1) and its gain is
// sum_e H * residual(e) * r(e, v) (summed in element order). Each round takes, among
// unvisited viewpoints with gain >= min_gain, a drivable step from the current base
// position, and budget_used + step <= budget, the largest gain / max(step, min_step);
// ties keep the lowest index (strict >). Then residual(e) *= 1 - r(e, v) and the
// robot moves there. It stops when no viewpoint is eligible; a start that cannot be
// located gives no stations. Deterministic. Fields come from `distance`'s cache,
// one per station. Thread-safe as DrivableDistance is.
//
// Throws std::invalid_argument when visibility.cols() != viewpoint_xy.size() (both
// sizes in the message), or for options with budget < 0, min_step <= 0,
// v_span <= 0 or prior outside (0, 1).
//
// This is the "deviation-seeking" planner of planner.h over the grid's travel costs,
// kept as a function for callers with a DrivableDistance at hand.
RouteResult plan_greedy_route(const Eigen::MatrixXd& visibility,
                              std::span<const Eigen::Vector2d> viewpoint_xy,
                              const Eigen::Vector2d& start,
                              const DrivableDistance& distance,
                              const RouteOptions& options = {});

}  // namespace deltaseek
