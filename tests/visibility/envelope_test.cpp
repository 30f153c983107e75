#include "deltaseek/envelope.h"

#include <cmath>

#include <gtest/gtest.h>

#include "deltaseek/scene_bundle.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

TEST(Envelope, ClosedFormByHand) {
    // Level camera: h + far * t. Pitched down 0.17 rad: h + far (cos p t - sin p).
    EXPECT_DOUBLE_EQ(closed_form_reach(1.0, 0.0, 0.5, 4.0), 3.0);
    EXPECT_NEAR(closed_form_reach(0.417526, 0.17, std::tan(0.625) * 0.75, 5.0), 2.2382,
                1e-4);
}

TEST(Envelope, HallBReferenceValues) {
    const SceneBundle hall_b = load_scene_folder(test::hall_b_dir());
    const Robot robot = load_robot(test::robot_path());
    const EnvelopeReport report =
        vertical_envelope(robot, robot.camera, &hall_b.nominal, &hall_b.scenario);
    EXPECT_NEAR(report.chassis.height, 0.417526, 1e-9);
    EXPECT_NEAR(report.chassis.reach, 2.2382, 5e-4);
    EXPECT_NEAR(report.wrist_reach, 4.6267, 5e-4);
    ASSERT_TRUE(report.ceiling.has_value());
    EXPECT_NEAR(*report.ceiling, 2.44, 5e-3);
    EXPECT_NEAR(*report.band, 0.20, 5e-3);
    EXPECT_LT(report.numeric_max_error, 3e-3);
    ASSERT_EQ(report.height_changes.size(), 2u);
    for (const HeightChange& h : report.height_changes) {
        EXPECT_NEAR(h.above_chassis, 0.0118, 5e-4) << h.id;
    }
}

// The numeric check must notice a camera whose roll is neither 0 nor a quarter turn:
// the closed form then only bounds the reach from the nearest image axis.
TEST(Envelope, NumericCheckIsIndependentOfTheClosedForm) {
    Robot robot = load_robot(test::robot_path());
    robot.base_from_chassis_camera.linear() =
        robot.base_from_chassis_camera.linear() *
        Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const EnvelopeReport report =
        vertical_envelope(robot, robot.camera, nullptr, nullptr);
    EXPECT_GT(std::abs(report.chassis.reach - report.chassis.numeric_reach), 1e-3);
}

TEST(Envelope, FarCutoffScalesTheReach) {
    const Robot robot = load_robot(test::robot_path());
    CameraIntrinsics camera = robot.camera;
    camera.far = 10.0;
    const EnvelopeReport report = vertical_envelope(robot, camera, nullptr, nullptr);
    EXPECT_NEAR(report.wrist_reach, 1.0193 + 10.0 * std::tan(0.625), 1e-3);
    EXPECT_FALSE(report.ceiling.has_value());
}

}  // namespace
}  // namespace deltaseek
