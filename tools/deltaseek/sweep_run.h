#pragma once

// The sweep command's work, shared by `deltaseek sweep` (all of it, or one --shard),
// `deltaseek merge` and `deltaseek-mpi sweep` (one share per rank): options, sweeping
// one share of the base poses, and printing the result.
#include <string>
#include <vector>

#include <deltaseek/deltaseek.h>
#include <CLI/CLI.hpp>

#include "scene_options.h"

namespace deltaseek::cli {

struct SweepOptions {
    SceneOptions scene;
    std::string sensor = "both";
    std::string backend = "embree";
    int threads = 0;  // 0: every core
    std::string matrix;
    std::string camera = "paper";
};

// Adds the sweep's options (scene, candidates, output, sensor, backend, threads,
// matrix, camera, out, quiet) to `command`.
void add_sweep_options(CLI::App& command, SweepOptions& options);

// What one sweep of one share computed: the inputs it read, where its document comes
// from, one part per embodiment over the share's base poses, and the sweep time.
struct SweepOutcome {
    Inputs inputs;
    Provenance provenance;
    std::vector<SweepPart> parts;
    double seconds = 0.0;
    std::int64_t base_poses = 0;  // every base pose of the candidates, not the share's
};

// Sweeps share `share` of the base poses (range_of_share() of each embodiment's base
// poses), streaming --matrix rows of that share. Throws InputError for bad input.
SweepOutcome sweep_share(const SweepOptions& options, Share share = {});

// The sweep's document over every base pose: the table, or JSON with --json.
std::string sweep_document(const SweepOptions& options, const Provenance& provenance,
                           const std::vector<SweepPart>& parts, const Scenario& scenario,
                           double seconds);

// The same from the changes' labels (change_labels()), as `deltaseek merge` prints it.
std::string sweep_document(bool json, const Provenance& provenance,
                           const std::vector<SweepPart>& parts,
                           const std::vector<ChangeLabel>& changes, double seconds);

}  // namespace deltaseek::cli
