#pragma once

#include <span>

#include <Eigen/Core>

#include "deltaseek/drivable_distance.h"

namespace deltaseek {

// Drivable over straight-line distance for all unordered pairs i < j of a list of
// positions (reference-model §6).
struct PathStatistics {
    int pairs = 0;              // pairs in the ratio figures below
    int unreachable_pairs = 0;  // drivable distance std::nullopt: left out
    int coincident_pairs = 0;   // straight line 0, ratio undefined: left out
    double mean_ratio = 0.0;    // 0 when pairs == 0, as are the next three
    double sd_ratio = 0.0;      // population SD: sqrt(sum (r - mean)^2 / pairs)
    double min_ratio = 0.0;
    double max_ratio = 0.0;
    int max_pair_first = -1;  // indices i < j of the first pair reaching max_ratio
    int max_pair_second = -1;
    double resolution = 0.0;  // of the grid used, metres
    double inflation = 0.0;   // of the grid used, metres
};

// Pairs are taken i-major (i = 0, 1, ...; j = i + 1, ...), one distance field per
// i, and summed in that order, so the figures are exact for a given input.
// Thread-safe as DrivableDistance is (the fields land in its cache).
PathStatistics path_statistics(std::span<const Eigen::Vector2d> positions,
                               const DrivableDistance& distance);

}  // namespace deltaseek
