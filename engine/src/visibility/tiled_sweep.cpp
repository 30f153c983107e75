#include "deltaseek/tiled_sweep.h"
#include "deltaseek/kernels/assert.h"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <string>

#include <omp.h>

namespace deltaseek {

double BestVisibility::value() const {
    return total == 0 ? 0.0 : static_cast<double>(visible) / total;
}

bool BestVisibility::better_than(const BestVisibility& other) const {
    // A total of 0 is V = 0 = 0 / 1.
    const long long lhs = static_cast<long long>(visible) * std::max(other.total, 1);
    const long long rhs = static_cast<long long>(other.visible) * std::max(total, 1);
    return lhs > rhs;
}

bool BestVisibility::preferred_over(const BestVisibility& other) const {
    if (better_than(other)) return true;
    return !other.better_than(*this) && total > other.total;
}

namespace {

// Adds `next`'s counts and figures to `into` and keeps the preferred best: the same
// whatever the order of the parts, so threads may add tiles as they finish them.
void add_counts(SweepPart& into, const SweepPart& next) {
    DS_ASSERT(next.admissible.size() == into.admissible.size() &&
                  next.best.size() == into.best.size(),
              "parts of one sweep score the same changes");
    into.poses += next.poses;
    for (std::size_t c = 0; c < into.admissible.size(); ++c) {
        into.admissible[c] += next.admissible[c];
        if (next.best[c].preferred_over(into.best[c])) into.best[c] = next.best[c];
    }
    into.stats += next.stats;
}

}  // namespace

void SweepPart::append(const SweepPart& next) {
    if (next.sensor != sensor) {
        throw std::invalid_argument(std::string("SweepPart::append: a ") +
                                    to_string(next.sensor) + " part after a " +
                                    to_string(sensor) + " part");
    }
    if (next.admissible.size() != admissible.size() || next.best.size() != best.size()) {
        throw std::invalid_argument(
            "SweepPart::append: parts of different change counts");
    }
    if (next.first_base != end_base) {
        throw std::invalid_argument(
            "SweepPart::append: the next part starts at base pose " +
            std::to_string(next.first_base) + ", expected " + std::to_string(end_base));
    }
    end_base = next.end_base;
    add_counts(*this, next);
}

std::vector<double> SweepPart::best_values() const {
    std::vector<double> values;
    values.reserve(best.size());
    for (const BestVisibility& b : best) values.push_back(b.value());
    return values;
}

BaseRange range_of_share(std::int64_t bases, Share share) {
    if (share.count < 1 || share.index < 0 || share.index >= share.count || bases < 0) {
        throw std::invalid_argument(
            "range_of_share: share " + std::to_string(share.index) + " of " +
            std::to_string(share.count) + " of " + std::to_string(bases) + " base poses");
    }
    // The first bases % count shares have one more: no product that could overflow.
    const std::int64_t size = bases / share.count;
    const std::int64_t larger = bases % share.count;
    const auto bound = [&](std::int64_t index) {
        return size * index + std::min(index, larger);
    };
    return {bound(share.index), bound(share.index + 1)};
}

namespace {

// The part of one tile, from its exact counts.
SweepPart tile_part(Sensor sensor, std::int64_t first, std::int64_t end,
                    const EvidenceCounts& counts, const VisibilityStats& stats) {
    SweepPart part;
    part.sensor = sensor;
    part.first_base = first;
    part.end_base = end;
    part.poses = counts.poses();
    part.stats = stats;
    part.admissible.assign(static_cast<std::size_t>(counts.changes()), 0);
    part.best.assign(static_cast<std::size_t>(counts.changes()), {});
    for (int c = 0; c < counts.changes(); ++c) {
        std::int64_t admissible = 0;
        BestVisibility best;
        for (int p = 0; p < counts.poses(); ++p) {
            const int visible = counts.visible(c, p);
            const int total = counts.total(c, p);
            if (is_admissible_count(visible, total)) ++admissible;
            const BestVisibility here{visible, total};
            if (here.preferred_over(best)) best = here;
        }
        part.admissible[c] = admissible;
        part.best[c] = best;
    }
    return part;
}

}  // namespace

SweepPart sweep_tiled(const ChangeScorer& scorer, const Robot& robot,
                      const CandidateSet& candidates, Sensor sensor,
                      const CameraIntrinsics& intrinsics, std::int64_t first_base,
                      std::int64_t end_base, const TiledSweepOptions& options) {
    const auto bases = candidates.base_pose_count();
    if (first_base < 0 || end_base < first_base || end_base > bases) {
        throw std::invalid_argument("sweep_tiled: base pose range [" +
                                    std::to_string(first_base) + ", " +
                                    std::to_string(end_base) + ") is not within [0, " +
                                    std::to_string(bases) + ")");
    }
    if (options.tile_poses < 1) {
        throw std::invalid_argument("sweep_tiled: tile_poses must be at least 1, not " +
                                    std::to_string(options.tile_poses));
    }
    const std::int64_t per_base = sensor_poses_per_base(robot, sensor);
    const std::int64_t tile_bases = std::max<std::int64_t>(
        1, options.tile_poses / std::max<std::int64_t>(1, per_base));
    std::int64_t total = 0;
    if (__builtin_mul_overflow(end_base - first_base, per_base, &total)) {
        throw std::invalid_argument(
            "sweep_tiled: " + std::to_string(end_base - first_base) + " base poses x " +
            std::to_string(per_base) + " sensor poses each overflow a 64-bit count");
    }

    SweepPart result;
    result.sensor = sensor;
    result.first_base = first_base;
    result.end_base = first_base;
    result.admissible.assign(scorer.evidence().size(), 0);
    result.best.assign(scorer.evidence().size(), {});
    if (options.progress) options.progress(0, total);

    const std::int64_t tiles = (end_base - first_base + tile_bases - 1) / tile_bases;
    const int threads = std::max(1, options.threads);
    std::exception_ptr failure;
    bool failed = false;
    const auto fail = [&] {
#pragma omp critical(deltaseek_tiled_sweep_failure)
        if (!failure) failure = std::current_exception();
#pragma omp atomic write
        failed = true;
    };
    const auto stopped = [&] {
        bool value = false;
#pragma omp atomic read
        value = failed;
        return value;
    };
    // One tile: its poses, generated and traced here, and its part.
    const auto sweep_tile = [&](std::int64_t t, std::vector<Eigen::Isometry3d>& cameras,
                                std::vector<SensorPose>& poses, EvidenceCounts& counts) {
        const std::int64_t first = first_base + t * tile_bases;
        const std::int64_t end = std::min(end_base, first + tile_bases);
        DS_ASSERT(first_base <= first && first < end,
                  "a tile holds base poses of the range");
        sensor_poses(candidates, robot, sensor, first, end, poses);
        cameras.clear();
        for (const SensorPose& pose : poses) cameras.push_back(pose.world_from_camera);
        VisibilityStats stats;
        counts = scorer.score(cameras, intrinsics, &stats);
        return tile_part(sensor, first, end, counts, stats);
    };

    if (options.rows) {
        // Rows stream in tile order: the ordered block hands them out and appends the
        // parts one tile at a time, so at most about one tile per thread is held.
#pragma omp parallel num_threads(threads)
        {
            std::vector<Eigen::Isometry3d> cameras;
            std::vector<SensorPose> poses;
            EvidenceCounts counts;
#pragma omp for ordered schedule(static, 1)
            for (std::int64_t t = 0; t < tiles; ++t) {
                if (stopped()) continue;
                try {
                    const SweepPart part = sweep_tile(t, cameras, poses, counts);
#pragma omp ordered
                    if (!stopped()) {
                        try {
                            options.rows(poses, counts);
                            result.append(part);
                            if (options.progress) options.progress(result.poses, total);
                        } catch (...) {
                            fail();
                        }
                    }
                } catch (...) {
                    fail();
                }
            }
        }
    } else {
        // No rows: each thread adds the tiles it finishes to a part of its own and no
        // thread waits for another; the parts' sums and preferred bests do not depend
        // on which thread did which tile.
        std::vector<SweepPart> partial(static_cast<std::size_t>(threads), result);
        std::int64_t done = 0;
#pragma omp parallel num_threads(threads)
        {
            std::vector<Eigen::Isometry3d> cameras;
            std::vector<SensorPose> poses;
            EvidenceCounts counts;
            DS_ASSERT(omp_get_thread_num() < threads, "one part per thread of the team");
            SweepPart& mine = partial[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(dynamic, 1)
            for (std::int64_t t = 0; t < tiles; ++t) {
                if (stopped()) continue;
                try {
                    const SweepPart part = sweep_tile(t, cameras, poses, counts);
                    add_counts(mine, part);
                    if (options.progress) {
#pragma omp critical(deltaseek_tiled_sweep_progress)
                        {
                            // Nothing may leave a critical section by an exception.
                            done += part.poses;
                            try {
                                if (!stopped()) options.progress(done, total);
                            } catch (...) {
                                fail();
                            }
                        }
                    }
                } catch (...) {
                    fail();
                }
            }
        }
        if (!failure) {
            for (const SweepPart& part : partial) add_counts(result, part);
            result.end_base = end_base;
        }
    }
    if (failure) std::rethrow_exception(failure);
    return result;
}

SweepPart sweep_tiled(const ChangeScorer& scorer, const Robot& robot,
                      const CandidateSet& candidates, Sensor sensor,
                      const CameraIntrinsics& intrinsics,
                      const TiledSweepOptions& options) {
    return sweep_tiled(scorer, robot, candidates, sensor, intrinsics, 0,
                       candidates.base_pose_count(), options);
}

}  // namespace deltaseek
