#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "deltaseek/footprint.h"
#include "deltaseek/scene.h"

namespace deltaseek {

struct CandidateOptions {
    double spacing = 1.0;      // grid step, metres
    int yaws = 4;              // equally spaced headings; 4 gives 0, pi/2, pi, -pi/2
    double grid_margin = 1.0;  // grid spans element centres +- this
    double inflation = kDefaultInflation;       // robot circumscribed radius, metres
    std::optional<std::array<double, 4>> room;  // x0 y0 x1 y1, inclusive
    Eigen::Vector2d start_hint{0.0, 0.0};       // start = nearest position
    // More base poses than this are refused (InputError) before anything is built:
    // commands that hold data per pose keep the default; a tiled sweep, which holds
    // none, raises it.
    std::int64_t max_base_poses = 10'000'000;
};

struct BasePose {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    double yaw = 0.0;
    int position = 0;  // index into CandidateSet::positions
    int yaw_index = 0;
};

// Candidate base poses (docs/model.md §4), in the reference order: positions
// x-major then y, then yaw 0, pi/2, pi, -pi/2 (for 4 yaws). Base pose b is position
// b / yaws.size() at heading b % yaws.size(): generated on demand, never stored, so a
// dense grid costs 16 bytes per position, not 32 per base pose.
struct CandidateSet {
    Eigen::Vector2d grid_origin = Eigen::Vector2d::Zero();
    std::vector<Eigen::Vector2d> positions;
    std::vector<double> yaws;  // candidate_yaws(CandidateOptions::yaws)
    int start_position = -1;   // index into positions; -1 when none
    Eigen::Vector2d start() const;

    // positions.size() * yaws.size().
    std::int64_t base_pose_count() const;
    // Base pose b, 0 <= b < base_pose_count(); ArgumentError "base_pose: 240 is out of
    // range [0, 240)" otherwise.
    BasePose base_pose(std::int64_t b) const;
};
// The headings of `count` equally spaced yaws in the reference order and values:
// for 4, {0, 1.5707963, 3.1415927, -1.5707963}.
std::vector<double> candidate_yaws(int count);

// The rectangle the candidate grid spans: the element centres +- options.grid_margin
// (empty for a scene without elements). The grid starts at its lower corner.
Eigen::AlignedBox2d candidate_grid_extent(const Scene& nominal,
                                          const CandidateOptions& options);

CandidateSet generate_candidates(const Scene& nominal, const CandidateOptions& options);

}  // namespace deltaseek
