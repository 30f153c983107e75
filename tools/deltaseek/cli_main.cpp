#include "cli_main.h"

#include <algorithm>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <deltaseek/deltaseek.h>

#include "io/build_info.h"

#include "command_registry.h"
#include "progress.h"

namespace deltaseek::cli {
namespace {

// A command-line error as one line that says where: "--ifc: is required" for an
// option, "deltaseek sweep: The following argument was not expected: 1" for the rest.
std::string command_line_error(const std::string& program, const CLI::App* app,
                               const CLI::Error& error) {
    std::string text = one_line(error.what());
    if (text.rfind("--", 0) == 0) {
        const std::size_t space = text.find(' ');
        if (space != std::string::npos && text[space - 1] != ':') text.insert(space, ":");
        return text;
    }
    // Name the command that was being parsed: CLI11 reports a missing positional of a
    // subcommand on the top-level app.
    std::string name = program;
    if (app != nullptr && app->get_parent() != nullptr) {
        name += " " + app->get_name();
    } else if (app != nullptr) {
        for (const CLI::App* command = app; command != nullptr;) {
            const auto chosen = command->get_subcommands();
            command = chosen.empty() ? nullptr : chosen.front();
            if (command != nullptr) name += " " + command->get_name();
        }
    }
    return name + ": " + text;
}

const char* const kDescription =
    "deltaseek: which sensor poses of a mobile manipulator can see each change in a "
    "building, and what it costs to drive there.\n"
    "Without scene arguments every command uses the shipped Hall B scene and the "
    "Husky A300 + UR5e robot.";

// The commands of `app`, in --help order.
std::vector<std::string> command_names(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* command : app.get_subcommands({}))
        names.push_back(command->get_name());
    return names;
}

}  // namespace

// Every message the user sees is one line: line breaks inside become "; ". A word
// longer than twice kMaxQuotedValue is a value echoed whole (CLI11's own messages:
// "--config: aaaa... not in {...}"): it is cut as quote_value() cuts values.
std::string one_line(const std::string& message) {
    std::string line;
    bool gap = false;
    for (const char c : message) {
        if (c == '\n' || c == '\r') {
            gap = !line.empty();
            continue;
        }
        if (gap) line += "; ";
        gap = false;
        line += c;
    }
    std::string cut;
    std::size_t word = 0;
    for (std::size_t i = 0; i <= line.size(); ++i) {
        if (i < line.size() && line[i] != ' ') continue;
        const std::string_view piece(line.data() + word, i - word);
        cut += piece.size() > 2 * kMaxQuotedValue ? cut_value(piece) : std::string(piece);
        if (i < line.size()) cut += ' ';
        word = i + 1;
    }
    return cut;
}

CliResult run_commands(int argc, char** argv, const CliProgram& program) {
    // The program's own name in "Usage:", not argv[0]'s path.
    CLI::App app{program.description, program.name};
    app.require_subcommand(1);
    std::string version = version_text();
    version.pop_back();  // CLI11 ends the line itself
    app.set_version_flag("--version", version,
                         "Print the version, the git commit and the library versions");
    // One line per error, without CLI11's "Run with --help for more information.";
    // set before the commands are added, which copy it.
    const std::string name = program.name;
    app.failure_message([name](const CLI::App* command, const CLI::Error& e) {
        return command_line_error(name, command, e);
    });
    program.add_commands(app);
    progress_mode() = ProgressMode::kAuto;  // until --progress says otherwise
    std::ostringstream discarded;
    std::ostream& out = program.prints_help ? std::cout : discarded;
    // Bare `deltaseek` is a usage error that shows the usage (as git does); an unknown
    // command is named, with the ones there are. Options before the command go to
    // CLI11 as usual (--help, --version).
    const std::vector<std::string> commands = command_names(app);
    if (argc < 2) {
        out << app.help();
        return {2, ""};
    }
    if (argv[1][0] != '-' &&
        std::find(commands.begin(), commands.end(), argv[1]) == commands.end()) {
        std::string known;
        for (const std::string& name : commands)
            known += (known.empty() ? "" : ", ") + name;
        return {2, program.name + ": unknown command '" + one_line(argv[1]) +
                       "' (commands: " + known + ")"};
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return {app.exit(e, out), ""};
    } catch (const CLI::CallForAllHelp& e) {
        return {app.exit(e, out), ""};
    } catch (const CLI::CallForVersion& e) {
        return {app.exit(e, out), ""};
    } catch (const CLI::ParseError& e) {
        std::ostringstream error;
        app.exit(e, out, error);
        return {2, error.str()};
    } catch (const InputError& e) {
        return {2, one_line(e.what())};
    } catch (const std::exception& e) {
        return {1, program.name + ": error: " + one_line(e.what())};
    }
    return {0, ""};
}

int run_cli(int argc, char** argv) {
    const CliResult result = run_commands(
        argc, argv, {"deltaseek", kDescription, add_registered_commands, true});
    if (!result.error.empty()) std::cerr << result.error << "\n";
    return result.exit_code;
}

}  // namespace deltaseek::cli
