#include "sweep_run.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>

#include "io/atomic_file.h"

#include "progress.h"
#include "text_output.h"

namespace deltaseek::cli {
namespace {

int width_of(std::size_t value) { return static_cast<int>(std::to_string(value).size()); }

// Column widths come from the data, so the table stays aligned for any id length and
// any pose count; the minimums are those of the default scene's table.
std::string sweep_table(const std::vector<SweepPart>& sweeps,
                        const std::vector<ChangeLabel>& changes, std::int64_t rays,
                        double seconds) {
    int id_width = 26, class_width = 10, type_width = 11, count_width = 5;
    for (const ChangeLabel& change : changes) {
        id_width = std::max(id_width, static_cast<int>(change.id.size()));
        class_width =
            std::max(class_width, static_cast<int>(change.observability_class.size()));
        type_width = std::max(type_width, static_cast<int>(change.type.size()));
    }
    for (const SweepPart& c : sweeps)
        count_width = std::max(count_width, width_of(static_cast<std::size_t>(c.poses)));
    const int sensor_width = 9;
    const int column_width = sensor_width + 1 + count_width;

    std::string text;
    appendf(text, "%-*s %-*s %-*s", id_width, "change", class_width, "class", type_width,
            "type");
    for (const SweepPart& c : sweeps) {
        appendf(text, " %*s/%-*zu %6s", sensor_width, to_string(c.sensor), count_width,
                static_cast<std::size_t>(c.poses), "best V");
    }
    appendf(text, "\n");
    for (std::size_t i = 0; i < changes.size(); ++i) {
        const ChangeLabel& change = changes[i];
        appendf(text, "%-*s %-*s %-*s", id_width, change.id.c_str(), class_width,
                change.observability_class.c_str(), type_width, change.type.c_str());
        for (const SweepPart& c : sweeps) {
            appendf(text, " %*lld %6.4f", column_width,
                    static_cast<long long>(c.admissible[i]),
                    clean_zero(c.best[i].value(), 4));
        }
        appendf(text, "\n");
    }
    appendf(text,
            "counts are distinct poses with V >= %.2f; %lld occlusion rays in %.1f ms\n",
            kAdmissibleVisibility, static_cast<long long>(rays), 1000.0 * seconds);
    return text;
}

}  // namespace

void add_sweep_options(CLI::App& command, SweepOptions& options) {
    add_scene_options(command, options.scene);
    add_candidate_options(command, options.scene);
    add_output_options(command, options.scene);
    command.add_option("--sensor", options.sensor, "Embodiment: chassis, wrist or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"chassis", "wrist", "both"}));
    add_backend_option(command, options.backend);
    add_threads_option(command, options.threads);
    command.add_option("--matrix", options.matrix,
                       "Also write the pose x change V matrix to FILE (CSV)");
    add_camera_option(command, options.camera);
    add_out_file_option(command, options.scene.out);
    add_progress_options(command, options.scene.quiet);
}

SweepOutcome sweep_share(const SweepOptions& options, Share share) {
    ProgressLine progress(progress_wanted(options.scene.quiet, stderr_is_terminal()));
    SweepOutcome outcome{load_inputs(options.scene), {}, {}, 0.0, 0};
    const Inputs& inputs = outcome.inputs;
    CandidateOptions candidate = candidate_options(options.scene, inputs);
    // Tiles generate the poses they trace: any number of base poses fits (a 64-bit
    // count: the grid's own limit and --yaws keep it far below that).
    candidate.max_base_poses = std::numeric_limits<std::int64_t>::max();
    const CandidateSet candidates = generate_candidates(inputs.scene.nominal, candidate);
    require_candidates(candidates, candidate, options.scene, inputs);
    const CameraIntrinsics camera = camera_preset(inputs.robot, options.camera);
    VisibilityOptions visibility;
    visibility.backend = backend_named(options.backend);
    visibility.threads = thread_count(options.threads);

    // The matrix streams to a temporary file beside --matrix, renamed once the sweep
    // is done: memory stays O(tile), and an error leaves nothing.
    std::unique_ptr<AtomicFileWriter> matrix;
    if (!options.matrix.empty()) {
        matrix = std::make_unique<AtomicFileWriter>(options.matrix);
        matrix->append(visibility_matrix_header(inputs.scene.scenario));
    }

    const auto start = std::chrono::steady_clock::now();
    // The threads sweep whole tiles, each with a one-thread kernel call (tiled_sweep.h).
    const ChangeScorer scorer(inputs.scene, {visibility.backend, 1});
    outcome.base_poses = candidates.base_pose_count();
    const BaseRange range = range_of_share(outcome.base_poses, share);
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        if (options.sensor != "both" && options.sensor != to_string(sensor)) continue;
        progress.start(std::string("sweep ") + to_string(sensor) + " poses");
        TiledSweepOptions tiled;
        tiled.threads = visibility.threads;
        if (progress.enabled()) {
            tiled.progress = [&progress](std::int64_t done, std::int64_t total) {
                progress.update(done, total);
            };
        }
        if (matrix) {
            tiled.rows = [&](std::span<const SensorPose> poses,
                             const EvidenceCounts& counts) {
                matrix->append(
                    visibility_matrix_rows(poses, counts, candidates, inputs.robot));
            };
        }
        outcome.parts.push_back(sweep_tiled(scorer, inputs.robot, candidates, sensor,
                                            camera, range.first, range.end, tiled));
    }
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.clear();

    if (matrix) matrix->commit();
    outcome.provenance = provenance("sweep", options.scene, inputs, &candidate);
    outcome.provenance.add_option("sensor", options.sensor);
    outcome.provenance.add_option("camera", options.camera);
    return outcome;
}

std::string sweep_document(const SweepOptions& options, const Provenance& provenance,
                           const std::vector<SweepPart>& parts, const Scenario& scenario,
                           double seconds) {
    return sweep_document(options.scene.json, provenance, parts, change_labels(scenario),
                          seconds);
}

std::string sweep_document(bool json, const Provenance& provenance,
                           const std::vector<SweepPart>& parts,
                           const std::vector<ChangeLabel>& changes, double seconds) {
    if (json) return sweep_json(provenance, parts, changes, seconds);
    std::int64_t rays = 0;
    for (const SweepPart& part : parts) rays += part.stats.rays;
    return sweep_table(parts, changes, rays, seconds);
}

}  // namespace deltaseek::cli
