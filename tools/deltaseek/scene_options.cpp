#include "scene_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "io/atomic_file.h"

#include "option_checks.h"
#include "progress.h"

namespace deltaseek::cli {

void add_scene_options(CLI::App& command, SceneOptions& options) {
    auto* manifest = command
                         .add_option("--manifest", options.manifest,
                                     "Scene manifest YAML (schema_version 1). Default: "
                                     "the shipped Hall B scene")
                         ->check(CLI::ExistingFile);
    command
        .add_option("--scenario", options.scenario,
                    "Change scenario YAML applied to --manifest (deviations[])")
        ->check(CLI::ExistingFile)
        ->needs(manifest);
    command
        .add_option("--scene", options.scene_dir,
                    "Scene folder holding scene.yaml (manifest, scenario, robot, study "
                    "defaults)")
        ->excludes(manifest);
    command.add_option("--robot", options.robot,
                       "Robot description YAML. Default: the scene's robot, else "
                       "scenes/robots/husky_a300_ur5e.yaml");
}

void add_candidate_options(CLI::App& command, SceneOptions& options) {
    // 0.01 m is a sanity floor; the engine's pose-count limit bounds the rest.
    command.add_option("--spacing", options.spacing, "Candidate grid step, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command
        .add_option("--yaws", options.yaws, "Equally spaced base headings per position")
        ->capture_default_str()
        ->transform(whole_in_range(1, 360));
    command
        .add_option("--room", options.room,
                    "Candidate-pose rectangle X0 Y0 X1 Y1, metres. Default: the scene's "
                    "(Hall B: 2.9 -6.2 9.9 6.3); a --manifest without it uses every "
                    "free grid position")
        ->expected(4)
        ->check(finite_in_range(-kCoordinateLimit, kCoordinateLimit));
}

void add_output_options(CLI::App& command, SceneOptions& options) {
    command.add_flag("--json", options.json, "Print the machine-readable JSON document");
}

Inputs load_inputs(const SceneOptions& options) {
    Inputs inputs;
    if (!options.manifest.empty()) {
        inputs.scene = load_scene_files(options.manifest, options.scenario);
    } else {
        inputs.scene = load_scene_folder(options.scene_dir.empty() ? default_scene_dir()
                                                                   : options.scene_dir);
    }
    std::string robot = options.robot;
    if (robot.empty()) robot = inputs.scene.robot_path;
    if (robot.empty()) robot = default_robot_path();
    inputs.robot = load_robot(robot);
    return inputs;
}

CandidateOptions candidate_options(const SceneOptions& options, const Inputs& inputs) {
    CandidateOptions candidates;
    candidates.spacing = options.spacing;
    candidates.yaws = options.yaws;
    candidates.inflation = inputs.robot.circumscribed_radius;
    candidates.room = inputs.scene.defaults.room;
    if (options.room.size() == 4) {
        if (options.room[0] >= options.room[2] || options.room[1] >= options.room[3]) {
            throw InputError("--room", "needs X0 < X1 and Y0 < Y1");
        }
        candidates.room = std::array<double, 4>{options.room[0], options.room[1],
                                                options.room[2], options.room[3]};
    }
    if (inputs.scene.defaults.start) candidates.start_hint = *inputs.scene.defaults.start;
    return candidates;
}

void add_threads_option(CLI::App& command, int& threads) {
    command.add_option("--threads", threads, "Threads (default: every core)")
        ->transform(whole_in_range(1, 1024));
}

void add_quiet_option(CLI::App& command, bool& quiet) {
    command.add_flag("--quiet", quiet,
                     "No progress on stderr (shown only when stderr is a terminal)");
}

void add_progress_option(CLI::App& command, CLI::Option* quiet) {
    auto* progress =
        command
            .add_option_function<std::string>(
                "--progress",
                [](const std::string& mode) {
                    progress_mode() = mode == "always"  ? ProgressMode::kAlways
                                      : mode == "never" ? ProgressMode::kNever
                                                        : ProgressMode::kAuto;
                },
                "Progress on stderr: auto (default: only when stderr is a terminal, one "
                "line redrawn), always (also into a file or pipe, e.g. a batch log, as "
                "plain lines) or never (as --quiet)")
            ->check(CLI::IsMember({"auto", "always", "never"}));
    if (quiet != nullptr) progress->excludes(quiet);
}

void add_progress_options(CLI::App& command, bool& quiet) {
    add_progress_option(
        command, command.add_flag("--quiet", quiet,
                                  "No progress on stderr (by default shown only when "
                                  "stderr is a terminal; see --progress)"));
}

int thread_count(int requested) {
    return requested > 0
               ? requested
               : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void add_camera_option(CLI::App& command, std::string& camera) {
    // The presets are the robot file's (camera_presets), so they are checked when it
    // is read, not here.
    command
        .add_option("--camera", camera,
                    "Camera preset: paper (default) or one of the robot file's "
                    "camera_presets (the shipped robot has d455)")
        ->capture_default_str();
}

void add_backend_option(CLI::App& command, std::string& backend) {
    command
        .add_option("--backend", backend,
                    "Ray tracer: embree (BVH, default) or scalar (exact brute force)")
        ->capture_default_str()
        ->check(CLI::IsMember({"embree", "scalar"}));
}

VisibilityBackend backend_named(const std::string& backend) {
    return from_string<VisibilityBackend>(backend);  // checked by add_backend_option
}

void add_out_file_option(CLI::App& command, std::string& out) {
    command.add_option("--out", out,
                       "Write the output (text, or JSON with --json) to FILE instead of "
                       "stdout, atomically: on error FILE is left as it was");
}

void require_candidates(const CandidateSet& candidates, const CandidateOptions& options,
                        const SceneOptions& scene, const Inputs& inputs) {
    if (!candidates.positions.empty()) return;
    // Blame what chose the rectangle: --room, the scene's defaults, or the manifest.
    std::string where = inputs.scene.nominal.path;
    std::string area = "the scene";
    if (options.room) {
        const std::array<double, 4>& r = *options.room;
        area = "the room rectangle " + readable_number(r[0]) + " " +
               readable_number(r[1]) + " " + readable_number(r[2]) + " " +
               readable_number(r[3]);
        if (scene.room.size() == 4) {
            where = "--room";
        } else if (scene.manifest.empty()) {
            where = (scene.scene_dir.empty() ? default_scene_dir() : scene.scene_dir) +
                    "/scene.yaml";
        }
    }
    if (options.room && !inputs.scene.nominal.elements.empty()) {
        // A rectangle beside the candidate grid's extent holds no grid point at all,
        // obstacles or not.
        const Eigen::AlignedBox2d extent =
            candidate_grid_extent(inputs.scene.nominal, options);
        const Eigen::Vector2d lo = extent.min();
        const Eigen::Vector2d hi = extent.max();
        const std::array<double, 4>& r = *options.room;
        if (r[2] < lo.x() || r[0] > hi.x() || r[3] < lo.y() || r[1] > hi.y()) {
            char extent[160];
            std::snprintf(extent, sizeof extent, "x %.2f to %.2f, y %.2f to %.2f m",
                          lo.x(), hi.x(), lo.y(), hi.y());
            throw InputError(where, area + " lies outside the scene's extent (" + extent +
                                        ", where the candidate grid lies): no candidate "
                                        "position there");
        }
    }
    if (options.room) {
        // Grid points x = x0 + i * spacing, y = y0 + j * spacing: none may fall inside a
        // rectangle narrower than the spacing.
        const std::array<double, 4>& r = *options.room;
        const Eigen::Vector2d& o = candidates.grid_origin;
        const double s = options.spacing;
        const bool none_in_x =
            std::ceil((r[0] - o.x()) / s - 1e-9) > std::floor((r[2] - o.x()) / s + 1e-9);
        const bool none_in_y =
            std::ceil((r[1] - o.y()) / s - 1e-9) > std::floor((r[3] - o.y()) / s + 1e-9);
        if (none_in_x || none_in_y) {
            char grid[160];
            std::snprintf(grid, sizeof grid, "x = %.3f + k * %s m, y = %.3f + k * %s m",
                          o.x(), readable_number(s).c_str(), o.y(),
                          readable_number(s).c_str());
            throw InputError(where, area + " holds no point of the candidate grid (" +
                                        grid +
                                        "): make it larger or the --spacing finer");
        }
    }
    throw InputError(where, "no free candidate position in " + area +
                                ": no point of the " + readable_number(options.spacing) +
                                " m grid there is " + readable_number(options.inflation) +
                                " m (the robot's radius) clear of every obstacle");
}

Provenance provenance(const std::string& command, const SceneOptions& options,
                      const Inputs& inputs, const CandidateOptions* candidates) {
    Provenance result = provenance_of(command, inputs.scene, inputs.robot);
    if (candidates != nullptr) {
        result.add_option("spacing", options.spacing);
        result.add_option("yaws", std::int64_t{options.yaws});
        if (candidates->room) {
            const auto& r = *candidates->room;
            result.add_option("room", std::vector<double>{r[0], r[1], r[2], r[3]});
        } else {
            result.add_option("room", std::string("whole scene"));
        }
    }
    return result;
}

void emit(const SceneOptions& options, const std::string& text) {
    if (options.out.empty()) {
        std::cout << text;
    } else {
        write_file_atomically(options.out, text);
    }
}

}  // namespace deltaseek::cli
