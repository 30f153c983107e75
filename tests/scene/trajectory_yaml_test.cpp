#include "deltaseek/trajectory.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string error_of(const std::string& name, const std::string& text) {
    const std::string path = test::write_temp_file(name, text);
    try {
        load_trajectory(path);
    } catch (const InputError& e) {
        const std::string what = e.what();
        return what.substr(0, path.size()) == path ? what.substr(path.size()) : what;
    }
    return "no error";
}

TEST(TrajectoryYaml, ReadsDefaultsAndSensorsInOrder) {
    const std::string path = test::write_temp_file(
        "trajectory_ok.yaml",
        "schema_version: 1\n"
        "trajectory: {id: t1, frame_id: world, description: two stops}\n"
        "viewpoints:\n"
        "  - camera: {xyz: [1, 2, 1.5]}\n"        // line 4
        "  - base: {xyz: [3, 4, 0], yaw: 0.5}\n"  // line 5
        "    camera: {xyz: [3, 4, 1], rpy: [0, 0.2, 1.0]}\n"
        "    posture: [0, -1, 1, 0, 0, 0]\n"
        "    sensors:\n"
        "      chassis: {xyz: [3.4, 4, 0.4], rpy: [0, 0.17, 0.5]}\n"
        "      wrist: {xyz: [3, 4, 1.2]}\n");
    const Trajectory t = load_trajectory(path);
    EXPECT_EQ(t.id, "t1");
    EXPECT_EQ(t.description, "two stops");
    ASSERT_EQ(t.viewpoints.size(), 2u);
    const TrajectoryViewpoint& a = t.viewpoints[0];
    EXPECT_EQ(a.line, 4);
    EXPECT_EQ(a.base_xyz, Eigen::Vector3d(1, 2, 1.5));  // defaults to camera.xyz
    EXPECT_EQ(a.base_yaw, 0.0);
    EXPECT_FALSE(a.posture.has_value());
    ASSERT_EQ(a.cameras.size(), 1u);  // the bare camera is the wrist
    EXPECT_EQ(a.cameras[0].sensor, Sensor::kWrist);
    EXPECT_TRUE(a.cameras[0].world_from_camera.linear().isIdentity());
    const TrajectoryViewpoint& b = t.viewpoints[1];
    EXPECT_EQ(b.line, 5);
    EXPECT_EQ(b.base_yaw, 0.5);
    EXPECT_EQ((*b.posture)[1], -1.0);
    ASSERT_EQ(b.cameras.size(), 2u);
    EXPECT_EQ(b.cameras[0].sensor, Sensor::kChassis);  // the file's order
    EXPECT_EQ(b.cameras[1].sensor, Sensor::kWrist);
    // rpy (0, 0.17, 0.5): +x tipped 0.17 rad down, turned 0.5 rad left (model.md §1).
    const Eigen::Vector3d axis = b.cameras[0].world_from_camera.linear().col(0);
    EXPECT_NEAR(axis.z(), -std::sin(0.17), 1e-12);
    EXPECT_NEAR(std::atan2(axis.y(), axis.x()), 0.5, 1e-12);
    EXPECT_EQ(b.cameras[1].world_from_camera.translation(), Eigen::Vector3d(3, 4, 1.2));
}

TEST(TrajectoryYaml, MinimalFileAndEmptySensors) {
    const std::string path = test::write_temp_file(
        "trajectory_min.yaml",
        "viewpoints:\n  - camera: {xyz: [0, 0, 1], rpy: [0, 0, 0]}\n    sensors: {}\n");
    const Trajectory t = load_trajectory(path);
    EXPECT_EQ(t.id, "run");
    ASSERT_EQ(t.viewpoints[0].cameras.size(), 1u);
    EXPECT_EQ(t.viewpoints[0].cameras[0].sensor, Sensor::kWrist);
}

TEST(TrajectoryYaml, DemoSweep) {
    const std::string path = test::shared_reference_dir() +
                             "/ros2_ws/src/deltaseek_gazebo/config/trajectories/"
                             "demo_sweep.yaml";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found";
    const Trajectory t = load_trajectory(path);
    EXPECT_EQ(t.id, "demo_sweep");
    ASSERT_EQ(t.viewpoints.size(), 45u);
    EXPECT_EQ(t.viewpoints[0].base_xyz, Eigen::Vector3d(-6, -3, 0));
    EXPECT_EQ(t.viewpoints[1].camera.rpy, Eigen::Vector3d(0, -0.35, 1.5708));
}

TEST(TrajectoryYaml, BadInputSaysWhere) {
    EXPECT_EQ(error_of("t_none.yaml", "schema_version: 1\nviewpoints: []\n"),
              ":2: 'viewpoints' is empty: a trajectory needs at least one viewpoint");
    EXPECT_EQ(error_of("t_absent.yaml", "schema_version: 1\ntrajectory: {id: x}\n"),
              ":1: missing field 'viewpoints'");
    EXPECT_EQ(
        error_of("t_nocam.yaml",
                 "viewpoints:\n  - camera: {xyz: [0, 0, 1]}\n  - base: {xyz: [0, 0, "
                 "0]}\n"),
        ":3: viewpoint 1: missing field 'camera'");
    EXPECT_EQ(error_of("t_len.yaml", "viewpoints:\n  - camera: {xyz: [0, 1]}\n"),
              ":2: viewpoint 0: 'xyz' needs 3 numbers, got 2");
    EXPECT_EQ(
        error_of("t_posture.yaml",
                 "viewpoints:\n  - camera: {xyz: [0, 1, 1]}\n    posture: [0, 0]\n"),
        ":3: viewpoint 0: 'posture' needs 6 numbers, got 2");
    EXPECT_EQ(error_of("t_nan.yaml",
                       "viewpoints:\n  - camera:\n      xyz: [0, 1, 1]\n      rpy: [0, "
                       ".nan, 0]\n"),
              ":4: 'rpy'[1] must be a finite number, got '.nan'");
    EXPECT_EQ(error_of("t_yaw.yaml",
                       "viewpoints:\n  - camera: {xyz: [0, 1, 1]}\n    base: {yaw: "
                       "abc}\n"),
              ":3: viewpoint 0: 'yaw' must be a number, got 'abc'");
    EXPECT_EQ(error_of("t_sensor.yaml",
                       "viewpoints:\n  - camera: {xyz: [0, 1, 1]}\n    sensors:\n      "
                       "head: {xyz: [0, 0, 1]}\n"),
              ":4: viewpoint 0: unknown sensor 'head' (expected wrist or chassis)");
    EXPECT_EQ(error_of("t_sensor_xyz.yaml",
                       "viewpoints:\n  - camera: {xyz: [0, 1, 1]}\n    sensors:\n      "
                       "wrist: {rpy: [0, 0, 1]}\n"),
              ":4: viewpoint 0: sensor 'wrist': missing field 'xyz'");
    EXPECT_EQ(error_of("t_dup.yaml",
                       "viewpoints:\n  - camera: {xyz: [0, 1, 1]}\n    sensors:\n      "
                       "wrist: {xyz: [0, 0, 1]}\n      wrist: {xyz: [0, 0, 2]}\n"),
              ":5: duplicate key 'wrist' (first at line 4)");
    EXPECT_EQ(error_of("t_version.yaml",
                       "schema_version: 2\nviewpoints:\n  - camera: {xyz: [0, 1, 1]}\n"),
              ":1: unknown schema_version 2 (this deltaseek reads version 1)");
    EXPECT_EQ(error_of("t_far.yaml", "viewpoints:\n  - camera: {xyz: [0, 1, 2e7]}\n"),
              ":2: viewpoint 0: 'xyz'[2] = 2e7 is outside [-1e+06, 1e+06] m");
}

}  // namespace
}  // namespace deltaseek
