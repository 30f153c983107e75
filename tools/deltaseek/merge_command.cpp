// deltaseek merge: the parts of a sharded sweep (`deltaseek sweep --shard K/N`) or
// comparison (`deltaseek compare --shard K/N`) back into exactly what the unsharded run
// prints (docs/sweep.md and docs/compare.md, "Shards and merge").
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <deltaseek/comparison_report.h>

#include "study/comparison_part.h"
#include "study/sweep_parts.h"

#include "command_registry.h"
#include "compare_run.h"
#include "sweep_run.h"

namespace deltaseek::cli {
namespace {

struct MergeOptions {
    std::vector<std::string> parts;
    SceneOptions output;  // json, out and quiet only
};

void merge_sweep(const MergeOptions& options, const std::vector<std::string>& texts) {
    std::vector<SweepPartFile> parts;
    for (std::size_t i = 0; i < texts.size(); ++i)
        parts.push_back(parse_sweep_part(options.parts[i], texts[i]));
    const MergedSweep merged = merge_sweep_parts(options.parts, parts);
    emit(options.output, sweep_document(options.output.json, merged.provenance,
                                        merged.parts, merged.changes, merged.seconds));
}

// As `deltaseek compare` writes: the JSON or table on stdout, and with --out DIR its
// files.
void merge_comparison(const MergeOptions& options,
                      const std::vector<std::string>& texts) {
    std::vector<ComparisonPartFile> parts;
    for (std::size_t i = 0; i < texts.size(); ++i)
        parts.push_back(parse_comparison_part(options.parts[i], texts[i]));
    // The parts share one content hash, so one provenance: the unsharded run's.
    const ComparisonResult merged = merge_comparison_parts(options.parts, parts);
    emit_comparison(options.output.json, options.output.out, parts.front().provenance,
                    merged);
}

void run(const MergeOptions& options) {
    std::vector<std::string> texts;
    for (const std::string& path : options.parts) texts.push_back(read_text_file(path));
    // The kind of the first part decides; a part of the other kind is "not a ... part".
    if (part_format_of(options.parts[0], texts[0]) == kComparisonPartFormat) {
        merge_comparison(options, texts);
    } else {
        merge_sweep(options, texts);
    }
}

void setup(CLI::App& app) {
    auto options = std::make_shared<MergeOptions>();
    CLI::App* command = app.add_subcommand(
        "merge",
        "Merge the part files of `deltaseek sweep --shard K/N` or `deltaseek compare "
        "--shard K/N` (K = 1..N, in any order) into what the unsharded run prints; "
        "refuses parts of other inputs, a missing or duplicated part, and ranges that "
        "overlap or leave a gap.");
    command->add_option("parts", options->parts, "The part files, one per shard")
        ->required();
    command->add_flag("--json", options->output.json, "Print the JSON");
    command->add_option("--out", options->output.out,
                        "Sweep parts: write the output to FILE instead of stdout, "
                        "atomically. Compare parts: write compare's files into this "
                        "folder, as compare --out does");
    add_quiet_option(*command, options->output.quiet);
    command->callback([options] { run(*options); });
}

const bool registered = register_command(31, setup);

}  // namespace
}  // namespace deltaseek::cli
