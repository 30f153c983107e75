#include "deltaseek/path_statistics.h"

#include <omp.h>

#include <atomic>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace deltaseek {

PathStatistics path_statistics(std::span<const Eigen::Vector2d> positions,
                               const DrivableDistance& distance,
                               const PathStatisticsOptions& options) {
    if (options.threads < 1) {
        throw std::invalid_argument("path_statistics: threads must be at least 1, got " +
                                    std::to_string(options.threads));
    }
    PathStatistics stats;
    stats.resolution = distance.grid().resolution();
    stats.inflation = distance.grid().inflation();

    const std::size_t n = positions.size();
    const std::size_t sources = n > 1 ? n - 1 : 0;

    // Drivable distances, one slot per source i (targets i + 1 ...). Each slot is
    // written by one thread only; the gather below reads them in i-major order, so
    // the figures do not depend on the thread count or schedule.
    std::vector<std::vector<std::optional<double>>> drivable(sources);
    std::vector<std::exception_ptr> failure(sources);
    const long long count = static_cast<long long>(sources);
    const auto& progress = options.progress;
    std::atomic<long long> done{0};
    if (progress) progress(0, count);
        // Dynamic schedule: the fields cost the same, but the cache may hold some.
#pragma omp parallel for schedule(dynamic, 1) \
    num_threads(options.threads) if (options.threads > 1 && count > 1)
    for (long long s = 0; s < count; ++s) {
        const std::size_t i = static_cast<std::size_t>(s);
        try {
            drivable[i] = distance.distances_from(positions[i], positions.subspan(i + 1));
            // Thread 0 is the calling thread: the callback never runs on two threads,
            // and what it throws is rethrown below like a failed field.
            const long long finished = done.fetch_add(1, std::memory_order_relaxed) + 1;
            if (progress && omp_get_thread_num() == 0 && finished < count) {
                progress(finished, count);
            }
        } catch (...) {
            failure[i] = std::current_exception();
        }
    }
    if (progress && count > 0) progress(count, count);
    for (const std::exception_ptr& e : failure) {
        if (e) std::rethrow_exception(e);  // the lowest source's, as a serial run would
    }

    std::vector<double> ratios;
    ratios.reserve(n > 1 ? n * (n - 1) / 2 : 0);
    for (std::size_t i = 0; i < sources; ++i) {
        for (std::size_t k = 0; k < drivable[i].size(); ++k) {
            const std::size_t j = i + 1 + k;
            const double straight = (positions[i] - positions[j]).norm();
            if (straight == 0.0) {
                ++stats.coincident_pairs;
                continue;
            }
            if (!drivable[i][k]) {
                ++stats.unreachable_pairs;
                continue;
            }
            const double ratio = *drivable[i][k] / straight;
            if (ratios.empty() || ratio < stats.min_ratio) stats.min_ratio = ratio;
            if (ratios.empty() || ratio > stats.max_ratio) {
                stats.max_ratio = ratio;
                stats.max_pair_first = static_cast<int>(i);
                stats.max_pair_second = static_cast<int>(j);
            }
            ratios.push_back(ratio);
        }
        drivable[i] = {};  // release as we go
    }
    stats.pairs = static_cast<int>(ratios.size());
    if (ratios.empty()) return stats;

    double sum = 0.0;
    for (const double r : ratios) sum += r;
    stats.mean_ratio = sum / static_cast<double>(ratios.size());
    double squares = 0.0;
    for (const double r : ratios)
        squares += (r - stats.mean_ratio) * (r - stats.mean_ratio);
    stats.sd_ratio = std::sqrt(squares / static_cast<double>(ratios.size()));
    return stats;
}

}  // namespace deltaseek
