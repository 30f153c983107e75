#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <deltaseek/deltaseek.h>
#include <CLI/CLI.hpp>

namespace deltaseek::cli {

// The scene, robot and candidate-pose options shared by the commands.
struct SceneOptions {
    std::string manifest;
    std::string scenario;
    std::string scene_dir;
    std::string robot;
    double spacing = 1.0;
    int yaws = 4;
    std::vector<double> room;  // empty: the scene's default
    bool json = false;
    std::string out;  // --out FILE where a command writes one document
    bool quiet = false;
    // --max-poses, --max-pairs (work_limits.h): the command sets its default.
    std::int64_t max_poses = 0;
    std::int64_t max_pairs = 0;
};

void add_scene_options(CLI::App& command, SceneOptions& options);
void add_candidate_options(CLI::App& command, SceneOptions& options);
void add_output_options(CLI::App& command, SceneOptions& options);

// --threads T (1..1024) into `threads`; 0 stays the default, every core.
void add_threads_option(CLI::App& command, int& threads);
// --quiet: no progress on stderr.
void add_quiet_option(CLI::App& command, bool& quiet);
// --progress auto|always|never (progress_mode()), exclusive with `quiet` if given.
void add_progress_option(CLI::App& command, CLI::Option* quiet);
// --quiet into `quiet`, and --progress: for every command that shows progress.
void add_progress_options(CLI::App& command, bool& quiet);
// The thread count to run with: `requested` when positive, else every core.
int thread_count(int requested);

// --camera NAME (camera_preset), --backend embree|scalar, --out FILE.
void add_camera_option(CLI::App& command, std::string& camera);
void add_backend_option(CLI::App& command, std::string& backend);
VisibilityBackend backend_named(const std::string& backend);
void add_out_file_option(CLI::App& command, std::string& out);

struct Inputs {
    SceneBundle scene;
    Robot robot;
};

// Loads what the options name: the shipped Hall B scene and robot by default.
Inputs load_inputs(const SceneOptions& options);

CandidateOptions candidate_options(const SceneOptions& options, const Inputs& inputs);

// Where a JSON document comes from: the files `inputs` were read from, hashed, and
// the candidate-pose options as used (spacing, yaws, room). Commands add their own.
Provenance provenance(const std::string& command, const SceneOptions& options,
                      const Inputs& inputs, const CandidateOptions* candidates);

// Throws InputError (at --room, or the manifest) when `candidates`, generated with
// `options`, holds no position: no command has anything to compute then.
void require_candidates(const CandidateSet& candidates, const CandidateOptions& options,
                        const SceneOptions& scene, const Inputs& inputs);

// Prints a document to stdout, or writes it atomically to options.out.
void emit(const SceneOptions& options, const std::string& text);

}  // namespace deltaseek::cli
