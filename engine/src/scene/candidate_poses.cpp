#include "deltaseek/candidate_poses.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "deltaseek/error.h"
#include "deltaseek/footprint.h"

namespace deltaseek {
namespace {

// docs/model.md §4: grid bounds are inclusive within this tolerance.
constexpr double kGridTolerance = 1e-9;

// Bounds before allocation. Every grid point is tested against every blocking element
// and each free one costs 16 bytes: a 300 m x 300 m storey at 0.25 m has 1.4e6 grid
// points. Base poses cost nothing here (generated on demand); the commands that hold
// ~700 bytes per pose downstream (a camera pose per sensor and a count per target)
// keep CandidateOptions::max_base_poses at 1e7, under 8 GB.
constexpr double kMaxGridPoints = 1e7;

std::string short_number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

// The reference writes headings rounded to 1e-7 rad (1.5707963, 3.1415927).
double round_heading(double yaw) { return std::round(yaw * 1e7) / 1e7; }

bool in_room(const Eigen::Vector2d& p, const std::array<double, 4>& room) {
    return p.x() >= room[0] && p.x() <= room[2] && p.y() >= room[1] && p.y() <= room[3];
}

}  // namespace

Eigen::Vector2d CandidateSet::start() const {
    if (start_position < 0)
        return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    return positions[start_position];
}

std::int64_t CandidateSet::base_pose_count() const {
    return static_cast<std::int64_t>(positions.size()) *
           static_cast<std::int64_t>(yaws.size());
}

BasePose CandidateSet::base_pose(std::int64_t b) const {
    check_index("base_pose", b, base_pose_count());
    const auto headings = static_cast<std::int64_t>(yaws.size());
    const auto position = static_cast<int>(b / headings);
    const auto heading = static_cast<int>(b % headings);
    return {positions[static_cast<std::size_t>(position)],
            yaws[static_cast<std::size_t>(heading)], position, heading};
}

std::vector<double> candidate_yaws(int count) {
    if (count < 1) throw std::invalid_argument("candidate_yaws: count must be >= 1");
    std::vector<double> yaws;
    for (int k = 0; k < count; ++k) {
        double yaw = 2.0 * std::numbers::pi * k / count;
        if (yaw > std::numbers::pi + 1e-12) yaw -= 2.0 * std::numbers::pi;
        yaws.push_back(round_heading(yaw));
    }
    return yaws;
}

Eigen::AlignedBox2d candidate_grid_extent(const Scene& nominal,
                                          const CandidateOptions& options) {
    Eigen::AlignedBox2d extent;  // empty
    for (const Element& e : nominal.elements) extent.extend(e.pose.xyz.head<2>());
    if (!extent.isEmpty()) {
        extent.min().array() -= options.grid_margin;
        extent.max().array() += options.grid_margin;
    }
    return extent;
}

CandidateSet generate_candidates(const Scene& nominal, const CandidateOptions& options) {
    if (!(options.spacing > 0.0)) throw std::invalid_argument("spacing must be > 0");
    CandidateSet set;
    if (nominal.elements.empty()) return set;
    const Eigen::AlignedBox2d extent = candidate_grid_extent(nominal, options);
    const Eigen::Vector2d lo = extent.min();
    const Eigen::Vector2d hi = extent.max();
    set.grid_origin = lo;

    std::vector<const Element*> blocking;
    for (const Element& e : nominal.elements) {
        if (blocks_driving(e)) blocking.push_back(&e);
    }
    const double steps_x =
        std::floor((hi.x() - lo.x()) / options.spacing + kGridTolerance);
    const double steps_y =
        std::floor((hi.y() - lo.y()) / options.spacing + kGridTolerance);
    const std::string file = nominal.path.empty() ? std::string("scene") : nominal.path;
    if (!((steps_x + 1.0) * (steps_y + 1.0) <= kMaxGridPoints)) {
        throw InputError(file, "the candidate grid would have " +
                                   short_number((steps_x + 1.0) * (steps_y + 1.0)) +
                                   " positions (limit " + short_number(kMaxGridPoints) +
                                   "): the scene spans " + short_number(hi.x() - lo.x()) +
                                   " m x " + short_number(hi.y() - lo.y()) +
                                   " m at spacing " + short_number(options.spacing) +
                                   " m");
    }
    const int nx = static_cast<int>(steps_x);
    const int ny = static_cast<int>(steps_y);
    for (int i = 0; i <= nx; ++i) {
        for (int j = 0; j <= ny; ++j) {
            const Eigen::Vector2d p(lo.x() + i * options.spacing,
                                    lo.y() + j * options.spacing);
            const bool blocked =
                std::any_of(blocking.begin(), blocking.end(), [&](const Element* e) {
                    return is_in_inflated_footprint(*e, p, options.inflation);
                });
            if (blocked) continue;
            if (options.room && !in_room(p, *options.room)) continue;
            set.positions.push_back(p);
        }
    }

    const double poses = static_cast<double>(set.positions.size()) * options.yaws;
    if (poses > static_cast<double>(options.max_base_poses)) {
        throw InputError(
            file, "the candidate set would have " + short_number(poses) +
                      " poses (limit " +
                      short_number(static_cast<double>(options.max_base_poses)) +
                      "): " + std::to_string(set.positions.size()) + " positions x " +
                      std::to_string(options.yaws) + " headings");
    }
    set.yaws = candidate_yaws(options.yaws);

    double best = std::numeric_limits<double>::infinity();
    for (int p = 0; p < static_cast<int>(set.positions.size()); ++p) {
        const double d = (set.positions[p] - options.start_hint).norm();
        if (d < best) {  // strict: ties keep the first position in grid order
            best = d;
            set.start_position = p;
        }
    }
    return set;
}

}  // namespace deltaseek
