#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/drivable_distance.h"
#include "deltaseek/greedy_route.h"

namespace deltaseek {

// The driven path of every leg of a route (docs/paths.md, "The driven path"): leg 0
// from `start` to the first station's base position, leg i from station i - 1 to
// station i, each distance.path(located from, located to) with the same locations
// the planner used, so legs[i].length == route.stations[i].step exactly. `start`,
// `viewpoint_xy` and `distance` must be those plan_greedy_route was given. Leg i
// of a station at the previous base position is [xy, xy], length 0.
//
// Throws std::invalid_argument when a station's viewpoint is outside viewpoint_xy,
// or a leg has no drivable path (not a route of these inputs).
std::vector<DrivenPath> driven_legs(const RouteResult& route,
                                    std::span<const Eigen::Vector2d> viewpoint_xy,
                                    const Eigen::Vector2d& start,
                                    const DrivableDistance& distance);

}  // namespace deltaseek
