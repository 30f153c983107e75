#pragma once

#include <memory>

#include "deltaseek/planner.h"

namespace deltaseek {

std::unique_ptr<Planner> make_deviation_seeking_planner();
std::unique_ptr<Planner> make_coverage_planner();
std::unique_ptr<Planner> make_frontier_planner();
std::unique_ptr<Planner> make_goal_directed_planner();

}  // namespace deltaseek
