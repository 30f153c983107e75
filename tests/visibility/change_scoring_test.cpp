#include "deltaseek/change_scoring.h"

#include <gtest/gtest.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/capability.h"
#include "deltaseek/sensor_poses.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

TEST(ChangeScoring, AdmissibleOnTheIntegers) {
    EXPECT_TRUE(is_admissible_count(3, 54));                   // 0.0556
    EXPECT_FALSE(is_admissible_count(2, 54));                  // 0.037
    EXPECT_TRUE(is_admissible_count(3, 60));                   // exactly 0.05
    EXPECT_FALSE(is_admissible_count(2, 41));                  // 0.0488
    EXPECT_FALSE(is_admissible_count(0, 0));                   // no target, no evidence
    EXPECT_TRUE(is_admissible_count(2000000000, 2000000000));  // no overflow
}

// The scorer, given the chassis sweep's poses in another order, gives each pose the
// same exact counts as the sweep: a pose is scored on its own, wherever it comes from.
TEST(ChangeScoring, AnyPosesMatchTheSweep) {
    const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    const Robot robot = load_robot(default_robot_path());
    CandidateOptions options;
    options.room = bundle.defaults.room;
    options.start_hint = *bundle.defaults.start;
    const CandidateSet candidates = generate_candidates(bundle.nominal, options);
    const ChangeScorer scorer(bundle);
    const Capability sweep = sweep_capability(bundle, robot, candidates, Sensor::kChassis,
                                              scorer.engine(), robot.camera);
    std::vector<Eigen::Isometry3d> reversed;
    for (auto it = sweep.poses.rbegin(); it != sweep.poses.rend(); ++it) {
        reversed.push_back(it->world_from_camera);
    }
    const EvidenceCounts counts = scorer.score(reversed, robot.camera);
    ASSERT_EQ(counts.changes(), 8);
    ASSERT_EQ(counts.poses(), 240);
    const int n = counts.poses();
    for (int c = 0; c < counts.changes(); ++c) {
        int admissible = 0;
        for (int p = 0; p < n; ++p) {
            EXPECT_EQ(counts.visible(c, p), sweep.counts.visible(c, n - 1 - p));
            EXPECT_EQ(counts.total(c, p), sweep.counts.total(c, n - 1 - p));
            EXPECT_DOUBLE_EQ(counts.visibility(c, p), sweep.visibility(c, n - 1 - p));
            admissible += counts.admissible(c, p) ? 1 : 0;
        }
        EXPECT_EQ(admissible, sweep.admissible_counts[c]);
    }
    // The paper's chassis counts (docs/model.md §5).
    EXPECT_EQ(sweep.admissible_counts, (std::vector<int>{30, 23, 0, 0, 10, 14, 16, 29}));
}

// An off-grid camera: 1.2 m in front of T1's pallet stack, looking at it, sees it.
TEST(ChangeScoring, AnOffGridPose) {
    const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    const Robot robot = load_robot(default_robot_path());
    const ChangeScorer scorer(bundle);
    const Element& pallet = *bundle.actual.find(bundle.scenario.changes[0].target);
    Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
    camera.translation() = pallet.pose.xyz + Eigen::Vector3d(-1.5, 0.0, 0.0);
    camera.translation().z() = 1.0;
    const std::vector<Eigen::Isometry3d> cameras{camera};
    const EvidenceCounts counts = scorer.score(cameras, robot.camera);
    EXPECT_EQ(counts.total(0, 0), kSamplesPerBox);
    EXPECT_TRUE(counts.admissible(0, 0)) << counts.visible(0, 0);
}

}  // namespace
}  // namespace deltaseek
