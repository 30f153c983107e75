// deltaseek: visibility and drivable-distance engine for inspecting changes on a
// construction site. This file only dispatches to the commands and turns errors
// into exit codes: 0 ok, 2 bad input, 1 anything else.
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include <deltaseek/deltaseek.h>
#include <CLI/CLI.hpp>

#include "command_registry.h"

namespace {

// Every message the user sees is one line: line breaks inside become "; ".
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
    return line;
}

// A command-line error as one line that says where: "--ifc: is required" for an
// option, "deltaseek: The following argument was not expected: 1" for the rest.
std::string command_line_error(const CLI::App* app, const CLI::Error& error) {
    std::string text = one_line(error.what());
    if (text.rfind("--", 0) == 0) {
        const std::size_t space = text.find(' ');
        if (space != std::string::npos && text[space - 1] != ':') text.insert(space, ":");
        return text;
    }
    const std::string name = app == nullptr || app->get_parent() == nullptr
                                 ? std::string("deltaseek")
                                 : "deltaseek " + app->get_name();
    return name + ": " + text;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "deltaseek: which sensor poses of a mobile manipulator can see each change in a "
        "building, and what it costs to drive there.\n"
        "Without scene arguments every command uses the shipped Hall B scene and the "
        "Husky A300 + UR5e robot."};
    app.require_subcommand(1);
    std::string version = deltaseek::version_text();
    version.pop_back();  // CLI11 ends the line itself
    app.set_version_flag("--version", version,
                         "Print the version, the git commit and the library versions");
    // One line per error, without CLI11's "Run with --help for more information.";
    // set before the commands are added, which copy it.
    app.failure_message([](const CLI::App* command, const CLI::Error& e) {
        return command_line_error(command, e) + "\n";
    });
    deltaseek::cli::add_registered_commands(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    } catch (const deltaseek::InputError& e) {
        std::cerr << one_line(e.what()) << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "deltaseek: error: " << one_line(e.what()) << "\n";
        return 1;
    }
    return 0;
}
