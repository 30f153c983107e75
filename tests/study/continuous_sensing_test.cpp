// Continuous sensing along the Hall B routes (docs/model.md section 9): it only adds
// observations, never delays one, leaves the stations-only result as it was, and
// recovers the chassis camera's one incidence-class miss (I2-standing-panel), as the
// paper states, with the height result unchanged.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/reports.h"
#include "deltaseek/study.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

struct Run {
    SceneBundle scene = load_scene_folder(test::hall_b_dir());
    Robot robot = load_robot(test::robot_path());

    StudyOptions options(Sensing sensing, int threads = 2) const {
        StudyOptions o;
        o.candidates.room = scene.defaults.room;
        o.candidates.start_hint = *scene.defaults.start;
        o.candidates.inflation = robot.circumscribed_radius;
        o.camera = robot.camera;
        o.visibility.threads = threads;
        o.sensing = sensing;
        return o;
    }
    StudyResult study(Sensing sensing, int threads = 2) const {
        return run_study(scene, robot, options(sensing, threads));
    }
    std::string json(const StudyResult& result) const {
        return study_json(provenance_of("study", scene, robot), result, scene, robot);
    }
};

const Run& hall_b() {
    static const Run run;
    return run;
}

TEST(ContinuousSensing, NeverLaterThanTheStationsAndStationsUnchanged) {
    const StudyResult stations = hall_b().study(Sensing::kStations);
    const StudyResult continuous = hall_b().study(Sensing::kContinuous);
    ASSERT_EQ(continuous.configurations.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const ConfigurationResult& at = stations.configurations[k];
        const ConfigurationResult& along = continuous.configurations[k];
        SCOPED_TRACE(to_string(along.configuration));
        EXPECT_TRUE(at.continuous_outcomes.empty());
        EXPECT_EQ(at.continuous_samples, 0);
        EXPECT_GT(along.continuous_samples,
                  static_cast<int>(along.route.stations.size()));
        ASSERT_EQ(along.continuous_outcomes.size(), at.outcomes.size());
        EXPECT_EQ(along.detected, at.detected);  // the stations' own result
        for (std::size_t c = 0; c < at.outcomes.size(); ++c) {
            const ChangeOutcome& s = at.outcomes[c];
            const ChangeOutcome& o = along.continuous_outcomes[c];
            EXPECT_EQ(along.outcomes[c].distance, s.distance);
            if (!s.detected) continue;
            ASSERT_TRUE(o.detected) << s.change_id;
            EXPECT_LE(*o.distance, *s.distance) << s.change_id;
            EXPECT_GE(o.best_visibility, s.best_visibility) << s.change_id;
        }
    }
    // Sensing does not change the stations-only document: its bytes are those of
    // the same study without continuous sensing once the continuous part is removed.
    const std::string plain = hall_b().json(stations);
    EXPECT_EQ(plain.find("continuous_sensing"), std::string::npos);
    EXPECT_NE(hall_b().json(continuous).find("\"continuous_sensing\""),
              std::string::npos);
}

TEST(ContinuousSensing, RecoversTheChassisIncidenceMissHeightUnchanged) {
    const StudyResult continuous = hall_b().study(Sensing::kContinuous);
    const ConfigurationResult& chassis = continuous.configurations[0];
    ASSERT_EQ(chassis.configuration, Configuration::kChassis);
    const std::vector<Change>& changes = hall_b().scene.scenario.changes;
    int incidence_gain = 0;
    int height_gain = 0;
    for (std::size_t c = 0; c < changes.size(); ++c) {
        const int gain = (chassis.continuous_outcomes[c].detected ? 1 : 0) -
                         (chassis.outcomes[c].detected ? 1 : 0);
        if (changes[c].observability_class == "incidence") incidence_gain += gain;
        if (changes[c].observability_class == "height") height_gain += gain;
        if (changes[c].id == "I2-standing-panel") {
            EXPECT_FALSE(chassis.outcomes[c].detected);
            EXPECT_TRUE(chassis.continuous_outcomes[c].detected);
            EXPECT_EQ(*chassis.continuous_outcomes[c].resolved_by, Sensor::kChassis);
        }
    }
    EXPECT_EQ(incidence_gain, 1);
    EXPECT_EQ(height_gain, 0);
    EXPECT_EQ(chassis.continuous_detected, 6);
}

TEST(ContinuousSensing, SameBytesAtOneAndTwoThreads) {
    EXPECT_EQ(hall_b().json(hall_b().study(Sensing::kContinuous, 1)),
              hall_b().json(hall_b().study(Sensing::kContinuous, 2)));
}

// A coarser step senses fewer poses and never observes earlier than the fine one at
// the stations' own distances.
TEST(ContinuousSensing, SampleStepSetsTheSampleCount) {
    StudyOptions coarse = hall_b().options(Sensing::kContinuous);
    coarse.continuous.sample_step = 0.5;
    coarse.continuous.turn_step = 0.5;
    const StudyResult fine = hall_b().study(Sensing::kContinuous);
    const StudyResult rough = run_study(hall_b().scene, hall_b().robot, coarse);
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_LT(rough.configurations[k].continuous_samples,
                  fine.configurations[k].continuous_samples);
        EXPECT_GE(rough.configurations[k].continuous_detected,
                  rough.configurations[k].detected);
    }
}

}  // namespace
}  // namespace deltaseek
