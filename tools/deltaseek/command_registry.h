#pragma once

#include <CLI/CLI.hpp>

namespace deltaseek::cli {

// Each command lives in its own <name>_command.cpp and registers itself at start-up
// with a static `const bool registered = register_command(...)`. `order` sorts the
// commands in --help.
using CommandSetup = void (*)(CLI::App& app);
bool register_command(int order, CommandSetup setup);

// Adds every registered command to the top-level app, in order.
void add_registered_commands(CLI::App& app);

}  // namespace deltaseek::cli
