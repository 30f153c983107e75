// deltaseek study: the main job. Capability, routes and their scoring, path
// statistics and the envelope, printed as a summary or written as a report.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "io/atomic_file.h"

#include "command_registry.h"
#include "deltaseek/planner.h"
#include "option_checks.h"
#include "progress.h"
#include "scene_options.h"
#include "work_limits.h"

namespace deltaseek::cli {
namespace {

struct StudyCommandOptions {
    SceneOptions scene;
    std::string out_dir;
    std::string config = "all";
    double budget = 0.0;  // 0: the scene's default
    std::vector<double> start;
    int threads = 0;
    std::string backend = "embree";
    std::string camera = "paper";
    std::string sensing = "stations";
    std::string planner = "deviation-seeking";
    double sample_step = 0.06;
    double turn_step_deg = 5.0;
    bool quiet = false;
};

void run(const StudyCommandOptions& options) {
    const auto begin = std::chrono::steady_clock::now();
    const Inputs inputs = load_inputs(options.scene);
    StudyOptions study_options;
    study_options.candidates = candidate_options(options.scene, inputs);
    if (options.start.size() == 2) {
        study_options.candidates.start_hint = {options.start[0], options.start[1]};
    }
    // The study would refuse an empty set too; this says why, as the other commands do
    // (generating the set is cheap beside the study), and what the set would cost
    // before the study holds anything per pose or per pair.
    {
        CandidateOptions counted = study_options.candidates;
        counted.max_base_poses = std::numeric_limits<std::int64_t>::max();
        const CandidateSet candidates =
            generate_candidates(inputs.scene.nominal, counted);
        require_candidates(candidates, counted, options.scene, inputs);
        const auto positions = static_cast<std::int64_t>(candidates.positions.size());
        const std::int64_t bases = candidates.base_pose_count();
        const double poses = static_cast<double>(bases);
        require_poses_within(
            "study", positions, bases, options.scene.max_poses,
            "about " + bytes_text(poses * kStudyBytesPerBasePose) + " held, " +
                hours_text(poses / kMeasuredStudyBasePosesPerSecond) +
                " at the measured " + rate_text(kMeasuredStudyBasePosesPerSecond) +
                " base poses/s");
        OccupancyGridOptions grid_options;
        grid_options.inflation = study_options.candidates.inflation;
        OccupancyGrid occupancy(inputs.scene.nominal, grid_options);
        require_pairs_within("study", positions, occupancy.cell_count(),
                             options.scene.max_pairs);
        // A start the user gives must lie in the scene, by compare's rule: never
        // snapped to the nearest candidate from far outside.
        if (options.start.size() == 2) {
            require_free_start(DrivableDistance(std::move(occupancy)),
                               study_options.candidates.start_hint, "--start");
        }
    }
    // The limits above are the study's (--max-poses raises them), not the library's.
    study_options.candidates.max_base_poses = std::numeric_limits<std::int64_t>::max();
    study_options.route.budget =
        options.budget > 0.0 ? options.budget : inputs.scene.defaults.budget;
    if (options.config != "all") {
        study_options.configurations = {
            options.config == "chassis" ? Configuration::kChassis
            : options.config == "wrist" ? Configuration::kWrist
                                        : Configuration::kBoth};
    }
    study_options.planner = options.planner;
    study_options.visibility.backend = backend_named(options.backend);
    study_options.visibility.threads = thread_count(options.threads);
    study_options.camera = camera_preset(inputs.robot, options.camera);
    if (options.sensing == "continuous") {
        study_options.sensing = Sensing::kContinuous;
        study_options.continuous.sample_step = options.sample_step;
        study_options.continuous.turn_step =
            options.turn_step_deg * std::numbers::pi / 180.0;
    }
    // Stages without a count give the share of the stages before this one, name this
    // one and the time so far; the long stages (sweeps, distance fields) count their
    // work and estimate the time left.
    ProgressLine progress(progress_wanted(options.quiet, stderr_is_terminal()));
    if (progress.enabled()) {
        const int routes = static_cast<int>(study_options.configurations.size());
        const int stages =
            4 + routes * (study_options.sensing == Sensing::kContinuous ? 2 : 1);
        study_options.progress = [&progress, begin, stages,
                                  stage = 0](const std::string& line) mutable {
            stage = std::min(stage + 1, stages);
            progress.note(
                "study: " + std::to_string(100 * (stage - 1) / stages) + "% (stage " +
                    std::to_string(stage) + " of " + std::to_string(stages) + "), " +
                    line,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin)
                    .count());
        };
        study_options.work_progress = [&progress, label = std::string()](
                                          const std::string& stage, std::int64_t done,
                                          std::int64_t total) mutable {
            if (stage != label) progress.start(label = "study: " + stage);
            progress.update(done, total);
        };
    }
    const StudyResult study = run_study(inputs.scene, inputs.robot, study_options);
    progress.clear();
    Provenance source =
        provenance("study", options.scene, inputs, &study_options.candidates);
    source.add_option("config", options.config);
    source.add_option("budget", study_options.route.budget);
    const Eigen::Vector2d& start = study_options.candidates.start_hint;
    source.add_option("start", std::vector<double>{start.x(), start.y()});
    source.add_option("camera", options.camera);
    // Only for another planner than the paper's, so that the default output stays as it
    // was.
    if (options.planner != StudyOptions{}.planner)
        source.add_option("planner", options.planner);
    // Only when continuous, so that a stations-only study's output stays as it was.
    if (study_options.sensing == Sensing::kContinuous) {
        source.add_option("sensing", options.sensing);
        source.add_option("sample_step", options.sample_step);
        source.add_option("turn_step_deg", options.turn_step_deg);
    }

    if (!options.out_dir.empty()) {
        const FileSet files = study_files(source, study, inputs.scene, inputs.robot);
        write_folder_atomically(options.out_dir, files);
        if (!options.quiet) {
            std::fprintf(stderr, "wrote %zu files to %s (open study.md or index.html)\n",
                         files.size(), options.out_dir.c_str());
        }
    }
    if (options.scene.json) {
        std::cout << study_json(source, study, inputs.scene, inputs.robot);
    } else {
        std::cout << study_summary(study, inputs.scene);
    }
}

void setup(CLI::App& app) {
    auto options = std::make_shared<StudyCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "study",
        "The main job: which changes each embodiment (chassis camera, wrist camera, "
        "both) "
        "observes along a greedy budgeted route planned on the nominal model, which "
        "misses "
        "are capability limits and which are routing outcomes, and the drivable distance "
        "to each first observation (docs/model.md sections 4-8).");
    add_scene_options(*command, options->scene);
    add_candidate_options(*command, options->scene);
    add_output_options(*command, options->scene);
    command->add_option(
        "--out", options->out_dir,
        "Write study.json, study.csv, study.md, index.html and the SVG "
        "figures to folder DIR (created when missing; its other files are "
        "left alone)");
    command
        ->add_option("--config", options->config,
                     "Route configurations: all, chassis, wrist or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"all", "chassis", "wrist", "both"}));
    command
        ->add_option("--budget", options->budget,
                     "Route budget, metres (default: the scene's, 25)")
        ->check(positive_in_range(0.01, kCoordinateLimit));
    command
        ->add_option("--start", options->start,
                     "Start near X Y (default: the scene's, 6.4 4.5): the nearest "
                     "candidate position")
        ->expected(2)
        ->check(finite_in_range(-kCoordinateLimit, kCoordinateLimit));
    command
        ->add_option("--planner", options->planner,
                     "Route planner (docs/planners.md): deviation-seeking (the paper's "
                     "greedy planner), or a baseline: coverage (nearest base next), "
                     "frontier (most unseen 1 m cells per metre), goal-directed (towards "
                     "the farthest base)")
        ->capture_default_str()
        ->check(CLI::IsMember(planner_names()));
    command
        ->add_option("--sensing", options->sensing,
                     "Where routes sense: at their stations (the paper's model), or "
                     "continuous: also along the driven path between stations and while "
                     "turning in place at each (the planner still plans on stations; "
                     "docs/model.md section 9)")
        ->capture_default_str()
        ->check(CLI::IsMember({"stations", "continuous"}));
    command
        ->add_option("--sample-step", options->sample_step,
                     "Continuous sensing: metres of driven path between samples, above 0 "
                     "and at most 1 (0.06 is one occupancy-grid cell)")
        ->capture_default_str()
        ->check(positive_in_range(1e-3, 1.0));
    command
        ->add_option("--turn-step-deg", options->turn_step_deg,
                     "Continuous sensing: degrees between samples while turning in place "
                     "at a station, above 0 and at most 180")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 180.0));
    add_threads_option(*command, options->threads);
    options->scene.max_poses = kDefaultStudyMaxPoses;
    add_max_poses_option(*command, options->scene.max_poses);
    options->scene.max_pairs = kDefaultStudyMaxPairs;
    add_max_pairs_option(*command, options->scene.max_pairs);
    add_backend_option(*command, options->backend);
    add_camera_option(*command, options->camera);
    add_progress_option(
        *command,
        command->add_flag("--quiet", options->quiet,
                          "No progress (by default shown only when stderr is a terminal; "
                          "see --progress) and no note of the files written, on stderr"));
    command->callback([options] { run(*options); });
}

const bool registered = register_command(50, setup);

}  // namespace
}  // namespace deltaseek::cli
