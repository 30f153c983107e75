#include "deltaseek/path_statistics.h"

#include <cmath>
#include <optional>
#include <vector>

namespace deltaseek {

PathStatistics path_statistics(std::span<const Eigen::Vector2d> positions,
                               const DrivableDistance& distance) {
    PathStatistics stats;
    stats.resolution = distance.grid().resolution();
    stats.inflation = distance.grid().inflation();

    std::vector<double> ratios;
    const std::size_t n = positions.size();
    ratios.reserve(n > 1 ? n * (n - 1) / 2 : 0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const std::vector<std::optional<double>> drivable =
            distance.distances_from(positions[i], positions.subspan(i + 1));
        for (std::size_t k = 0; k < drivable.size(); ++k) {
            const std::size_t j = i + 1 + k;
            const double straight = (positions[i] - positions[j]).norm();
            if (straight == 0.0) {
                ++stats.coincident_pairs;
                continue;
            }
            if (!drivable[k]) {
                ++stats.unreachable_pairs;
                continue;
            }
            const double ratio = *drivable[k] / straight;
            if (ratios.empty() || ratio < stats.min_ratio) stats.min_ratio = ratio;
            if (ratios.empty() || ratio > stats.max_ratio) {
                stats.max_ratio = ratio;
                stats.max_pair_first = static_cast<int>(i);
                stats.max_pair_second = static_cast<int>(j);
            }
            ratios.push_back(ratio);
        }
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
