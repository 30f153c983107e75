// deltaseek poses: the candidate sensor poses of a scene for a robot.
#include <chrono>
#include <memory>
#include <string>

#include "command_registry.h"
#include "progress.h"
#include "scene_options.h"
#include "text_output.h"

namespace deltaseek::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point begin) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
        .count();
}

void run(const SceneOptions& options) {
    const auto begin = std::chrono::steady_clock::now();
    // The pose generators report no count of their own, so the line names the step.
    ProgressLine progress(progress_wanted(options.quiet, stderr_is_terminal()));
    progress.note("poses: step 1 of 3, candidate grid", 0.0);
    const Inputs inputs = load_inputs(options);
    const CandidateOptions candidate = candidate_options(options, inputs);
    const CandidateSet candidates = generate_candidates(inputs.scene.nominal, candidate);
    require_candidates(candidates, candidate, options, inputs);
    progress.note("poses: step 2 of 3, camera poses of " +
                      std::to_string(candidates.base_pose_count()) + " base poses",
                  seconds_since(begin));
    const std::vector<SensorPose> chassis = chassis_poses(candidates, inputs.robot);
    const std::vector<SensorPose> wrist = wrist_poses(candidates, inputs.robot);
    progress.note("poses: step 3 of 3, output", seconds_since(begin));
    if (options.json) {
        const std::string json =
            poses_json(provenance("poses", options, inputs, &candidate), candidates,
                       inputs.robot, chassis, wrist);
        progress.clear();
        emit(options, json);
        return;
    }
    std::string text;
    appendf(text, "scene %s, robot %s\n", inputs.scene.name.c_str(),
            inputs.robot.name.c_str());
    appendf(text, "grid origin (%.3f, %.3f), spacing %.3f m, %d yaws\n",
            clean_zero(candidates.grid_origin.x(), 3),
            clean_zero(candidates.grid_origin.y(), 3), options.spacing, options.yaws);
    appendf(text, "positions   %zu\n", candidates.positions.size());
    appendf(text, "base poses  %lld\n",
            static_cast<long long>(candidates.base_pose_count()));
    appendf(text, "chassis     %zu distinct camera poses\n", chassis.size());
    appendf(text, "wrist       %zu camera poses (%zu postures)\n", wrist.size(),
            inputs.robot.postures.size());
    if (candidates.start_position >= 0) {
        appendf(text, "start       (%.3f, %.3f)\n", clean_zero(candidates.start().x(), 3),
                clean_zero(candidates.start().y(), 3));
    }
    appendf(text, "(--json lists every pose)\n");
    progress.clear();
    emit(options, text);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<SceneOptions>();
    CLI::App* command = app.add_subcommand(
        "poses",
        "List the candidate sensor poses: a grid of base positions clear of every "
        "inflated obstacle, each at several headings, with the chassis camera and the "
        "wrist camera in every inspection posture (docs/model.md section 4).");
    add_scene_options(*command, *options);
    add_candidate_options(*command, *options);
    add_output_options(*command, *options);
    add_out_file_option(*command, options->out);
    add_progress_options(*command, options->quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(10, setup);

}  // namespace
}  // namespace deltaseek::cli
