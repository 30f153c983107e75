// The tiled sweep: the same exact counts, best V and kernel figures as the
// materialised sweep, at any tile size and thread count, and parts that merge exactly.
#include "deltaseek/tiled_sweep.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <deltaseek/deltaseek.h>

#include "io/atomic_file.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

struct HallB {
    SceneBundle scene = load_scene_folder(test::hall_b_dir());
    Robot robot = load_robot(test::robot_path());
    CandidateSet candidates(double spacing, int yaws = 4) const {
        CandidateOptions options;
        options.spacing = spacing;
        options.yaws = yaws;
        options.room = scene.defaults.room;
        options.start_hint = *scene.defaults.start;
        options.inflation = robot.circumscribed_radius;
        return generate_candidates(scene.nominal, options);
    }
};

const HallB& hall_b() {
    static const HallB h;
    return h;
}

void expect_same(const SweepPart& tiled, const Capability& whole) {
    EXPECT_EQ(tiled.sensor, whole.sensor);
    EXPECT_EQ(tiled.poses, static_cast<std::int64_t>(whole.poses.size()));
    ASSERT_EQ(tiled.admissible.size(), whole.admissible_counts.size());
    for (std::size_t c = 0; c < tiled.admissible.size(); ++c) {
        EXPECT_EQ(tiled.admissible[c], whole.admissible_counts[c]) << c;
    }
    // Bit for bit: the double of the exact best is the best of the doubles.
    EXPECT_EQ(tiled.best_values(), whole.best);
    EXPECT_EQ(tiled.stats.rays, whole.stats.rays);
    EXPECT_EQ(tiled.stats.candidate_samples, whole.stats.candidate_samples);
    EXPECT_EQ(tiled.stats.surviving_samples, whole.stats.surviving_samples);
    EXPECT_EQ(tiled.stats.rejected_targets, whole.stats.rejected_targets);
}

TEST(TiledSweep, MatchesTheMaterialisedSweepAtAnyTileAndThreadCount) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(0.5);
    for (const int threads : {1, 2}) {
        const ChangeScorer scorer(h.scene, {VisibilityBackend::kEmbree, threads});
        for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
            const Capability whole = sweep_capability(
                h.scene, h.robot, candidates, sensor, scorer.engine(), h.robot.camera);
            ASSERT_GT(whole.poses.size(), 900u);
            for (const std::int64_t tile : {1, 7, 333, 4096}) {
                // Kernel threads, and tile threads: each adds to a part of its own.
                for (const int tile_threads : {1, 2, 3}) {
                    TiledSweepOptions options;
                    options.tile_poses = tile;
                    options.threads = tile_threads;
                    SCOPED_TRACE(std::string(to_string(sensor)) + " tile " +
                                 std::to_string(tile) + " threads " +
                                 std::to_string(threads) + " tile threads " +
                                 std::to_string(tile_threads));
                    const SweepPart part = sweep_tiled(scorer, h.robot, candidates,
                                                       sensor, h.robot.camera, options);
                    EXPECT_EQ(part.first_base, 0);
                    EXPECT_EQ(part.end_base, candidates.base_pose_count());
                    expect_same(part, whole);
                }
            }
        }
    }
}

TEST(TiledSweep, ThePaperCountsAtTheDefaultGrid) {
    const HallB& h = hall_b();
    const ChangeScorer scorer(h.scene);
    const SweepPart part =
        sweep_tiled(scorer, h.robot, h.candidates(1.0), Sensor::kChassis, h.robot.camera);
    EXPECT_EQ(part.poses, 240);
    EXPECT_EQ(part.admissible, (std::vector<std::int64_t>{30, 23, 0, 0, 10, 14, 16, 29}));
    // T1's best: 18 of its 54 samples.
    EXPECT_EQ(part.best[0], (BestVisibility{18, 54}));
}

TEST(TiledSweep, PartsOfAdjacentRangesAppendToTheWhole) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(0.5);
    const ChangeScorer scorer(h.scene);
    const auto bases = candidates.base_pose_count();
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        const SweepPart whole =
            sweep_tiled(scorer, h.robot, candidates, sensor, h.robot.camera);
        // Uneven cuts, one of them empty.
        const std::vector<std::int64_t> cuts{0, 1, 1, bases / 3, bases - 5, bases};
        SweepPart merged = sweep_tiled(scorer, h.robot, candidates, sensor,
                                       h.robot.camera, cuts[0], cuts[1]);
        for (std::size_t i = 1; i + 1 < cuts.size(); ++i) {
            merged.append(sweep_tiled(scorer, h.robot, candidates, sensor, h.robot.camera,
                                      cuts[i], cuts[i + 1]));
        }
        EXPECT_EQ(merged.first_base, 0);
        EXPECT_EQ(merged.end_base, bases);
        EXPECT_EQ(merged.poses, whole.poses);
        EXPECT_EQ(merged.admissible, whole.admissible);
        EXPECT_EQ(merged.best, whole.best);
        EXPECT_EQ(merged.stats.rays, whole.stats.rays);
    }
}

TEST(TiledSweep, AppendRefusesAGapAnOverlapOrAnotherSensor) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(1.0);
    const ChangeScorer scorer(h.scene);
    const auto part = [&](Sensor sensor, std::int64_t first, std::int64_t end) {
        return sweep_tiled(scorer, h.robot, candidates, sensor, h.robot.camera, first,
                           end);
    };
    SweepPart a = part(Sensor::kChassis, 0, 10);
    try {
        a.append(part(Sensor::kChassis, 11, 20));
        FAIL() << "a gap";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(
            e.what(),
            "SweepPart::append: the next part starts at base pose 11, expected 10");
    }
    EXPECT_THROW(a.append(part(Sensor::kChassis, 9, 20)), std::invalid_argument);
    try {
        a.append(part(Sensor::kWrist, 10, 20));
        FAIL() << "another sensor";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "SweepPart::append: a wrist part after a chassis part");
    }
    // Refused appends leave the part as it was.
    EXPECT_EQ(a.end_base, 10);
    EXPECT_EQ(a.poses, 10);
}

TEST(TiledSweep, RefusesARangeOutsideTheBasePosesOrAnEmptyTile) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(1.0);
    const ChangeScorer scorer(h.scene);
    try {
        sweep_tiled(scorer, h.robot, candidates, Sensor::kChassis, h.robot.camera, 0,
                    241);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(),
                     "sweep_tiled: base pose range [0, 241) is not within [0, 240)");
    }
    EXPECT_THROW(
        sweep_tiled(scorer, h.robot, candidates, Sensor::kChassis, h.robot.camera, 5, 4),
        std::invalid_argument);
    TiledSweepOptions options;
    options.tile_poses = 0;
    EXPECT_THROW(sweep_tiled(scorer, h.robot, candidates, Sensor::kChassis,
                             h.robot.camera, options),
                 std::invalid_argument);
}

TEST(TiledSweep, StreamedRowsAreTheMatrix) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(1.0);
    const ChangeScorer scorer(h.scene);
    std::vector<Capability> whole;
    std::string streamed = visibility_matrix_header(h.scene.scenario);
    std::vector<std::int64_t> tile_sizes;
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        whole.push_back(sweep_capability(h.scene, h.robot, candidates, sensor,
                                         scorer.engine(), h.robot.camera));
        TiledSweepOptions options;
        options.tile_poses = 100;
        options.threads = 2;
        options.rows = [&](std::span<const SensorPose> poses,
                           const EvidenceCounts& counts) {
            EXPECT_EQ(static_cast<int>(poses.size()), counts.poses());
            tile_sizes.push_back(counts.poses());
            streamed += visibility_matrix_rows(poses, counts, candidates, h.robot);
        };
        sweep_tiled(scorer, h.robot, candidates, sensor, h.robot.camera, options);
    }
    EXPECT_GT(tile_sizes.size(), 4u);
    for (const std::int64_t size : tile_sizes) EXPECT_LE(size, 100);
    EXPECT_EQ(streamed,
              visibility_matrix_csv(whole, candidates, h.robot, h.scene.scenario));
}

TEST(TiledSweep, ProgressCountsUpInOrderAndAnErrorStopsTheSweep) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(0.5);
    const ChangeScorer scorer(h.scene, {VisibilityBackend::kEmbree, 1});
    TiledSweepOptions options;
    options.tile_poses = 64;
    options.threads = 2;
    std::vector<std::int64_t> done;
    options.progress = [&](std::int64_t d, std::int64_t total) {
        EXPECT_EQ(total, candidates.base_pose_count());
        done.push_back(d);
    };
    sweep_tiled(scorer, h.robot, candidates, Sensor::kChassis, h.robot.camera, options);
    ASSERT_GT(done.size(), 3u);
    EXPECT_EQ(done.front(), 0);
    EXPECT_EQ(done.back(), candidates.base_pose_count());
    // One call per tile (the threads finish them in any order), each adding a tile.
    const std::int64_t bases = candidates.base_pose_count();
    EXPECT_EQ(static_cast<std::int64_t>(done.size()) - 1, (bases + 63) / 64);
    for (std::size_t i = 1; i < done.size(); ++i) {
        EXPECT_GT(done[i], done[i - 1]);
        EXPECT_LE(done[i] - done[i - 1], 64);
    }

    // A failing row sink: the error reaches the caller, and no row after it is written.
    int calls = 0;
    options.progress = {};
    options.rows = [&](std::span<const SensorPose>, const EvidenceCounts&) {
        if (++calls == 3) throw std::runtime_error("disk full");
    };
    try {
        sweep_tiled(scorer, h.robot, candidates, Sensor::kChassis, h.robot.camera,
                    options);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "disk full");
    }
    EXPECT_EQ(calls, 3);

    // A failing progress display, without rows: the error reaches the caller.
    options.rows = {};
    options.progress = [](std::int64_t done, std::int64_t) {
        if (done > 100) throw std::runtime_error("terminal gone");
    };
    try {
        sweep_tiled(scorer, h.robot, candidates, Sensor::kChassis, h.robot.camera,
                    options);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "terminal gone");
    }
}

TEST(TiledSweep, PosesOfRangesAreThePosesOfTheWhole) {
    const HallB& h = hall_b();
    const CandidateSet candidates = h.candidates(1.0);
    const auto bases = candidates.base_pose_count();
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        const std::vector<SensorPose> whole = sensor == Sensor::kChassis
                                                  ? chassis_poses(candidates, h.robot)
                                                  : wrist_poses(candidates, h.robot);
        EXPECT_EQ(static_cast<std::int64_t>(whole.size()),
                  bases * sensor_poses_per_base(h.robot, sensor));
        std::vector<SensorPose> joined;
        for (std::int64_t first = 0; first < bases; first += 37) {
            const auto part = sensor_poses(candidates, h.robot, sensor, first,
                                           std::min(bases, first + 37));
            joined.insert(joined.end(), part.begin(), part.end());
        }
        ASSERT_EQ(joined.size(), whole.size());
        for (std::size_t i = 0; i < whole.size(); ++i) {
            EXPECT_EQ(joined[i].base_pose, whole[i].base_pose);
            EXPECT_EQ(joined[i].posture, whole[i].posture);
            EXPECT_TRUE(joined[i].world_from_camera.matrix() ==
                        whole[i].world_from_camera.matrix());
        }
    }
}

TEST(TiledSweep, SharesCoverTheBasePosesOnceInOrder) {
    for (const std::int64_t bases : {0LL, 1LL, 7LL, 240LL, 3'264'120LL}) {
        for (const int count : {1, 2, 3, 4, 7, 64}) {
            std::int64_t next = 0, smallest = bases, largest = 0;
            for (int index = 0; index < count; ++index) {
                const BaseRange range = range_of_share(bases, {index, count});
                EXPECT_EQ(range.first, next) << bases << " " << index << "/" << count;
                next = range.end;
                smallest = std::min(smallest, range.end - range.first);
                largest = std::max(largest, range.end - range.first);
            }
            EXPECT_EQ(next, bases);
            EXPECT_LE(largest - smallest, 1);
        }
    }
    // The largest count splits without overflow.
    const std::int64_t huge = std::numeric_limits<std::int64_t>::max();
    EXPECT_EQ(range_of_share(huge, {2, 3}).end, huge);
    EXPECT_THROW(range_of_share(10, {3, 3}), std::invalid_argument);
    EXPECT_THROW(range_of_share(10, {-1, 3}), std::invalid_argument);
    EXPECT_THROW(range_of_share(10, {0, 0}), std::invalid_argument);
}

TEST(TiledSweep, BestVisibilityComparesExactly) {
    EXPECT_FALSE((BestVisibility{1, 27}.better_than({2, 54})));  // equal V
    EXPECT_FALSE((BestVisibility{2, 54}.better_than({1, 27})));
    EXPECT_TRUE((BestVisibility{3, 54}.better_than({1, 27})));
    EXPECT_TRUE((BestVisibility{1, 54}.better_than({})));  // no pose yet: V 0
    EXPECT_FALSE((BestVisibility{0, 54}.better_than({})));
    EXPECT_FALSE((BestVisibility{}.better_than({0, 54})));
    // No overflow at the largest counts.
    EXPECT_TRUE(
        (BestVisibility{2000000000, 2000000001}.better_than({1999999999, 2000000000})));
    EXPECT_EQ((BestVisibility{}.value()), 0.0);
    // Of equal V the larger total is preferred, so any order of poses gives one best.
    EXPECT_TRUE((BestVisibility{2, 54}.preferred_over({1, 27})));
    EXPECT_FALSE((BestVisibility{1, 27}.preferred_over({2, 54})));
    EXPECT_TRUE((BestVisibility{0, 54}.preferred_over({})));
    EXPECT_TRUE((BestVisibility{2, 27}.preferred_over({3, 54})));  // larger V first
    EXPECT_FALSE((BestVisibility{3, 54}.preferred_over({3, 54})));
    EXPECT_EQ((BestVisibility{18, 54}.value()), 18.0 / 54.0);
}

TEST(AtomicFileWriter, WritesOnlyOnCommit) {
    const std::string path = test::write_temp_file("atomic_writer.csv", "before\n");
    {
        AtomicFileWriter writer(path);
        writer.append("a,b\n");
        writer.append("1,2\n");
        EXPECT_EQ(test::read_file(path), "before\n");  // untouched until commit
        writer.commit();
    }
    EXPECT_EQ(test::read_file(path), "a,b\n1,2\n");
    {
        AtomicFileWriter writer(path);
        writer.append("half");
        // Destroyed without commit, as on an error.
    }
    EXPECT_EQ(test::read_file(path), "a,b\n1,2\n");
    const auto folder = std::filesystem::path(path).parent_path();
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        EXPECT_EQ(entry.path().filename().string().find(".atomic_writer.csv.tmp"),
                  std::string::npos)
            << "temporary left behind: " << entry.path();
    }
}

TEST(AtomicFileWriter, AMissingFolderFailsAsAWholeWriteDoes) {
    const std::string path = "/nonexistent-deltaseek-folder/m.csv";
    std::string whole;
    try {
        write_file_atomically(path, "x");
    } catch (const InputError& e) {
        whole = e.what();
    }
    ASSERT_FALSE(whole.empty());
    try {
        AtomicFileWriter writer(path);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), whole);
    }
}

}  // namespace
}  // namespace deltaseek
