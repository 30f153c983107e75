// A program of another project, built against the installed package (or
// add_subdirectory): loads the shipped Hall B scene and the robot, sweeps the chassis
// poses and prints the admissible pose count of each change. Exit 0 only for the paper's
// counts.
#include <cstdio>
#include <exception>
#include <vector>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/capability.h"
#include "deltaseek/change_scoring.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/version.h"

int main() {
    try {
        using namespace deltaseek;
        std::printf("deltaseek %s, scenes %s\n", DELTASEEK_VERSION_STRING,
                    shipped_scenes_dir().c_str());
        const SceneBundle bundle = load_scene_folder(default_scene_dir());
        const Robot robot = load_robot(default_robot_path());
        CandidateOptions options;
        options.room = bundle.defaults.room;
        options.start_hint = *bundle.defaults.start;
        const CandidateSet candidates = generate_candidates(bundle.nominal, options);
        const ChangeScorer scorer(bundle);
        const Capability sweep = sweep_capability(
            bundle, robot, candidates, Sensor::kChassis, scorer.engine(), robot.camera);
        std::printf("counts");
        for (int count : sweep.admissible_counts) std::printf(" %d", count);
        std::printf(" of %zu\n", sweep.poses.size());
        const bool paper =
            sweep.admissible_counts == std::vector<int>{30, 23, 0, 0, 10, 14, 16, 29} &&
            sweep.poses.size() == 240;
        return paper ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "consumer: %s\n", error.what());
        return 1;
    }
}
