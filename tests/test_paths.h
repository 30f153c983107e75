#pragma once

#include <string>

namespace deltaseek::test {

std::string source_dir();
std::string hall_b_dir();
std::string robot_path();
std::string shared_reference_dir();  // ../shared/reference/deltaseek beside the checkout
std::string cli_path();              // the built deltaseek binary

}  // namespace deltaseek::test

namespace deltaseek::test {

// Writes `content` to a fresh file under the test temp folder and returns its path.
std::string write_temp_file(const std::string& name, const std::string& content);

// Runs a shell command, returning its exit status and capturing stdout and stderr.
struct CommandResult {
    int status = -1;
    std::string out;
    std::string err;
};
CommandResult run_command(const std::string& command_line);

// Runs the built deltaseek binary with `args` (run_command of cli_path() + args).
CommandResult run_cli(const std::string& args);

// The whole content of a file ("" when it cannot be read).
std::string read_file(const std::string& path);

}  // namespace deltaseek::test
