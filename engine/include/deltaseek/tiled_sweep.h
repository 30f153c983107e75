#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/capability.h"
#include "deltaseek/change_scoring.h"
#include "deltaseek/robot.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/visibility_types.h"

namespace deltaseek {

// The best evidence of one change over some poses, as exact integers: the visible
// samples and the samples in all of the best target at the best pose. V is their
// ratio (0 when total is 0, before any pose or for a change with no target).
struct BestVisibility {
    int visible = 0;
    int total = 0;

    double value() const;
    // visible / total > other's, exactly (integer cross products; a total of 0 is V 0).
    bool better_than(const BestVisibility& other) const;
    // The best of two: the larger V, and of equal V the larger total. A total order on
    // distinct pairs, so the best of any poses does not depend on their order.
    bool preferred_over(const BestVisibility& other) const;
    bool operator==(const BestVisibility&) const = default;
};

// The exact result of sweeping one embodiment over base poses [first_base, end_base):
// per change the admissible poses and the best V, the sensor poses and kernel figures
// of that range. Everything is an integer, so parts of adjacent ranges merge exactly
// (append) into what one sweep over their union gives, whatever the tile size, the
// thread count or the process that computed each part.
struct SweepPart {
    Sensor sensor = Sensor::kChassis;
    std::int64_t first_base = 0;  // base poses covered: [first_base, end_base)
    std::int64_t end_base = 0;
    std::int64_t poses = 0;                // sensor poses in the range
    std::vector<std::int64_t> admissible;  // per change, scenario order
    std::vector<BestVisibility> best;      // per change, preferred_over the others
    VisibilityStats stats;                 // summed over the range

    // Extends this part by `next`, the part of the range just after it: counts and
    // figures add, each best is the preferred of the two. Throws
    // std::invalid_argument when the sensors or change counts differ or next does not
    // start at end_base (a gap or an overlap).
    void append(const SweepPart& next);
    // best[c].value(), per change.
    std::vector<double> best_values() const;
};

// One of `count` shares of a sweep (a --shard, an MPI rank), `index` from 0.
struct Share {
    int index = 0;
    int count = 1;
};

// Base poses [first, end).
struct BaseRange {
    std::int64_t first = 0;
    std::int64_t end = 0;
};

// The base poses of `share` of `bases`: contiguous, in order, sizes differing by at
// most one, so shares 0..count-1 cover [0, bases) exactly once. Throws
// std::invalid_argument unless 0 <= index < count and bases >= 0.
BaseRange range_of_share(std::int64_t bases, Share share);

// The rows of one tile: its sensor poses (columns of `counts`), in range order.
using SweepRows =
    std::function<void(std::span<const SensorPose> poses, const EvidenceCounts& counts)>;

struct TiledSweepOptions {
    // Sensor poses per tile (at least one base pose's worth): each tile is generated,
    // traced by one batch-shaped kernel call and counted, then dropped. Results do not
    // depend on it.
    std::int64_t tile_poses = 4096;
    // Threads (OpenMP), each sweeping whole tiles. Give the scorer a one-thread kernel
    // (VisibilityOptions::threads = 1): tiles, not the rays of one tile, are what runs in
    // parallel, and no team idles between small kernel calls. Results do not depend on
    // it.
    int threads = 1;
    // When set, called with every tile's poses and counts, in range order, one tile at a
    // time (from any of the threads, never two at once).
    SweepRows rows;
    // When set, called before the first tile (done == 0) and after each tile with the
    // poses done so far (done == total last), one call at a time, from any thread.
    SweepProgress progress;
};

// Sweeps `sensor` over base poses [first_base, end_base) of `candidates`, tile by tile:
// memory is O(tile x threads x changes + scene), never O(poses). An exception thrown by
// the scorer, rows or progress stops the sweep (no later tile is handed out) and is
// rethrown here. Throws std::invalid_argument for a range outside the base poses
// or tile_poses < 1, and what ChangeScorer::score throws.
SweepPart sweep_tiled(const ChangeScorer& scorer, const Robot& robot,
                      const CandidateSet& candidates, Sensor sensor,
                      const CameraIntrinsics& intrinsics, std::int64_t first_base,
                      std::int64_t end_base, const TiledSweepOptions& options = {});

// The same over every base pose.
SweepPart sweep_tiled(const ChangeScorer& scorer, const Robot& robot,
                      const CandidateSet& candidates, Sensor sensor,
                      const CameraIntrinsics& intrinsics,
                      const TiledSweepOptions& options = {});

}  // namespace deltaseek
