#include "deltaseek/candidate_poses.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/footprint.h"
#include "deltaseek/manifest.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/sensor_poses.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

const SceneBundle& hall_b() {
    static const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    return bundle;
}

CandidateOptions hall_b_options() {
    CandidateOptions options;
    options.room = hall_b().defaults.room;
    options.start_hint = *hall_b().defaults.start;
    return options;
}

// The whole ERS storey (no room rectangle) with the computed radius hypot(0.495,
// 0.349): 474 positions. The paper's rounded 0.606 m drops (10.730, 3.456), which lies
// 0.28 mm outside a wall's exact inflated footprint (docs/model.md section 4).
TEST(CandidatePoses, ErsStoreyWithTheComputedRadius) {
    const std::string path =
        test::shared_reference_dir() + "/generated/ers/ers_nominal.yaml";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
    const Scene ers = load_manifest(path);
    const auto count = [&](double inflation) {
        CandidateOptions options;
        options.inflation = inflation;
        return generate_candidates(ers, options).positions.size();
    };
    EXPECT_EQ(count(kDefaultInflation), 474u);
    EXPECT_EQ(count(0.606), 473u);
    const CandidateSet set = generate_candidates(ers, CandidateOptions{});
    const bool kept =
        std::any_of(set.positions.begin(), set.positions.end(), [](const auto& p) {
            return std::abs(p.x() - 10.730) < 5e-4 && std::abs(p.y() - 3.456) < 5e-4;
        });
    EXPECT_TRUE(kept);
}

// Hall B at 1 mm spacing would test 1.7e8 grid points; 16 headings on 1e5 positions
// would be 1.6e6 poses, 10^6 headings on its ~80 positions 8e7: refused before any
// allocation.
TEST(CandidatePoses, RefusesGridsAndPoseSetsBeyondTheLimits) {
    CandidateOptions options = hall_b_options();
    options.spacing = 0.001;
    try {
        generate_candidates(hall_b().nominal, options);
        FAIL() << "accepted 1 mm spacing";
    } catch (const InputError& error) {
        const std::string what = error.what();
        EXPECT_EQ(
            what.rfind(hall_b().nominal.path + ": the candidate grid would have ", 0), 0u)
            << what;
        EXPECT_NE(what.find("positions (limit 1e+07): the scene spans"),
                  std::string::npos)
            << what;
        EXPECT_NE(what.find("at spacing 0.001 m"), std::string::npos) << what;
    }
    options = hall_b_options();
    options.yaws = 1000000;
    try {
        generate_candidates(hall_b().nominal, options);
        FAIL() << "accepted 1e6 headings";
    } catch (const InputError& error) {
        const std::string what = error.what();
        EXPECT_NE(what.find("the candidate set would have "), std::string::npos) << what;
        EXPECT_NE(what.find("poses (limit 1e+07): "), std::string::npos) << what;
        EXPECT_NE(what.find(" positions x 1000000 headings"), std::string::npos) << what;
    }
}

// Base poses are generated on demand: a tiled sweep, which raises the limit, gets 6e7
// of them (Hall B's 60 positions x 10^6 headings) for the 80 positions' memory.
TEST(CandidatePoses, BasePosesAreGeneratedOnDemandBeyondTheLimit) {
    CandidateOptions options = hall_b_options();
    options.yaws = 1000000;
    options.max_base_poses = std::numeric_limits<std::int64_t>::max();
    const CandidateSet set = generate_candidates(hall_b().nominal, options);
    ASSERT_EQ(set.positions.size(), 60u);
    EXPECT_EQ(set.base_pose_count(), 60'000'000);
    const BasePose last = set.base_pose(set.base_pose_count() - 1);
    EXPECT_EQ(last.position, 59);
    EXPECT_EQ(last.yaw_index, 999999);
    EXPECT_EQ(last.xy, set.positions[59]);
    EXPECT_EQ(last.yaw, set.yaws[999999]);
    const BasePose middle = set.base_pose(41'000'001);
    EXPECT_EQ(middle.position, 41);
    EXPECT_EQ(middle.yaw_index, 1);
}

TEST(CandidatePoses, HallBReferenceCounts) {
    const CandidateSet set = generate_candidates(hall_b().nominal, hall_b_options());
    EXPECT_NEAR(set.grid_origin.x(), 1.796055, 1e-9);
    EXPECT_NEAR(set.grid_origin.y(), -7.318793, 1e-9);
    EXPECT_EQ(set.positions.size(), 60u);
    EXPECT_EQ(set.base_pose_count(), 240u);
    EXPECT_NEAR(set.start().x(), 6.796, 5e-4);
    EXPECT_NEAR(set.start().y(), 4.681, 5e-4);
    const Robot robot = load_robot(test::robot_path());
    EXPECT_EQ(chassis_poses(set, robot).size(), 240u);
    EXPECT_EQ(wrist_poses(set, robot).size(), 1200u);
}

TEST(CandidatePoses, ReferenceOrderXMajorThenYThenYaw) {
    const CandidateSet set = generate_candidates(hall_b().nominal, hall_b_options());
    for (std::size_t i = 1; i < set.positions.size(); ++i) {
        const auto& a = set.positions[i - 1];
        const auto& b = set.positions[i];
        EXPECT_TRUE(a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()));
    }
    EXPECT_EQ(set.base_pose(0).yaw, 0.0);
    EXPECT_EQ(set.base_pose(1).yaw, 1.5707963);
    EXPECT_EQ(set.base_pose(2).yaw, 3.1415927);
    EXPECT_EQ(set.base_pose(3).yaw, -1.5707963);
}

TEST(CandidatePoses, NoPositionInsideAnInflatedFootprint) {
    const CandidateSet set = generate_candidates(hall_b().nominal, hall_b_options());
    for (const auto& p : set.positions) {
        for (const Element& e : hall_b().nominal.elements) {
            if (blocks_driving(e)) {
                EXPECT_FALSE(is_in_inflated_footprint(e, p, kDefaultInflation)) << e.id;
            }
        }
        EXPECT_GE(p.x(), 2.9);
        EXPECT_LE(p.y(), 6.3);
    }
}

TEST(CandidatePoses, SpacingYawsAndRoomOptions) {
    CandidateOptions options = hall_b_options();
    options.spacing = 0.5;
    options.yaws = 16;
    const CandidateSet dense = generate_candidates(hall_b().nominal, options);
    EXPECT_GT(dense.positions.size(), 3 * 60u);
    EXPECT_EQ(dense.base_pose_count(), dense.positions.size() * 16);
    options = hall_b_options();
    options.room.reset();
    const CandidateSet whole = generate_candidates(hall_b().nominal, options);
    EXPECT_GE(whole.positions.size(), 60u);
}

TEST(CandidatePoses, YawsAreEquallySpacedAndWrapped) {
    const std::vector<double> yaws = candidate_yaws(8);
    ASSERT_EQ(yaws.size(), 8u);
    for (double yaw : yaws) {
        EXPECT_GT(yaw, -std::numbers::pi);
        EXPECT_LE(yaw, std::numbers::pi + 1e-7);
    }
    EXPECT_NEAR(yaws[1], std::numbers::pi / 4, 1e-7);
    EXPECT_NEAR(yaws[7], -std::numbers::pi / 4, 1e-7);
}

// Hand-worked: one 1 x 1 m column at the origin; grid from -1 to 1 m; only points
// farther than 0.5 + 0.6057 from it on some axis survive: the 8 ring points minus
// none (|1| > 1.1057 is false), so every ring point is blocked except none.
TEST(CandidatePoses, HandWorkedSingleColumn) {
    Scene scene;
    Element column;
    column.id = "c";
    column.pose.xyz = {0, 0, 1};
    column.geometry.size = {1, 1, 2};
    Element marker;  // low slab far away widens the grid, does not block
    marker.id = "m";
    marker.pose.xyz = {3, 0, 0.05};
    marker.geometry.size = {0.1, 0.1, 0.1};
    scene.elements = {column, marker};
    CandidateOptions options;
    options.start_hint = {4, 0};
    const CandidateSet set = generate_candidates(scene, options);
    // x in {-1, 0, 1, 2, 3, 4}, y in {-1, 0, 1}; |x| <= 1.106 and |y| <= 1.106 blocked.
    EXPECT_EQ(set.positions.size(), 9u);
    EXPECT_EQ(set.start(), Eigen::Vector2d(4, 0));
}

}  // namespace
}  // namespace deltaseek
