// deltaseek sweep: the exhaustive capability of each embodiment, |Q_e| per change.
// With --shard K/N, the exact part of share K of N, for `deltaseek merge`.
#include <memory>

#include "io/build_info.h"
#include "study/sweep_parts.h"

#include "command_registry.h"
#include "option_checks.h"
#include "sweep_run.h"

namespace deltaseek::cli {
namespace {

void run(const SweepOptions& options, const std::string& shard) {
    if (shard.empty()) {
        const SweepOutcome outcome = sweep_share(options);
        emit(options.scene,
             sweep_document(options, outcome.provenance, outcome.parts,
                            outcome.inputs.scene.scenario, outcome.seconds));
        return;
    }
    const Share share = shard_named(shard);
    const SweepOutcome outcome = sweep_share(options, share);
    SweepPartFile part;
    part.share = share;
    part.content_hash =
        sweep_content_hash(outcome.provenance, options.backend, share.count);
    part.deltaseek_version = build_info().version;
    part.deltaseek_commit = build_info().commit;
    part.backend = options.backend;
    part.provenance = outcome.provenance;
    part.changes = change_labels(outcome.inputs.scene.scenario);
    part.seconds = outcome.seconds;
    part.base_poses.assign(outcome.parts.size(), outcome.base_poses);
    part.parts = outcome.parts;
    emit(options.scene, sweep_part_json(part));
}

void setup(CLI::App& app) {
    auto options = std::make_shared<SweepOptions>();
    auto shard = std::make_shared<std::string>();
    CLI::App* command = app.add_subcommand(
        "sweep",
        "Exhaustive capability: for every change, the number of distinct sensor poses "
        "that observe it admissibly (V >= 0.05) and the best V, by ray tracing every "
        "candidate pose against the as-built scene (docs/model.md section 5).");
    add_sweep_options(*command, *options);
    command->add_option("--shard", *shard,
                        "Sweep only share K of N of the base poses and write its exact "
                        "part file (JSON) for `deltaseek merge` (docs/sweep.md)");
    command->callback([options, shard] { run(*options, *shard); });
}

const bool registered = register_command(30, setup);

}  // namespace
}  // namespace deltaseek::cli
