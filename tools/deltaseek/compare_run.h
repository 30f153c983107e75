#pragma once

// The compare command's work, shared by `deltaseek compare` and `deltaseek-mpi compare`
// (its seeds split over the ranks): options, the inputs they name, and the output.
#include <string>
#include <vector>

#include <deltaseek/comparison.h>
#include <deltaseek/deltaseek.h>
#include <CLI/CLI.hpp>

#include "progress.h"

namespace deltaseek::cli {

struct CompareOptions {
    std::string manifest, scenario, scene_dir;
    std::string storey_seed;
    std::string seeds = "5..9";
    double density = 0.2;
    double unexpected_rate = 0.05;
    double budget = 60.0;
    double spacing = 1.5;
    double far = 5.0;
    std::string sensors = "both";
    std::string arm = "all";
    std::string distance = "grid";
    std::vector<double> start;
    std::string planners;
    std::string tie_break = "index";
    int tie_seeds = 20;
    int threads = 0;
    std::string out;
    bool json = false;
    bool quiet = false;
};

// The command's description for --help.
const char* compare_description();

// Adds compare's options to `command`.
void add_compare_options(CLI::App& command, CompareOptions& options);

// What the options name: the scene, the robot and the comparison's options. Throws
// InputError for bad input.
struct CompareInputs {
    SceneBundle bundle;
    Robot robot;
    ComparisonOptions comparison;
};
CompareInputs compare_inputs(const CompareOptions& options);

// What changes the comparison's runs: the scene's and robot's files, hashed, and every
// option but --threads, --out, --json and --shard (docs/compare.md).
Provenance compare_provenance(const CompareOptions& options, const SceneBundle& bundle,
                              const Robot& robot, const ComparisonOptions& compare);

// Draws the comparison's stages on `line` as they go: "compare: runs: 40% (8 of 20),
// about 3 s left".
void show_comparison_progress(ProgressLine& line, ComparisonOptions& comparison);

// Writes --out's folder (atomically) and prints the table, or the JSON with --json;
// both JSON documents start with `provenance`.
void emit_comparison(bool json, const std::string& out, const Provenance& provenance,
                     const ComparisonResult& result);

}  // namespace deltaseek::cli
