#pragma once

#include <CLI/CLI.hpp>

namespace deltaseek::cli {

// `deltaseek generate` holds one subcommand per kind of benchmark data (storey,
// scenario, world). Each lives in its own generate_<kind>_command.cpp and registers
// itself like the top-level commands do; `order` sorts them in --help.
using GenerateSetup = void (*)(CLI::App& generate);
bool register_generate_command(int order, GenerateSetup setup);

}  // namespace deltaseek::cli
