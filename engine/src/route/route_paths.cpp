#include "deltaseek/route_paths.h"

#include <optional>
#include <stdexcept>
#include <string>

namespace deltaseek {

std::vector<DrivenPath> driven_legs(const RouteResult& route,
                                    std::span<const Eigen::Vector2d> viewpoint_xy,
                                    const Eigen::Vector2d& start,
                                    const DrivableDistance& distance) {
    std::vector<DrivenPath> legs;
    if (route.stations.empty()) return legs;
    legs.reserve(route.stations.size());
    std::optional<GridLocation> current = distance.locate(start);
    for (std::size_t s = 0; s < route.stations.size(); ++s) {
        const int v = route.stations[s].viewpoint;
        if (v < 0 || static_cast<std::size_t>(v) >= viewpoint_xy.size()) {
            throw std::invalid_argument(
                "driven_legs: station " + std::to_string(s) + " has viewpoint " +
                std::to_string(v) + ", outside the " +
                std::to_string(viewpoint_xy.size()) + " positions");
        }
        const std::optional<GridLocation> next = distance.locate(viewpoint_xy[v]);
        std::optional<DrivenPath> leg;
        if (current && next) leg = distance.path(*current, *next);
        if (!leg) {
            throw std::invalid_argument("driven_legs: no drivable path to station " +
                                        std::to_string(s));
        }
        legs.push_back(std::move(*leg));
        current = next;
    }
    return legs;
}

}  // namespace deltaseek
