// deltaseek compare: every planner on every seed's sampled scenario, each route
// replayed as reference-pipeline §10 does, the §11 table and the curves over seeds.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <deltaseek/comparison.h>
#include <deltaseek/deltaseek.h>

#include "io/atomic_file.h"
#include "io/build_info.h"
#include "study/comparison_part.h"

#include "command_registry.h"
#include "compare_run.h"
#include "option_checks.h"
#include "scene_options.h"

namespace deltaseek::cli {
namespace {

// --shard K/N: the runs of share K of the seeds, as a part file at --out FILE (or
// stdout) for `deltaseek merge`.
void run_shard(const CompareOptions& options, const std::string& shard,
               const SceneBundle& bundle, const Robot& robot, ComparisonOptions compare,
               ProgressLine& progress) {
    const Share share = shard_named(shard);
    ComparisonPartFile part;
    part.share = share;
    part.provenance = compare_provenance(options, bundle, robot, compare);
    part.content_hash = comparison_content_hash(part.provenance, share.count);
    part.deltaseek_version = build_info().version;
    part.deltaseek_commit = build_info().commit;
    part.seeds = comparison_seeds(bundle, compare);
    if (static_cast<std::size_t>(share.count) > part.seeds.size()) {
        throw InputError("--shard", "N must be at most the number of seeds (" +
                                        std::to_string(part.seeds.size()) + "), got '" +
                                        shard + "'");
    }
    part.ties = random_tie_orders(compare);
    const BaseRange range =
        range_of_share(static_cast<std::int64_t>(part.seeds.size()), share);
    compare.seeds.assign(part.seeds.begin() + range.first,
                         part.seeds.begin() + range.end);
    part.result = run_comparison(bundle, robot, compare);
    progress.clear();
    part.result.summary.clear();
    const std::string text = comparison_part_json(part);
    if (options.out.empty()) {
        std::cout << text;
    } else {
        write_file_atomically(options.out, text);
    }
}

void run(const CompareOptions& options, const std::string& shard) {
    if (!shard.empty()) shard_named(shard);  // before any loading
    CompareInputs inputs = compare_inputs(options);
    ProgressLine progress(progress_wanted(options.quiet, stderr_is_terminal()));
    show_comparison_progress(progress, inputs.comparison);
    if (!shard.empty()) {
        run_shard(options, shard, inputs.bundle, inputs.robot,
                  std::move(inputs.comparison), progress);
        return;
    }
    const ComparisonResult result =
        run_comparison(inputs.bundle, inputs.robot, inputs.comparison);
    progress.clear();
    emit_comparison(
        options.json, options.out,
        compare_provenance(options, inputs.bundle, inputs.robot, inputs.comparison),
        result);
}

void setup(CLI::App& app) {
    auto options = std::make_shared<CompareOptions>();
    auto shard = std::make_shared<std::string>();
    CLI::App* command = app.add_subcommand("compare", compare_description());
    add_compare_options(*command, *options);
    // Not in add_compare_options: deltaseek-mpi compare splits the seeds over its ranks.
    command->add_option(
        "--shard", *shard,
        "Run only share K of N of the seeds and write its exact part file "
        "(JSON) to --out FILE or stdout, for `deltaseek merge` "
        "(docs/compare.md)");
    command->callback([options, shard] { run(*options, *shard); });
}

const bool registered = register_command(57, setup);

}  // namespace
}  // namespace deltaseek::cli
