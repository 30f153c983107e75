// deltaseek generate scenario: a seeded change scenario for a manifest, drawn as the
// reference sampler draws it (reference-pipeline §4).
#include <climits>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <deltaseek/change_sampler.h>
#include <deltaseek/deltaseek.h>
#include <deltaseek/scenario_writer.h>

#include "generate_command.h"
#include "option_checks.h"

namespace deltaseek::cli {
namespace {

struct ScenarioOptions {
    std::string manifest;
    std::string out;
    // Read as text and converted in base 10: CLI11 2.1 reads integers with strtoll
    // base 0, so "010" would be 8 where Python's int("010") is 10.
    std::string seed;
    SamplerOptions sampler;
    std::vector<double> displacement{0.15, 0.60};
    std::vector<double> rotation{0.10, 0.45};
    std::vector<double> scale{0.15, 0.45};
    std::string types = "displaced,rotated,missing,resized";
    bool quiet = false;
};

// "displaced, rotated" -> {"displaced", "rotated"}: entries trimmed, empty ones
// skipped.
std::vector<std::string> split_types(const std::string& text) {
    std::vector<std::string> types;
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find(',', start);
        if (end == std::string::npos) end = text.size();
        std::string type = text.substr(start, end - start);
        const std::size_t first = type.find_first_not_of(" \t");
        if (first != std::string::npos) {
            type = type.substr(first, type.find_last_not_of(" \t") - first + 1);
            types.push_back(type);
        }
        start = end + 1;
    }
    return types;
}

void run(ScenarioOptions& options) {
    SamplerOptions& sampler = options.sampler;
    sampler.seed = static_cast<int>(std::strtoll(options.seed.c_str(), nullptr, 10));
    sampler.displacement_range = {options.displacement[0], options.displacement[1]};
    sampler.rotation_range = {options.rotation[0], options.rotation[1]};
    sampler.scale_range = {options.scale[0], options.scale[1]};
    sampler.types = split_types(options.types);
    const Scene nominal = load_manifest(options.manifest);
    const Scenario scenario = sample_changes(nominal, sampler);
    write_scenario(scenario, options.out);
    if (options.quiet) return;
    std::size_t unexpected = 0;
    for (const Change& change : scenario.changes)
        unexpected += change.type == ChangeType::kUnexpected ? 1 : 0;
    std::cerr << "generate scenario: wrote " << options.out << ": "
              << scenario.changes.size() << " deviations ("
              << scenario.changes.size() - unexpected << " modifying, " << unexpected
              << " unexpected) from " << nominal.elements.size() << " elements, seed "
              << scenario.seed << "\n";
}

// MIN MAX, each in [0, max]; MIN > MAX is refused by the sampler.
void add_range(CLI::App& command, const char* name, std::vector<double>& range,
               double max, const std::string& what) {
    command.add_option(name, range, what)
        ->expected(2)
        ->capture_default_str()
        ->check(finite_in_range(0.0, max));
}

void setup(CLI::App& generate) {
    auto options = std::make_shared<ScenarioOptions>();
    CLI::App* command = generate.add_subcommand(
        "scenario",
        "A seeded change scenario for a manifest, drawn value for value as the "
        "reference sampler (deviation_sampler.py) draws it: its stream is CPython's "
        "random.Random(SEED), emulated exactly. round(DENSITY x N) elements (N = the "
        "manifest's element count, rounding half to even) are picked by random.sample "
        "and, in id order, each gets a type (weights displaced 0.4, rotated, missing and "
        "resized 0.2), a severity in [0.2, 0.95] and its parameters; then "
        "round(RATE x N) unexpected boxes (0.35-0.9 m cubes, 1-2.5 m from a random "
        "element, on the floor) are added. Nothing is checked against walls: objects "
        "may overlap. The same manifest and options always give the same file. "
        "Writes a change scenario (deviations[]) that --scenario of the other commands "
        "and `generate world` read; exit status 2 on bad input, with nothing written "
        "(docs/generate.md).\n"
        "Example (the reference's ERS scenario):\n"
        "  deltaseek generate scenario --manifest ers_nominal.yaml --seed 1 --density "
        "0.2 --id ers_d20_s1 --out ers_deviations.yaml");
    command
        ->add_option("--manifest", options->manifest,
                     "Nominal scene manifest YAML (schema_version 1) to sample from; it "
                     "must hold at least one element")
        ->required()
        ->check(CLI::ExistingFile);
    command
        ->add_option("--seed", options->seed,
                     "Seed of the random stream, a whole number from 0 to 2147483647 "
                     "(the reference's default is 0; we ask for it)")
        ->type_name("INT")
        ->required()
        ->transform(whole_in_range(0, INT_MAX));
    command
        ->add_option("--density", options->sampler.density,
                     "Share of the elements that change, 0 to 1")
        ->capture_default_str()
        ->check(finite_in_range(0.0, 1.0));
    command
        ->add_option("--unexpected-rate", options->sampler.unexpected_rate,
                     "Unexpected objects per element (round(RATE x N) objects), 0 to "
                     "1000")
        ->capture_default_str()
        ->check(finite_in_range(0.0, 1000.0));
    add_range(*command, "--displacement-range", options->displacement, 1000.0,
              "MIN MAX of a displacement, metres: its horizontal length m is uniform in "
              "[MIN, MAX] in a uniform direction, its vertical part uniform in "
              "+-m/4");
    add_range(*command, "--rotation-range", options->rotation, 2.0 * std::numbers::pi,
              "MIN MAX of a rotation, radians: its yaw is +-m, m uniform in [MIN, "
              "MAX], roll and pitch uniform in +-m/10");
    add_range(*command, "--scale-range", options->scale, 10.0,
              "MIN MAX of a resize: one random axis is scaled by 1 - c or 1 + c, c "
              "uniform in [MIN, MAX] (a factor <= 0.1 becomes 1 + c)");
    command
        ->add_option("--types", options->types,
                     "Comma-separated change types to draw from: displaced, rotated, "
                     "missing, resized ('unexpected' is ignored: --unexpected-rate "
                     "adds those)")
        ->capture_default_str();
    command->add_option("--id", options->sampler.id, "Scenario id")
        ->capture_default_str();
    command
        ->add_option("--out", options->out,
                     "Scenario YAML to write, atomically: on error FILE is left as it "
                     "was")
        ->required();
    command->add_flag("--quiet", options->quiet, "No summary line on stderr");
    command->callback([options] { run(*options); });
}

const bool registered = register_generate_command(20, setup);

}  // namespace
}  // namespace deltaseek::cli
