// deltaseek replay: evaluate a trajectory of the user's (reference-pipeline §10):
// which changes it detects, where, and the detection rate against distance driven.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <deltaseek/replay_report.h>

#include "command_registry.h"
#include "option_checks.h"
#include "scene_options.h"

namespace deltaseek::cli {
namespace {

struct ReplayCommandOptions {
    SceneOptions scene;
    std::string trajectory;
    std::string sensors = "both";
    std::string distance = "grid";
    double far = 0.0;  // 0: the robot's camera far cutoff
    std::string camera = "paper";
    int threads = 0;
};

// --out names a folder when it ends with '/' or is an existing folder; else a file.
bool names_folder(const std::string& out) {
    std::error_code ec;
    return !out.empty() && (out.back() == '/' || std::filesystem::is_directory(out, ec));
}

void run(const ReplayCommandOptions& options) {
    const Inputs inputs = load_inputs(options.scene);
    const Trajectory trajectory = load_trajectory(options.trajectory);
    ReplayOptions replay;
    replay.sensors = options.sensors == "chassis" ? Configuration::kChassis
                     : options.sensors == "wrist" ? Configuration::kWrist
                                                  : Configuration::kBoth;
    replay.distance =
        options.distance == "euclidean" ? TravelModel::kEuclidean : TravelModel::kGrid;
    replay.camera = camera_preset(inputs.robot, options.camera);
    if (options.far > 0.0) {
        if (!(options.far > replay.camera.near)) {
            throw InputError("--far", "must be beyond the camera's near plane at " +
                                          readable_number(replay.camera.near) +
                                          " m, got '" + readable_number(options.far) +
                                          "'");
        }
        replay.camera.far = options.far;
    }
    replay.inflation = inputs.robot.circumscribed_radius;
    replay.visibility.threads = thread_count(options.threads);
    const ReplayResult result = evaluate_trajectory(inputs.scene, trajectory, replay);

    Provenance source = provenance("replay", options.scene, inputs, nullptr);
    source.add_file("trajectory", options.trajectory);
    source.add_option("sensors", options.sensors);
    source.add_option("distance", options.distance);
    source.add_option("camera", options.camera);
    source.add_option("far", replay.camera.far);

    const std::string text =
        options.scene.json ? replay_json(source, result)
                           : replay_markdown(result, inputs.scene, trajectory, replay);
    if (names_folder(options.scene.out)) {
        const FileSet files =
            replay_files(source, result, inputs.scene, trajectory, replay);
        std::string dir = options.scene.out;
        while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
        write_folder_atomically(dir, files);
        if (!options.scene.quiet) {
            std::fprintf(stderr, "wrote %zu files to %s (open replay.md)\n", files.size(),
                         dir.c_str());
        }
        std::cout << text;
        return;
    }
    emit(options.scene, text);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<ReplayCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "replay",
        "Evaluate a trajectory (reference schema: viewpoints with base, camera and "
        "optional wrist/chassis sensor poses) against a scene's changes: the first "
        "viewpoint that detects each change, the distance driven to it and the "
        "detection rate at 25/50/75/100 % of the total distance (docs/replay.md).");
    command->add_option("--trajectory", options->trajectory, "Trajectory YAML")
        ->required();
    add_scene_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command
        ->add_option("--sensors", options->sensors,
                     "Active cameras: chassis, wrist or both. A viewpoint without a "
                     "`sensors` mapping has one camera, the wrist")
        ->capture_default_str()
        ->check(CLI::IsMember({"chassis", "wrist", "both"}));
    command
        ->add_option("--distance", options->distance,
                     "Leg length: grid (drivable, obstacles inflated by the robot's "
                     "radius) or euclidean (straight line, as the reference's CLI)")
        ->capture_default_str()
        ->check(CLI::IsMember({"grid", "euclidean"}));
    command
        ->add_option("--far", options->far,
                     "Axial far cutoff of the cameras, metres (default: the robot's, "
                     "5; the reference's evaluate_run uses 6)")
        ->check(positive_in_range(0.01, 1000.0));
    add_camera_option(*command, options->camera);
    add_threads_option(*command, options->threads);
    command->add_option(
        "--out", options->scene.out,
        "Write to FILE (the text, or JSON with --json), atomically; or, "
        "when it ends with / or is a folder, write replay.json, "
        "replay.md, index.html and figure_detection_distance.svg into that folder");
    add_quiet_option(*command, options->scene.quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(55, setup);

}  // namespace
}  // namespace deltaseek::cli
