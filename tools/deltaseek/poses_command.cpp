// deltaseek poses: the candidate sensor poses of a scene for a robot.
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_registry.h"
#include "scene_options.h"

namespace deltaseek::cli {
namespace {

void run(const SceneOptions& options) {
    const Inputs inputs = load_inputs(options);
    const CandidateOptions candidate_settings = candidate_options(options, inputs);
    const CandidateSet candidates =
        generate_candidates(inputs.scene.nominal, candidate_settings);
    const std::vector<SensorPose> chassis = chassis_poses(candidates, inputs.robot);
    const std::vector<SensorPose> wrist = wrist_poses(candidates, inputs.robot);
    if (options.json) {
        emit(options,
             poses_json(provenance("poses", options, inputs, &candidate_settings),
                        candidates, inputs.robot, chassis, wrist));
        return;
    }
    std::printf("scene %s, robot %s\n", inputs.scene.name.c_str(),
                inputs.robot.name.c_str());
    std::printf("grid origin (%.3f, %.3f), spacing %.3f m, %d yaws\n",
                candidates.grid_origin.x(), candidates.grid_origin.y(), options.spacing,
                options.yaws);
    std::printf("positions   %zu\n", candidates.positions.size());
    std::printf("base poses  %zu\n", candidates.base_poses.size());
    std::printf("chassis     %zu distinct camera poses\n", chassis.size());
    std::printf("wrist       %zu camera poses (%zu postures)\n", wrist.size(),
                inputs.robot.postures.size());
    if (candidates.start_position >= 0) {
        std::printf("start       (%.3f, %.3f)\n", candidates.start().x(),
                    candidates.start().y());
    }
    std::printf("(--json lists every pose)\n");
}

void setup(CLI::App& app) {
    auto options = std::make_shared<SceneOptions>();
    CLI::App* command = app.add_subcommand(
        "poses",
        "List the candidate sensor poses: a grid of base positions clear of every "
        "inflated obstacle, each at several headings, with the chassis camera and the "
        "wrist camera in every inspection posture (reference-model section 4).");
    add_scene_options(*command, *options);
    add_candidate_options(*command, *options);
    add_output_options(*command, *options);
    add_out_file_option(*command, options->out);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(10, setup);

}  // namespace
}  // namespace deltaseek::cli
