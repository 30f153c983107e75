// The progress callbacks the command line hands to the sweep and the path statistics:
// reported from the calling thread, from 0 to the total, and without changing results.
#include <cstdint>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <deltaseek/deltaseek.h>

#include "test_paths.h"

namespace deltaseek {
namespace {

struct Calls {
    std::vector<std::int64_t> done;
    std::vector<std::int64_t> total;
    bool other_thread = false;
};

auto recorder(Calls& calls) {
    const std::thread::id caller = std::this_thread::get_id();
    return [&calls, caller](std::int64_t done, std::int64_t total) {
        calls.done.push_back(done);
        calls.total.push_back(total);
        if (std::this_thread::get_id() != caller) calls.other_thread = true;
    };
}

void expect_counts_up(const Calls& calls, std::int64_t total) {
    ASSERT_GE(calls.done.size(), 2u);
    EXPECT_EQ(calls.done.front(), 0);
    EXPECT_EQ(calls.done.back(), total);
    for (std::size_t i = 1; i < calls.done.size(); ++i) {
        EXPECT_LE(calls.done[i - 1], calls.done[i]);
    }
    for (const std::int64_t t : calls.total) EXPECT_EQ(t, total);
    EXPECT_FALSE(calls.other_thread);
}

struct HallB {
    SceneBundle scene = load_scene_folder(test::hall_b_dir());
    Robot robot = load_robot(test::robot_path());
    CandidateSet candidates(double spacing) const {
        CandidateOptions options;
        options.spacing = spacing;
        options.room = scene.defaults.room;
        options.start_hint = *scene.defaults.start;
        options.inflation = robot.circumscribed_radius;
        return generate_candidates(scene.nominal, options);
    }
};

TEST(EngineProgress, SweepInBatchesGivesTheSameCapability) {
    const HallB hall_b;
    const CandidateSet candidates = hall_b.candidates(0.5);
    const VisibilityEngine actual(hall_b.scene.actual, {VisibilityBackend::kEmbree, 2});
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        const Capability whole = sweep_capability(hall_b.scene, hall_b.robot, candidates,
                                                  sensor, actual, hall_b.robot.camera);
        Calls calls;
        const Capability batched =
            sweep_capability(hall_b.scene, hall_b.robot, candidates, sensor, actual,
                             hall_b.robot.camera, recorder(calls));
        ASSERT_GT(whole.poses.size(), 512u) << "more than one batch";
        expect_counts_up(calls, static_cast<std::int64_t>(whole.poses.size()));
        EXPECT_GT(calls.done.size(), 2u);
        EXPECT_EQ(batched.visibility, whole.visibility);
        EXPECT_EQ(batched.admissible_counts, whole.admissible_counts);
        EXPECT_EQ(batched.best, whole.best);
        EXPECT_EQ(batched.stats.rays, whole.stats.rays);
        EXPECT_EQ(batched.stats.candidate_samples, whole.stats.candidate_samples);
        EXPECT_EQ(batched.stats.rejected_targets, whole.stats.rejected_targets);
    }
}

TEST(EngineProgress, PathStatisticsReportFromTheCallerAtAnyThreadCount) {
    const HallB hall_b;
    const CandidateSet candidates = hall_b.candidates(1.0);
    OccupancyGridOptions grid;
    grid.inflation = hall_b.robot.circumscribed_radius;
    const PathStatistics plain = path_statistics(
        candidates.positions, DrivableDistance(OccupancyGrid(hall_b.scene.nominal, grid)),
        {.threads = 1});
    for (const int threads : {1, 2, 4}) {
        // A fresh distance cache each time, so every field is computed.
        const DrivableDistance distance(OccupancyGrid(hall_b.scene.nominal, grid));
        Calls calls;
        PathStatisticsOptions options{.threads = threads};
        options.progress = recorder(calls);
        const PathStatistics stats =
            path_statistics(candidates.positions, distance, options);
        expect_counts_up(calls,
                         static_cast<std::int64_t>(candidates.positions.size()) - 1);
        EXPECT_EQ(stats.pairs, plain.pairs);
        EXPECT_EQ(stats.mean_ratio, plain.mean_ratio) << threads;
        EXPECT_EQ(stats.sd_ratio, plain.sd_ratio) << threads;
        EXPECT_EQ(stats.max_ratio, plain.max_ratio) << threads;
        EXPECT_EQ(stats.max_pair_first, plain.max_pair_first) << threads;
    }
}

TEST(EngineProgress, PathStatisticsRethrowWhatTheCallbackThrows) {
    const HallB hall_b;
    const CandidateSet candidates = hall_b.candidates(1.0);
    OccupancyGridOptions grid;
    grid.inflation = hall_b.robot.circumscribed_radius;
    const DrivableDistance distance(OccupancyGrid(hall_b.scene.nominal, grid));
    PathStatisticsOptions options{.threads = 2};
    options.progress = [](std::int64_t done, std::int64_t) {
        if (done > 0) throw std::runtime_error("stop");
    };
    EXPECT_THROW(path_statistics(candidates.positions, distance, options),
                 std::runtime_error);
}

}  // namespace
}  // namespace deltaseek
