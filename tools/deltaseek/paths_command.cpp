// deltaseek paths: drivable versus straight-line distance between candidate positions.
#include <cstdio>
#include <memory>

#include "command_registry.h"
#include "scene_options.h"

namespace deltaseek::cli {
namespace {

struct PathsOptions {
    SceneOptions scene;
    double resolution = 0.06;
    int threads = 0;  // 0: every core
};

void run(const PathsOptions& options) {
    const Inputs inputs = load_inputs(options.scene);
    const CandidateOptions candidate_settings = candidate_options(options.scene, inputs);
    const CandidateSet candidates =
        generate_candidates(inputs.scene.nominal, candidate_settings);
    OccupancyGridOptions grid;
    grid.resolution = options.resolution;
    grid.inflation = inputs.robot.circumscribed_radius;
    const OccupancyGrid occupancy(inputs.scene.nominal, grid);
    const DrivableDistance distance(occupancy);
    const PathStatistics stats = path_statistics(
        candidates.positions, distance, {.threads = thread_count(options.threads)});
    if (options.scene.json) {
        Provenance source =
            provenance("paths", options.scene, inputs, &candidate_settings);
        source.add_option("resolution", options.resolution);
        emit(options.scene, paths_json(source, stats));
        return;
    }
    std::printf(
        "occupancy grid %d x %d cells of %.2f m, origin (%.3f, %.3f), %.3f m inflation\n",
        occupancy.rows(), occupancy.cols(), occupancy.resolution(),
        occupancy.origin().x(), occupancy.origin().y(), occupancy.inflation());
    std::printf("%d pairs of %zu candidate positions (%d unreachable)\n", stats.pairs,
                candidates.positions.size(), stats.unreachable_pairs);
    std::printf(
        "drivable / straight-line distance: mean %.4f, SD %.4f, min %.4f, max %.4f\n",
        stats.mean_ratio, stats.sd_ratio, stats.min_ratio, stats.max_ratio);
    if (stats.max_pair_first >= 0) {
        const auto& a = candidates.positions[stats.max_pair_first];
        const auto& b = candidates.positions[stats.max_pair_second];
        std::printf("worst pair (%.3f, %.3f) -> (%.3f, %.3f)\n", a.x(), a.y(), b.x(),
                    b.y());
    }
}

void setup(CLI::App& app) {
    auto options = std::make_shared<PathsOptions>();
    CLI::App* command = app.add_subcommand(
        "paths",
        "Drivable versus straight-line distance over every pair of candidate positions: "
        "Dijkstra on an 8-connected occupancy grid of the nominal model, obstacles "
        "inflated by the robot's circumscribed radius (reference-model section 6).");
    add_scene_options(*command, options->scene);
    add_candidate_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command->add_option("--resolution", options->resolution, "Grid cell size, metres")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    add_threads_option(*command, options->threads);
    add_out_file_option(*command, options->scene.out);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(40, setup);

}  // namespace
}  // namespace deltaseek::cli
