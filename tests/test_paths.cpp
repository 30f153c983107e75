#include "test_paths.h"

#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace deltaseek::test {
namespace {

std::filesystem::path temp_root() {
    static const std::filesystem::path root = [] {
        auto dir = std::filesystem::temp_directory_path() /
                   ("deltaseek_tests_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir);
        return dir;
    }();
    return root;
}

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

std::string source_dir() { return DELTASEEK_SOURCE_DIR; }
std::string hall_b_dir() { return source_dir() + "/scenes/hall_b"; }
std::string robot_path() { return source_dir() + "/scenes/robots/husky_a300_ur5e.yaml"; }
std::string shared_reference_dir() {
    return source_dir() + "/../shared/reference/deltaseek";
}
std::string cli_path() { return DELTASEEK_CLI_PATH; }

std::string write_temp_file(const std::string& name, const std::string& content) {
    const auto path = temp_root() / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path) << content;
    return path.string();
}

CommandResult run_command(const std::string& command_line) {
    static int counter = 0;
    const auto out = temp_root() / ("cmd" + std::to_string(++counter) + ".out");
    const auto err = temp_root() / ("cmd" + std::to_string(counter) + ".err");
    const std::string full = command_line + " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(full.c_str());
    CommandResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = slurp(out);
    result.err = slurp(err);
    return result;
}

CommandResult run_cli(const std::string& args) {
    return run_command(cli_path() + " " + args);
}

std::string read_file(const std::string& path) { return slurp(path); }

}  // namespace deltaseek::test
