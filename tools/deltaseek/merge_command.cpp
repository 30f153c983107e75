// deltaseek merge: the parts of a sharded sweep (`deltaseek sweep --shard K/N`) back
// into exactly what the unsharded sweep prints (docs/sweep.md, "Shards and merge").
#include <memory>
#include <string>
#include <vector>

#include "command_registry.h"
#include "sweep_run.h"

namespace deltaseek::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> parts;
    SceneOptions output;  // json, out and quiet only
};

void run(const MergeOptions& options) {
    std::vector<SweepPartFile> parts;
    parts.reserve(options.parts.size());
    for (const std::string& path : options.parts) parts.push_back(read_sweep_part(path));
    const MergedSweep merged = merge_sweep_parts(options.parts, parts);
    emit(options.output, sweep_document(options.output.json, merged.provenance,
                                        merged.parts, merged.changes, merged.seconds));
}

void setup(CLI::App& app) {
    auto options = std::make_shared<MergeOptions>();
    CLI::App* command = app.add_subcommand(
        "merge",
        "Merge the part files of `deltaseek sweep --shard K/N` (K = 1..N, in any order) "
        "into what the unsharded sweep prints; refuses parts of other inputs, a missing "
        "or duplicated part, and ranges that overlap or leave a gap.");
    command->add_option("parts", options->parts, "The part files, one per shard")
        ->required();
    command->add_flag("--json", options->output.json, "Print the sweep's JSON");
    add_out_file_option(*command, options->output.out);
    add_quiet_option(*command, options->output.quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(31, setup);

}  // namespace
}  // namespace deltaseek::cli
