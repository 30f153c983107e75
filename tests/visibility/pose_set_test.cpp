#include "deltaseek/pose_set.h"

#include <gtest/gtest.h>

#include "deltaseek/scene_bundle.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

PoseSet hall_b_poses(Robot& robot) {
    const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    robot = load_robot(default_robot_path());
    CandidateOptions options;
    options.room = bundle.defaults.room;
    options.start_hint = *bundle.defaults.start;
    return build_pose_set(generate_candidates(bundle.nominal, options), robot);
}

TEST(PoseSet, HallBColumnsPointAtTheirOwnPoses) {
    Robot robot;
    const PoseSet set = hall_b_poses(robot);
    ASSERT_EQ(set.chassis.size(), 240u);
    ASSERT_EQ(set.wrist.size(), 1200u);  // no Hall B wrist camera is below 0.25 m
    ASSERT_EQ(set.viewpoints.size(), 1200u);
    for (int v = 0; v < static_cast<int>(set.viewpoints.size()); ++v) {
        const Viewpoint& viewpoint = set.viewpoints[v];
        EXPECT_EQ(set.viewpoints[v].base_pose, v / 5);
        EXPECT_EQ(set.viewpoints[v].posture, v % 5);
        const SensorPose& chassis = set.chassis[set.column(Sensor::kChassis, v)];
        EXPECT_EQ(chassis.base_pose, viewpoint.base_pose);
        const SensorPose& wrist = set.wrist[set.column(Sensor::kWrist, v)];
        EXPECT_EQ(wrist.base_pose, viewpoint.base_pose);
        EXPECT_EQ(wrist.posture, viewpoint.posture);
    }
    EXPECT_EQ(set.cameras(Sensor::kWrist).size(), 1200u);
    EXPECT_EQ(set.viewpoint_xy()[7], set.candidates.base_pose(1).xy);
}

// A posture whose camera is too low has no wrist column; the others keep theirs.
TEST(PoseSet, TooLowWristCamerasHaveNoColumn) {
    Robot robot;
    const PoseSet reference = hall_b_poses(robot);
    robot.arm.min_camera_height = 0.9;  // above some postures' cameras
    const PoseSet set = build_pose_set(reference.candidates, robot);
    ASSERT_LT(set.wrist.size(), 1200u);
    ASSERT_GT(set.wrist.size(), 0u);
    int missing = 0;
    for (int v = 0; v < static_cast<int>(set.viewpoints.size()); ++v) {
        const int column = set.column(Sensor::kWrist, v);
        if (column < 0) {
            ++missing;
            continue;
        }
        EXPECT_EQ(set.wrist[column].base_pose, set.viewpoints[v].base_pose);
        EXPECT_EQ(set.wrist[column].posture, set.viewpoints[v].posture);
        EXPECT_GE(set.wrist[column].world_from_camera.translation().z(), 0.9);
    }
    EXPECT_EQ(missing, 1200 - static_cast<int>(set.wrist.size()));
}

}  // namespace
}  // namespace deltaseek
