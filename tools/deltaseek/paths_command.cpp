// deltaseek paths: drivable versus straight-line distance between candidate positions.
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "command_registry.h"
#include "option_checks.h"
#include "progress.h"
#include "scene_options.h"
#include "text_output.h"
#include "work_limits.h"

namespace deltaseek::cli {
namespace {

struct PathsOptions {
    SceneOptions scene;
    double resolution = 0.06;
    int threads = 0;  // 0: every core
};

void run(const PathsOptions& options) {
    ProgressLine progress(progress_wanted(options.scene.quiet, stderr_is_terminal()));
    const Inputs inputs = load_inputs(options.scene);
    CandidateOptions candidate = candidate_options(options.scene, inputs);
    // Only the positions count here (--yaws changes nothing): the pairs are checked
    // below against --max-pairs, with the estimate.
    candidate.max_base_poses = std::numeric_limits<std::int64_t>::max();
    const CandidateSet candidates = generate_candidates(inputs.scene.nominal, candidate);
    require_candidates(candidates, candidate, options.scene, inputs);
    progress.note("paths: occupancy grid", 0.0);
    OccupancyGridOptions grid;
    grid.resolution = options.resolution;
    grid.inflation = inputs.robot.circumscribed_radius;
    const OccupancyGrid occupancy(inputs.scene.nominal, grid);
    require_pairs_within("paths", static_cast<std::int64_t>(candidates.positions.size()),
                         occupancy.cell_count(), options.scene.max_pairs);
    const DrivableDistance distance(occupancy);
    PathStatisticsOptions statistics{.threads = thread_count(options.threads)};
    if (progress.enabled()) {
        progress.start("paths: distance fields");
        statistics.progress = [&progress](std::int64_t done, std::int64_t total) {
            progress.update(done, total);
        };
    }
    const PathStatistics stats =
        path_statistics(candidates.positions, distance, statistics);
    progress.clear();
    if (options.scene.json) {
        Provenance source = provenance("paths", options.scene, inputs, &candidate);
        source.add_option("resolution", options.resolution);
        emit(options.scene, paths_json(source, stats));
        return;
    }
    const auto c = [](double value) { return clean_zero(value, 3); };
    std::string text;
    appendf(text,
            "occupancy grid %d x %d cells of %.2f m, origin (%.3f, %.3f), %.4f m "
            "inflation\n",
            occupancy.rows(), occupancy.cols(), occupancy.resolution(),
            c(occupancy.origin().x()), c(occupancy.origin().y()), occupancy.inflation());
    // The ratios are over the reachable pairs only: an unreachable pair has no
    // drivable distance, and is counted, never averaged.
    const int all_pairs = stats.pairs + stats.unreachable_pairs + stats.coincident_pairs;
    appendf(text, "%d pairs of %zu candidate positions (%d unreachable)\n", all_pairs,
            candidates.positions.size(), stats.unreachable_pairs);
    if (stats.unreachable_pairs > 0 || stats.coincident_pairs > 0) {
        appendf(text,
                "%d pairs left out of the ratios: %d unreachable (no drivable path), %d "
                "coincident\n",
                stats.unreachable_pairs + stats.coincident_pairs, stats.unreachable_pairs,
                stats.coincident_pairs);
    }
    if (stats.pairs == 0) {
        appendf(text, "drivable / straight-line distance: no reachable pair, no ratio\n");
    } else {
        appendf(text,
                "drivable / straight-line distance over the %d reachable pairs only: "
                "mean %.4f, SD %.4f, min %.4f, max %.4f\n",
                stats.pairs, stats.mean_ratio, stats.sd_ratio, stats.min_ratio,
                stats.max_ratio);
    }
    if (stats.max_pair_first >= 0) {
        const auto& a = candidates.positions[stats.max_pair_first];
        const auto& b = candidates.positions[stats.max_pair_second];
        appendf(text, "worst pair (%.3f, %.3f) -> (%.3f, %.3f)\n", c(a.x()), c(a.y()),
                c(b.x()), c(b.y()));
    }
    emit(options.scene, text);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<PathsOptions>();
    CLI::App* command = app.add_subcommand(
        "paths",
        "Drivable versus straight-line distance over every pair of candidate positions: "
        "Dijkstra on an 8-connected occupancy grid of the nominal model, obstacles "
        "inflated by the robot's circumscribed radius (docs/model.md section 6).");
    add_scene_options(*command, options->scene);
    add_candidate_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command->add_option("--resolution", options->resolution, "Grid cell size, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 10.0));
    add_threads_option(*command, options->threads);
    options->scene.max_pairs = kDefaultMaxPairs;
    add_max_pairs_option(*command, options->scene.max_pairs);
    add_out_file_option(*command, options->scene.out);
    add_progress_options(*command, options->scene.quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(40, setup);

}  // namespace
}  // namespace deltaseek::cli
