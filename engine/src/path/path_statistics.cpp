#include "deltaseek/path_statistics.h"

#include <omp.h>

#include <algorithm>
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

    // Drivable distances, one slot per source i (targets i + 1 ...), computed a block
    // of sources at a time: each slot is written by one thread only, and the gather
    // after each block reads them in i-major order, so the figures do not depend on
    // the thread count, the schedule or the block size. Only a block's slots live at
    // once (16 bytes per target), so the memory is the ratios' 8 bytes per pair plus
    // the distance cache, whatever the number of positions.
    const long long count = static_cast<long long>(sources);
    const long long block = std::max<long long>(
        4LL * options.threads,
        std::min<long long>(
            1024, 4'000'000 / static_cast<long long>(std::max<std::size_t>(n, 1))));
    std::vector<std::vector<std::optional<double>>> drivable(
        static_cast<std::size_t>(std::min(block, count)));
    std::vector<std::exception_ptr> failure(drivable.size());
    const auto& progress = options.progress;
    std::atomic<long long> done{0};
    if (progress) progress(0, count);

    std::vector<double> ratios;
    ratios.reserve(n > 1 ? n * (n - 1) / 2 : 0);
    for (long long first = 0; first < count; first += block) {
        const long long end = std::min(count, first + block);
        // Dynamic schedule: the fields cost the same, but the cache may hold some.
#pragma omp parallel for schedule(dynamic, 1) \
    num_threads(options.threads) if (options.threads > 1 && end - first > 1)
        for (long long s = first; s < end; ++s) {
            const std::size_t i = static_cast<std::size_t>(s);
            const std::size_t slot = static_cast<std::size_t>(s - first);
            try {
                drivable[slot] =
                    distance.distances_from(positions[i], positions.subspan(i + 1));
                // Thread 0 is the calling thread: the callback never runs on two
                // threads, and what it throws is rethrown below like a failed field.
                const long long finished =
                    done.fetch_add(1, std::memory_order_relaxed) + 1;
                if (progress && omp_get_thread_num() == 0 && finished < count) {
                    progress(finished, count);
                }
            } catch (...) {
                failure[slot] = std::current_exception();
            }
        }
        for (long long s = first; s < end; ++s) {
            // The lowest source's failure, as a serial run would.
            if (failure[static_cast<std::size_t>(s - first)])
                std::rethrow_exception(failure[static_cast<std::size_t>(s - first)]);
        }
        for (long long s = first; s < end; ++s) {
            const std::size_t i = static_cast<std::size_t>(s);
            std::vector<std::optional<double>>& row =
                drivable[static_cast<std::size_t>(s - first)];
            for (std::size_t k = 0; k < row.size(); ++k) {
                const std::size_t j = i + 1 + k;
                const double straight = (positions[i] - positions[j]).norm();
                if (straight == 0.0) {
                    ++stats.coincident_pairs;
                    continue;
                }
                if (!row[k]) {
                    ++stats.unreachable_pairs;
                    continue;
                }
                const double ratio = *row[k] / straight;
                if (ratios.empty() || ratio < stats.min_ratio) stats.min_ratio = ratio;
                if (ratios.empty() || ratio > stats.max_ratio) {
                    stats.max_ratio = ratio;
                    stats.max_pair_first = static_cast<int>(i);
                    stats.max_pair_second = static_cast<int>(j);
                }
                ratios.push_back(ratio);
            }
            row = {};  // release as we go
        }
    }
    if (progress && count > 0) progress(count, count);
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
