#include "command_registry.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace deltaseek::cli {
namespace {

std::vector<std::pair<int, CommandSetup>>& registry() {
    static std::vector<std::pair<int, CommandSetup>> commands;
    return commands;
}

}  // namespace

bool register_command(int order, CommandSetup setup) {
    registry().emplace_back(order, setup);
    return true;
}

void add_registered_commands(CLI::App& app) {
    auto commands = registry();
    std::stable_sort(commands.begin(), commands.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [order, setup] : commands) setup(app);
}

}  // namespace deltaseek::cli
