#pragma once

#include <cstdint>
#include <functional>
#include <span>

#include <Eigen/Core>

#include "deltaseek/drivable_distance.h"

namespace deltaseek {

// Drivable over straight-line distance for all unordered pairs i < j of a list of
// positions (docs/model.md §6).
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

struct PathStatisticsOptions {
    // OpenMP threads over the source positions i (one distance field each). The
    // figures do not depend on it. Must be at least 1.
    int threads = 1;
    // Sources done so far and in all, for a progress display; unset for none. Called
    // with done == 0 first and done == total last, from the calling thread only (in a
    // parallel run, OpenMP thread 0 reports the shared count after each of its
    // sources). What it throws is rethrown; the figures do not depend on it.
    std::function<void(std::int64_t done, std::int64_t total)> progress = {};
};

// Pairs are taken i-major (i = 0, 1, ...; j = i + 1, ...), one distance field per
// i, and summed in that order, so the figures are exact for a given input, at any
// thread count: the fields are computed in parallel, each source into its own slot,
// and the figures are then gathered serially in i-major order.
// Thread-safe as DrivableDistance is (the fields land in its cache). Throws
// std::invalid_argument when options.threads < 1.
PathStatistics path_statistics(std::span<const Eigen::Vector2d> positions,
                               const DrivableDistance& distance,
                               const PathStatisticsOptions& options = {});

}  // namespace deltaseek
