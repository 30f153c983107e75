// deltaseek sweep: the exhaustive capability of each embodiment, |Q_e| per change.
#include <memory>

#include "command_registry.h"
#include "sweep_run.h"

namespace deltaseek::cli {
namespace {

void run(const SweepOptions& options) {
    const SweepOutcome outcome = sweep_share(options);
    emit(options.scene, sweep_document(options, outcome.provenance, outcome.parts,
                                       outcome.inputs.scene.scenario, outcome.seconds));
}

void setup(CLI::App& app) {
    auto options = std::make_shared<SweepOptions>();
    CLI::App* command = app.add_subcommand(
        "sweep",
        "Exhaustive capability: for every change, the number of distinct sensor poses "
        "that observe it admissibly (V >= 0.05) and the best V, by ray tracing every "
        "candidate pose against the as-built scene (docs/model.md section 5).");
    add_sweep_options(*command, *options);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(30, setup);

}  // namespace
}  // namespace deltaseek::cli
