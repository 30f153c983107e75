// deltaseek replay: evaluate a trajectory of the user's (reference-pipeline §10):
// which changes it detects, where, and the detection rate against distance driven.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <deltaseek/replay_report.h>

#include "io/atomic_file.h"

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

// Replay detects the scenario's changes: without one there is nothing to report.
const char* const kNeedsChanges =
    "replay needs changes to detect: give --scenario FILE with --manifest, or --scene "
    "DIR whose scene.yaml names a scenario";

void run(const ReplayCommandOptions& options) {
    if (!options.scene.manifest.empty() && options.scene.scenario.empty())
        throw InputError("--scenario", kNeedsChanges);
    const Inputs inputs = load_inputs(options.scene);
    if (inputs.scene.scenario.changes.empty()) {
        throw InputError(options.scene.scene_dir.empty() ? "--scenario" : "--scene",
                         std::string(kNeedsChanges) + " (this one has no changes)");
    }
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
    // --out is a report folder, as study's and compare's are (a single document goes
    // to stdout).
    if (!options.scene.out.empty()) {
        const FileSet files =
            replay_files(source, result, inputs.scene, trajectory, replay);
        std::string dir = options.scene.out;
        while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
        write_folder_atomically(dir, files);
        if (!options.scene.quiet) {
            std::fprintf(stderr, "wrote %zu files to %s (open replay.md or index.html)\n",
                         files.size(), dir.c_str());
        }
        std::cout << text;
        return;
    }
    std::cout << text;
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
    command->add_option("--out", options->scene.out,
                        "Write the report (replay.json, replay.md, index.html and "
                        "figure_detection_distance.svg) into folder DIR, atomically "
                        "(created when missing; its other files are left alone); the "
                        "text or JSON still goes to stdout");
    add_quiet_option(*command, options->scene.quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(55, setup);

}  // namespace
}  // namespace deltaseek::cli
