#pragma once

#include <cmath>

#include <Eigen/Core>

#include "deltaseek/scene.h"

namespace deltaseek {

// Driving rules shared by candidate poses (docs/model.md §4) and the occupancy
// grid (§6).
inline constexpr double kBlockingMinTop = 0.2;     // slabs below are driven on
inline constexpr double kBlockingMaxBottom = 1.0;  // services above are driven under

// The shipped robot's (Husky A300) footprint half extents, metres, and the radius
// that inflates every obstacle: the footprint's corner, hypot(0.495, 0.349) =
// 0.6056616 m, computed, never the paper's rounded 0.606 (docs/model.md §4). Only the
// option structs' defaults: a run takes both from its robot file.
inline constexpr double kDefaultFootprintHalfX = 0.495;
inline constexpr double kDefaultFootprintHalfY = 0.349;
inline const double kDefaultInflation =
    std::hypot(kDefaultFootprintHalfX, kDefaultFootprintHalfY);

struct VerticalExtent {
    double bottom = 0.0;
    double top = 0.0;
};

// World-z extent of the element's box.
VerticalExtent vertical_extent(const Element& element);

// True when the element's box stands in the robot's way: top above 0.2 m and
// bottom below 1.0 m.
bool blocks_driving(const Element& element);

// True when xy lies inside the element's box projected to the floor (its own yaw
// rectangle) with both half extents grown by `inflation` metres.
bool is_in_inflated_footprint(const Element& element, const Eigen::Vector2d& xy,
                              double inflation);

// Axis-aligned half extents of the element's floor rectangle: |R_xy| * half_xy.
Eigen::Vector2d floor_half_extents_aabb(const Element& element);

}  // namespace deltaseek
