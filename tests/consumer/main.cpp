// A program of another project, built against the installed package (or
// add_subdirectory): loads the shipped Hall B scene and the robot through the facade
// (deltaseek/core.h), scores the chassis candidate poses and prints the admissible pose
// count of each change. Exit 0 only for the paper's counts.
#include <cstdio>
#include <exception>
#include <vector>

#include "deltaseek/core.h"

int main() {
    try {
        using namespace deltaseek;
        std::printf("deltaseek %s, scenes %s\n", DELTASEEK_VERSION_STRING,
                    shipped_scenes_dir().c_str());
        const Engine engine = Engine::from_scene_folder(default_scene_dir());
        const std::vector<Eigen::Isometry3d> cameras =
            engine.candidate_poses().cameras(Sensor::kChassis);
        const EvidenceCounts counts = engine.score_changes(cameras);
        std::vector<int> admissible(counts.changes(), 0);
        for (int c = 0; c < counts.changes(); ++c)
            for (int p = 0; p < counts.poses(); ++p)
                admissible[c] += counts.admissible(c, p);
        std::printf("counts");
        for (int count : admissible) std::printf(" %d", count);
        std::printf(" of %zu\n", cameras.size());
        const bool paper = admissible == std::vector<int>{30, 23, 0, 0, 10, 14, 16, 29} &&
                           cameras.size() == 240;
        return paper ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "consumer: %s\n", error.what());
        return 1;
    }
}
