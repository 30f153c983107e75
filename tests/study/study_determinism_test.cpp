// The same inputs give byte-identical study JSON at any thread count, and with
// either ray-tracing backend.
#include "deltaseek/study.h"

#include <gtest/gtest.h>

#include "deltaseek/reports.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string study_bytes(int threads, VisibilityBackend backend) {
    const SceneBundle scene = load_scene_folder(test::hall_b_dir());
    const Robot robot = load_robot(test::robot_path());
    StudyOptions options;
    options.candidates.room = scene.defaults.room;
    options.candidates.start_hint = *scene.defaults.start;
    options.visibility = {backend, threads};
    options.camera = robot.camera;
    return study_json(provenance_of("study", scene, robot),
                      run_study(scene, robot, options), scene, robot);
}

TEST(StudyDeterminism, SameBytesAtOneAndFourThreads) {
    const std::string one = study_bytes(1, VisibilityBackend::kEmbree);
    EXPECT_EQ(one, study_bytes(4, VisibilityBackend::kEmbree));
    EXPECT_EQ(one, study_bytes(2, VisibilityBackend::kScalar));
}

}  // namespace
}  // namespace deltaseek
