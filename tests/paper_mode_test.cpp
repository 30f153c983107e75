// The paper's check values (docs/model.md §3-§7), in default (paper) mode on the
// shipped Hall B scene and robot.
#include <gtest/gtest.h>

#include <deltaseek/deltaseek.h>

#include "test_paths.h"

namespace deltaseek {
namespace {

struct HallB {
    SceneBundle scene = load_scene_folder(test::hall_b_dir());
    Robot robot = load_robot(test::robot_path());
    CandidateOptions candidates() const {
        CandidateOptions options;
        options.room = scene.defaults.room;
        options.start_hint = *scene.defaults.start;
        options.inflation = robot.circumscribed_radius;
        return options;
    }
};

const HallB& hall_b() {
    static const HallB data;
    return data;
}

TEST(PaperMode, WristCameraHeights) {
    const std::vector<double> expected = {0.612, 1.019, 0.291, 0.684, 0.684};
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const Eigen::Isometry3d camera =
            base_from_wrist_camera(hall_b().robot, hall_b().robot.postures[k].q);
        EXPECT_NEAR(camera.translation().z(), expected[k], 5e-4)
            << hall_b().robot.postures[k].name;
    }
    EXPECT_NEAR(hall_b().robot.base_from_chassis_camera.translation().z(), 0.4175, 1e-4);
}

TEST(PaperMode, ChassisPoseCountsPerChange) {
    const CandidateSet candidates =
        generate_candidates(hall_b().scene.nominal, hall_b().candidates());
    for (const auto backend : {VisibilityBackend::kEmbree, VisibilityBackend::kScalar}) {
        const VisibilityEngine actual(hall_b().scene.actual, {backend, 2});
        const Capability chassis =
            sweep_capability(hall_b().scene, hall_b().robot, candidates, Sensor::kChassis,
                             actual, hall_b().robot.camera);
        EXPECT_EQ(chassis.poses.size(), 240u);
        EXPECT_EQ(chassis.admissible_counts,
                  (std::vector<int>{30, 23, 0, 0, 10, 14, 16, 29}));
        const Capability wrist =
            sweep_capability(hall_b().scene, hall_b().robot, candidates, Sensor::kWrist,
                             actual, hall_b().robot.camera);
        EXPECT_EQ(wrist.poses.size(), 1200u);
        for (std::size_t c = 0; c < wrist.admissible_counts.size(); ++c) {
            EXPECT_GT(wrist.admissible_counts[c], 0)
                << hall_b().scene.scenario.changes[c].id;
        }
    }
}

TEST(PaperMode, StudyRoutes) {
    StudyOptions options;
    options.candidates = hall_b().candidates();
    options.route.budget = hall_b().scene.defaults.budget;
    options.camera = hall_b().robot.camera;
    const StudyResult study = run_study(hall_b().scene, hall_b().robot, options);
    ASSERT_EQ(study.configurations.size(), 3u);
    const ConfigurationResult& chassis = study.configurations[0];
    const ConfigurationResult& wrist = study.configurations[1];
    EXPECT_EQ(chassis.detected, 5);
    EXPECT_EQ(wrist.detected, 8);
    const std::vector<bool> chassis_seen = {true, true,  false, false,
                                            true, false, true,  true};
    for (std::size_t c = 0; c < chassis_seen.size(); ++c) {
        EXPECT_EQ(chassis.outcomes[c].detected, chassis_seen[c])
            << chassis.outcomes[c].change_id;
    }
    EXPECT_EQ(chassis.outcomes[2].miss, MissReason::kCapability);  // H1
    EXPECT_EQ(chassis.outcomes[3].miss, MissReason::kCapability);  // H2
    EXPECT_EQ(chassis.outcomes[5].miss, MissReason::kRouting);  // I2: 14 admissible poses
    EXPECT_NEAR(*chassis.outcomes[0].distance, 14.203, 1e-3);
    ASSERT_TRUE(study.median_wrist && study.median_chassis);
    EXPECT_NEAR(*study.median_wrist, 6.0, 0.05);
    EXPECT_NEAR(*study.median_chassis, 14.2, 0.05);
    EXPECT_EQ(study.paths.pairs, 1770);
    EXPECT_NEAR(study.paths.mean_ratio, 1.045, 0.002);
}

}  // namespace
}  // namespace deltaseek
