#include "deltaseek/greedy_route.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace deltaseek {
namespace {

double binary_entropy_bits(double p) {
    return -p * std::log2(p) - (1.0 - p) * std::log2(1.0 - p);
}

void check_inputs(const Eigen::MatrixXd& visibility,
                  std::span<const Eigen::Vector2d> viewpoint_xy,
                  const RouteOptions& options) {
    if (static_cast<std::size_t>(visibility.cols()) != viewpoint_xy.size()) {
        throw std::invalid_argument("plan_greedy_route: visibility has " +
                                    std::to_string(visibility.cols()) +
                                    " viewpoint columns, viewpoint_xy has " +
                                    std::to_string(viewpoint_xy.size()) + " positions");
    }
    if (!visibility.allFinite()) {
        throw std::invalid_argument("plan_greedy_route: visibility is not finite");
    }
    if (!(options.budget >= 0.0) || !(options.min_step > 0.0) ||
        !(options.v_span > 0.0) || !(options.prior > 0.0 && options.prior < 1.0)) {
        throw std::invalid_argument(
            "plan_greedy_route: options need budget >= 0, min_step > 0, v_span > 0 and "
            "0 < prior < 1");
    }
}

}  // namespace

RouteResult plan_greedy_route(const Eigen::MatrixXd& visibility,
                              std::span<const Eigen::Vector2d> viewpoint_xy,
                              const Eigen::Vector2d& start,
                              const DrivableDistance& distance,
                              const RouteOptions& options) {
    check_inputs(visibility, viewpoint_xy, options);
    const int elements = static_cast<int>(visibility.rows());
    const int viewpoints = static_cast<int>(visibility.cols());
    RouteResult result;

    // docs/model.md §7: r(e, v) = clip((V - 0.05) / 0.30, 0, 1).
    const Eigen::MatrixXd resolution =
        ((visibility.array() - options.v_min) / options.v_span)
            .cwiseMax(0.0)
            .cwiseMin(1.0);
    const double entropy = binary_entropy_bits(options.prior);
    Eigen::VectorXd residual = Eigen::VectorXd::Ones(elements);
    Eigen::VectorXd weight =
        Eigen::VectorXd::Constant(elements, entropy);  // H * residual

    // Viewpoints are located once; each station then needs one distance field.
    std::vector<GridLocation> located;
    std::vector<int> located_viewpoint;
    located.reserve(viewpoints);
    located_viewpoint.reserve(viewpoints);
    for (int v = 0; v < viewpoints; ++v) {
        if (const std::optional<GridLocation> at = distance.locate(viewpoint_xy[v])) {
            located.push_back(*at);
            located_viewpoint.push_back(v);
        }
    }

    std::optional<GridLocation> current = distance.locate(start);
    if (!current) {
        for (int v = 0; v < viewpoints; ++v) result.unreachable_viewpoints.push_back(v);
        return result;
    }

    std::vector<std::uint8_t> visited(viewpoints, 0);
    std::vector<std::optional<double>> step(viewpoints);
    bool first_round = true;
    while (true) {
        std::fill(step.begin(), step.end(), std::nullopt);
        const std::vector<std::optional<double>> steps =
            distance.distances_from(*current, located);
        for (std::size_t k = 0; k < located.size(); ++k)
            step[located_viewpoint[k]] = steps[k];
        if (first_round) {
            for (int v = 0; v < viewpoints; ++v) {
                if (!step[v]) result.unreachable_viewpoints.push_back(v);
            }
            first_round = false;
        }

        int best = -1;
        double best_score = 0.0;
        double best_gain = 0.0;
        for (int v = 0; v < viewpoints; ++v) {
            if (visited[v] || !step[v] ||
                result.budget_used + *step[v] > options.budget) {
                continue;
            }
            // One plain loop for every column: equal columns give equal gains, so the
            // tie-break below sees them as ties.
            const double* r = resolution.col(v).data();
            double gain = 0.0;
            for (int e = 0; e < elements; ++e) gain += weight[e] * r[e];
            if (gain < options.min_gain) continue;
            const double score = gain / std::max(*step[v], options.min_step);
            if (best < 0 || score > best_score) {
                best = v;
                best_score = score;
                best_gain = gain;
            }
        }
        if (best < 0) break;

        const double s = *step[best];
        const double cumulative =
            result.stations.empty() ? 0.0 : result.stations.back().cumulative + s;
        result.stations.push_back({best, s, cumulative, best_gain});
        result.budget_used += s;
        visited[best] = 1;
        for (int e = 0; e < elements; ++e) {
            residual[e] *= 1.0 - resolution(e, best);
            weight[e] = entropy * residual[e];
        }
        current = distance.locate(viewpoint_xy[best]);
    }
    return result;
}

}  // namespace deltaseek
