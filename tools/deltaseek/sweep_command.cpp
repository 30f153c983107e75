// deltaseek sweep: the exhaustive capability of each embodiment, |Q_e| per change.
#include <chrono>
#include <cstdio>
#include <memory>

#include "command_registry.h"
#include "scene_options.h"

namespace deltaseek::cli {
namespace {

struct SweepOptions {
    SceneOptions scene;
    std::string sensor = "both";
    std::string backend = "embree";
    int threads = 0;  // 0: every core
    std::string matrix;
    std::string camera = "paper";
};

void print_table(const std::vector<Capability>& sweeps, const Scenario& scenario,
                 std::int64_t rays, double seconds) {
    std::printf("%-26s %-10s %-11s", "change", "class", "type");
    for (const Capability& c : sweeps) {
        std::printf(" %9s/%-5zu %6s", to_string(c.sensor), c.poses.size(), "best V");
    }
    std::printf("\n");
    for (std::size_t i = 0; i < scenario.changes.size(); ++i) {
        const Change& change = scenario.changes[i];
        std::printf("%-26s %-10s %-11s", change.id.c_str(),
                    change.observability_class.c_str(), to_string(change.type));
        for (const Capability& c : sweeps) {
            std::printf(" %15d %6.4f", c.admissible_counts[i], c.best[i]);
        }
        std::printf("\n");
    }
    std::printf(
        "counts are distinct poses with V >= %.2f; %lld occlusion rays in %.1f ms\n",
        kAdmissibleVisibility, static_cast<long long>(rays), 1000.0 * seconds);
}

void run(const SweepOptions& options) {
    const Inputs inputs = load_inputs(options.scene);
    const CandidateOptions candidate_settings = candidate_options(options.scene, inputs);
    const CandidateSet candidates =
        generate_candidates(inputs.scene.nominal, candidate_settings);
    const CameraIntrinsics camera = camera_preset(inputs.robot, options.camera);
    VisibilityOptions visibility;
    visibility.backend = backend_named(options.backend);
    visibility.threads = thread_count(options.threads);

    const auto start = std::chrono::steady_clock::now();
    const VisibilityEngine actual(inputs.scene.actual, visibility);
    std::vector<Capability> sweeps;
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        if (options.sensor != "both" && options.sensor != to_string(sensor)) continue;
        sweeps.push_back(sweep_capability(inputs.scene, inputs.robot, candidates, sensor,
                                          actual, camera));
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    if (!options.matrix.empty()) {
        write_file_atomically(options.matrix,
                              visibility_matrix_csv(sweeps, candidates, inputs.robot,
                                                    inputs.scene.scenario));
    }
    if (options.scene.json) {
        Provenance source =
            provenance("sweep", options.scene, inputs, &candidate_settings);
        source.add_option("sensor", options.sensor);
        source.add_option("camera", options.camera);
        emit(options.scene, sweep_json(source, sweeps, inputs.scene.scenario, seconds));
        return;
    }
    std::int64_t rays = 0;
    for (const Capability& c : sweeps) rays += c.stats.rays;
    print_table(sweeps, inputs.scene.scenario, rays, seconds);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<SweepOptions>();
    CLI::App* command = app.add_subcommand(
        "sweep",
        "Exhaustive capability: for every change, the number of distinct sensor poses "
        "that observe it admissibly (V >= 0.05) and the best V, by ray tracing every "
        "candidate pose against the as-built scene (reference-model section 5).");
    add_scene_options(*command, options->scene);
    add_candidate_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command->add_option("--sensor", options->sensor, "Embodiment: chassis, wrist or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"chassis", "wrist", "both"}));
    add_backend_option(*command, options->backend);
    add_threads_option(*command, options->threads);
    command->add_option("--matrix", options->matrix,
                        "Also write the pose x change V matrix to FILE (CSV)");
    add_camera_option(*command, options->camera);
    add_out_file_option(*command, options->scene.out);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(30, setup);

}  // namespace
}  // namespace deltaseek::cli
