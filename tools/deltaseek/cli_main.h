#pragma once

// The command-line program around the commands: parsing, dispatch and the exit codes
// (0 ok, 2 bad input, 1 anything else), shared by `deltaseek` and `deltaseek-mpi`.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace deltaseek::cli {

// A program built on the commands.
struct CliProgram {
    std::string name = "deltaseek";  // in messages: "deltaseek sweep: ..."
    std::string description;         // the first lines of --help
    std::function<void(CLI::App&)> add_commands;
    bool prints_help = true;  // --help and --version to stdout; false: discarded
};

// How one run ended: the exit code, and for 1 and 2 the one line for stderr (no
// newline), not yet printed.
struct CliResult {
    int exit_code = 0;
    std::string error;
};

// Parses argv and runs the command it names. Prints help and version (when
// program.prints_help), never the error: the caller does.
CliResult run_commands(int argc, char** argv, const CliProgram& program);

// `message` on one line: its line breaks become "; ".
std::string one_line(const std::string& message);

// deltaseek's main: every registered command, the error line on stderr.
int run_cli(int argc, char** argv);

}  // namespace deltaseek::cli
