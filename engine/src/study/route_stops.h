#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "deltaseek/study.h"

namespace deltaseek {

// The base position of a route station (a viewpoint: base pose x arm posture), or
// nothing when its indices are out of range.
inline std::optional<Eigen::Vector2d> station_xy(const StudyResult& result,
                                                 const RouteStation& station) {
    if (station.viewpoint < 0 ||
        station.viewpoint >= static_cast<int>(result.poses.viewpoints.size())) {
        return std::nullopt;
    }
    const int b = result.poses.viewpoints[station.viewpoint].base_pose;
    if (b < 0 || b >= static_cast<int>(result.poses.candidates.base_pose_count()))
        return std::nullopt;
    return result.poses.candidates.base_pose(b).xy;
}

// Stops: runs of consecutive stations at one base position (other headings or arm
// postures), as the room map numbers them.
inline int route_stop_count(const StudyResult& result, const RouteResult& route) {
    int stops = 0;
    std::optional<Eigen::Vector2d> previous;
    for (const RouteStation& station : route.stations) {
        const std::optional<Eigen::Vector2d> xy = station_xy(result, station);
        if (xy && (!previous || (*xy - *previous).norm() > 1e-9)) {
            ++stops;
            previous = xy;
        }
    }
    return stops;
}

// "11 stops, 75 viewpoints": what a route visits, in the words every report uses (a
// stop is where the base halts; a viewpoint, one camera pose taken there).
inline std::string stops_and_viewpoints(const StudyResult& result,
                                        const RouteResult& route) {
    const int stops = route_stop_count(result, route);
    const std::size_t viewpoints = route.stations.size();
    return std::to_string(stops) + (stops == 1 ? " stop, " : " stops, ") +
           std::to_string(viewpoints) + (viewpoints == 1 ? " viewpoint" : " viewpoints");
}

}  // namespace deltaseek
