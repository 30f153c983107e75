#include "deltaseek/kinematics.h"

#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "deltaseek/robot.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

const Robot& husky() {
    static const Robot robot = load_robot(test::robot_path());
    return robot;
}

TEST(Kinematics, DhLinkIsRzTzTxRx) {
    const Eigen::Isometry3d link = dh_link(0.3, 0.1, 0.2, 0.5);
    const Eigen::Isometry3d expected =
        Eigen::Isometry3d(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ())) *
        Eigen::Translation3d(0, 0, 0.1) * Eigen::Translation3d(0.2, 0, 0) *
        Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX());
    EXPECT_TRUE(link.isApprox(expected, 1e-12));
}

// Hand-worked: at q = 0 the UR5e flange sits at (a2 + a3, -(d4 + d6), d1 - d5) in the
// DH base frame, and base_link is that frame turned by pi about z.
TEST(Kinematics, Ur5eAtZeroJoints) {
    const DhTable& dh = husky().arm.dh;
    const Eigen::Isometry3d flange = dh_base_from_flange(dh, {0, 0, 0, 0, 0, 0});
    EXPECT_NEAR(flange.translation().x(), -0.8172, 1e-9);
    EXPECT_NEAR(flange.translation().y(), -0.2329, 1e-9);
    EXPECT_NEAR(flange.translation().z(), 0.0628, 1e-9);
    const Eigen::Vector3d in_base_link =
        husky().arm.arm_base_from_dh_base * flange.translation();
    EXPECT_NEAR(in_base_link.x(), 0.8172, 1e-9);
    EXPECT_NEAR(in_base_link.y(), 0.2329, 1e-9);
    EXPECT_NEAR(in_base_link.z(), 0.0628, 1e-9);
}

TEST(Kinematics, WristCameraHeightsOfThePostures) {
    const std::map<std::string, double> expected = {{"lowered", 0.291},
                                                    {"forward", 0.612},
                                                    {"left_reach", 0.684},
                                                    {"right_reach", 0.684},
                                                    {"raised", 1.019}};
    ASSERT_EQ(husky().postures.size(), 5u);
    for (const Posture& posture : husky().postures) {
        const Eigen::Isometry3d camera = base_from_wrist_camera(husky(), posture.q);
        EXPECT_NEAR(camera.translation().z(), expected.at(posture.name), 5e-4)
            << posture.name;
    }
}

// The postures look level and sideways, the camera rolled a quarter turn
// (docs/model.md §3): optical axis horizontal, image y axis vertical.
TEST(Kinematics, WristCameraLooksLevelAndRolled) {
    for (const Posture& posture : husky().postures) {
        const Eigen::Matrix3d r = base_from_wrist_camera(husky(), posture.q).linear();
        EXPECT_NEAR(r(2, 0), 0.0, 1e-6) << posture.name;
        EXPECT_NEAR(std::abs(r(2, 1)), 1.0, 1e-6) << posture.name;
    }
    const Eigen::Matrix3d forward =
        base_from_wrist_camera(husky(), husky().posture("forward").q).linear();
    EXPECT_NEAR(std::abs(forward(1, 0)), 1.0, 1e-6) << "sideways at zero pan";
}

TEST(Kinematics, ChassisCameraMount) {
    const Eigen::Isometry3d& camera = husky().base_from_chassis_camera;
    EXPECT_NEAR(camera.translation().x(), 0.460, 1e-12);
    EXPECT_NEAR(camera.translation().z(), 0.417526, 1e-12);
    const Eigen::Vector3d axis = camera.linear().col(0);
    EXPECT_NEAR(axis.x(), std::cos(0.17), 1e-12);
    EXPECT_NEAR(axis.z(), -std::sin(0.17), 1e-12);
}

TEST(Kinematics, WorldFromBaseTurnsAboutZ) {
    const Eigen::Isometry3d base = world_from_base(1.0, 2.0, std::numbers::pi / 2);
    const Eigen::Vector3d p = base * Eigen::Vector3d(1.0, 0.0, 0.5);
    EXPECT_NEAR(p.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.y(), 3.0, 1e-12);
    EXPECT_NEAR(p.z(), 0.5, 1e-12);
}

}  // namespace
}  // namespace deltaseek
