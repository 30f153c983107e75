// deltaseek poses: the candidate sensor poses of a scene for a robot.
#include <chrono>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "io/atomic_file.h"

#include "command_registry.h"
#include "progress.h"
#include "scene_options.h"
#include "text_output.h"
#include "work_limits.h"

namespace deltaseek::cli {
namespace {

void run(const SceneOptions& options) {
    ProgressLine progress(progress_wanted(options.quiet, stderr_is_terminal()));
    progress.note("poses: step 1 of 2, candidate grid", 0.0);
    const Inputs inputs = load_inputs(options);
    CandidateOptions candidate = candidate_options(options, inputs);
    // Nothing here holds data per pose: the poses are counted, or streamed as JSON
    // (checked against --max-poses below, with the estimate).
    candidate.max_base_poses = std::numeric_limits<std::int64_t>::max();
    const CandidateSet candidates = generate_candidates(inputs.scene.nominal, candidate);
    require_candidates(candidates, candidate, options, inputs);
    const std::int64_t bases = candidates.base_pose_count();
    const std::int64_t chassis =
        bases * sensor_poses_per_base(inputs.robot, Sensor::kChassis);
    const std::int64_t wrist =
        bases * sensor_poses_per_base(inputs.robot, Sensor::kWrist);
    if (options.json) {
        const double poses = static_cast<double>(chassis + wrist);
        require_poses_within(
            "poses", static_cast<std::int64_t>(candidates.positions.size()), bases,
            options.max_poses,
            count_text(poses) + " camera poses, about " +
                bytes_text(poses * kJsonBytesPerPose) + " of JSON, " +
                hours_text(poses / kMeasuredJsonPosesPerSecond) + " at the measured " +
                rate_text(kMeasuredJsonPosesPerSecond) + " poses/s");
        const Provenance source = provenance("poses", options, inputs, &candidate);
        std::optional<AtomicFileWriter> file;
        if (!options.out.empty()) file.emplace(options.out);
        const auto write = [&](std::string_view piece) {
            if (file) {
                file->append(piece);
            } else {
                progress.clear();
                std::fwrite(piece.data(), 1, piece.size(), stdout);
            }
        };
        if (progress.enabled()) progress.start("poses: step 2 of 2, JSON");
        write_poses_json(
            source, candidates, inputs.robot, write,
            [&](std::int64_t done, std::int64_t total) { progress.update(done, total); });
        progress.clear();
        std::fflush(stdout);
        if (file) file->commit();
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
    appendf(text, "chassis     %lld distinct camera poses\n",
            static_cast<long long>(chassis));
    appendf(text, "wrist       %lld camera poses (%zu postures)\n",
            static_cast<long long>(wrist), inputs.robot.postures.size());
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
    options->max_poses = kDefaultPosesMaxPoses;
    add_max_poses_option(*command, options->max_poses, "with --json, ");
    add_out_file_option(*command, options->out);
    add_progress_options(*command, options->quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(10, setup);

}  // namespace
}  // namespace deltaseek::cli
