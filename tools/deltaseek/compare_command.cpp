// deltaseek compare: every planner on every seed's sampled scenario, each route
// replayed as reference-pipeline §10 does, the §11 table and the curves over seeds.
#include <memory>

#include "command_registry.h"
#include "compare_run.h"

namespace deltaseek::cli {
namespace {

void run(const CompareOptions& options) {
    const CompareInputs inputs = compare_inputs(options);
    emit_comparison(options,
                    run_comparison(inputs.bundle, inputs.robot, inputs.comparison));
}

void setup(CLI::App& app) {
    auto options = std::make_shared<CompareOptions>();
    CLI::App* command = app.add_subcommand("compare", compare_description());
    add_compare_options(*command, *options);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(57, setup);

}  // namespace
}  // namespace deltaseek::cli
