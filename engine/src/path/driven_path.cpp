#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "deltaseek/drivable_distance.h"

namespace deltaseek {
namespace {

// The direction of segment i (points[i] to points[i + 1]), or of the nearest segment
// of positive length ahead of it, then behind it; 0 when there is none.
double segment_yaw(const std::vector<Eigen::Vector2d>& points, std::size_t i) {
    const std::size_t segments = points.size() - 1;
    for (std::size_t k = i; k < segments; ++k) {
        const Eigen::Vector2d d = points[k + 1] - points[k];
        if (d.x() != 0.0 || d.y() != 0.0) return std::atan2(d.y(), d.x());
    }
    for (std::size_t k = std::min(i, segments); k-- > 0;) {
        const Eigen::Vector2d d = points[k + 1] - points[k];
        if (d.x() != 0.0 || d.y() != 0.0) return std::atan2(d.y(), d.x());
    }
    return 0.0;
}

}  // namespace

double DrivenPath::geometric_length() const {
    double sum = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        sum += (points[i] - points[i - 1]).norm();
    return sum;
}

std::vector<PathSample> sample_path(const DrivenPath& path, double step) {
    if (!std::isfinite(step) || !(step > 0.0)) {
        throw std::invalid_argument("sample_path: step must be finite and > 0");
    }
    if (path.points.empty() || path.charged.size() != path.points.size()) {
        throw std::invalid_argument(
            "sample_path: a path needs points and one charged length per point");
    }
    const std::vector<Eigen::Vector2d>& points = path.points;
    const std::vector<double>& charged = path.charged;
    std::vector<PathSample> samples;
    if (points.size() == 1) {
        samples.push_back({points.front(), path.length, 0.0});
        return samples;
    }
    const std::size_t segments = points.size() - 1;
    // The last segment charged > 0, for the yaw at the end.
    std::size_t last_charged = segments - 1;
    while (last_charged > 0 && !(charged[last_charged + 1] > charged[last_charged]))
        --last_charged;

    std::size_t segment = 0;  // the first segment not yet passed
    for (std::size_t k = 0;; ++k) {
        const double s = static_cast<double>(k) * step;
        if (!(s < path.length)) break;
        if (k == 0) {
            // The start: points.front(), heading along the first charged segment.
            std::size_t first = 0;
            while (first + 1 < segments && !(charged[first + 1] > charged[first]))
                ++first;
            samples.push_back({points.front(), 0.0, segment_yaw(points, first)});
            continue;
        }
        // The segment charged > 0 with charged[i] <= s < charged[i + 1].
        while (segment < segments &&
               !(charged[segment] <= s && s < charged[segment + 1])) {
            ++segment;
        }
        if (segment == segments) break;  // s beyond the charged lengths (malformed)
        const double c0 = charged[segment];
        const double c1 = charged[segment + 1];
        const double t = (s - c0) / (c1 - c0);
        const Eigen::Vector2d xy =
            points[segment] + t * (points[segment + 1] - points[segment]);
        samples.push_back({xy, s, segment_yaw(points, segment)});
    }
    samples.push_back({points.back(), path.length, segment_yaw(points, last_charged)});
    return samples;
}

}  // namespace deltaseek
