// deltaseek generate: benchmark data (a synthetic storey, a seeded change scenario,
// Gazebo worlds with their ground truth), reproducible to the bit.
#include "generate_command.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "command_registry.h"

namespace deltaseek::cli {
namespace {

std::vector<std::pair<int, GenerateSetup>>& registry() {
    static std::vector<std::pair<int, GenerateSetup>> kinds;
    return kinds;
}

void setup(CLI::App& app) {
    CLI::App* generate = app.add_subcommand("generate",
                                            "Benchmark data, reproducible to the bit: a "
                                            "synthetic corridor-and-rooms storey, a "
                                            "seeded change scenario for any manifest, "
                                            "and Gazebo SDF worlds with their ground "
                                            "truth (docs/generate.md).");
    generate->require_subcommand(1);
    auto kinds = registry();
    std::stable_sort(kinds.begin(), kinds.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [order, add] : kinds) add(*generate);
}

const bool registered = register_command(70, setup);

}  // namespace

bool register_generate_command(int order, GenerateSetup setup) {
    registry().emplace_back(order, setup);
    return true;
}

}  // namespace deltaseek::cli
