// Command-line values: every rejection is one line and exit 2, and leaves no output
// file; --out FILE takes text output too; progress stays off stderr unless it is a
// terminal.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.h"

namespace deltaseek {
namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// A path for --out that does not exist yet.
std::string fresh_out(const std::string& name) {
    const std::string path = test::write_temp_file(name, "");
    std::filesystem::remove(path);
    return path;
}

struct Rejection {
    std::string args;
    std::string line;  // the whole of stderr, without its newline
};

void expect_rejected(const std::vector<Rejection>& cases) {
    for (const Rejection& c : cases) {
        const std::string out = fresh_out("rejected.out");
        const auto result = test::run_cli(c.args + " --out " + out);
        EXPECT_EQ(result.status, 2) << c.args;
        EXPECT_EQ(result.err, c.line + "\n") << c.args;
        EXPECT_TRUE(result.out.empty()) << c.args;
        EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
    }
}

TEST(CliOptions, NonFiniteValuesAreRejectedInOneLine) {
    expect_rejected({
        {"poses --spacing nan", "--spacing: must be a positive finite number, got 'nan'"},
        {"sweep --spacing inf", "--spacing: must be a positive finite number, got 'inf'"},
        {"paths --spacing 1e999",
         "--spacing: must be a positive finite number, got '1e999'"},
        {"poses --room nan -6.2 9.9 6.3", "--room: must be a finite number, got 'nan'"},
        {"study --start nan nan", "--start: must be a finite number, got 'nan'"},
        {"study --start 1.8e308 4.5", "--start: must be a finite number, got '1.8e308'"},
        {"study --budget nan", "--budget: must be a positive finite number, got 'nan'"},
        {"envelope --far nan", "--far: must be a positive finite number, got 'nan'"},
        {"paths --resolution nan",
         "--resolution: must be a positive finite number, got 'nan'"},
        {"poses --spacing abc", "--spacing: must be a number, got 'abc'"},
    });
}

TEST(CliOptions, AbsurdValuesAreRejectedWithReadableBounds) {
    expect_rejected({
        {"poses --spacing 1e-300", "--spacing: must be at least 0.01, got '1e-300'"},
        {"poses --spacing 0.001", "--spacing: must be at least 0.01, got '0.001'"},
        {"poses --spacing 1e300", "--spacing: must be at most 1000, got '1e300'"},
        // Not DBL_MAX's 309 digits over two lines.
        {"poses --spacing -1", "--spacing: must be a positive finite number, got '-1'"},
        {"poses --room -1e7 0 1 1",
         "--room: must be between -1e+06 and 1e+06, got '-1e7'"},
        {"study --start 1e300 4.5",
         "--start: must be between -1e+06 and 1e+06, got '1e300'"},
        {"study --budget 1e300", "--budget: must be at most 1e+06, got '1e300'"},
        {"paths --resolution 1e-9", "--resolution: must be at least 0.01, got '1e-9'"},
        {"envelope --far 0.1",
         "--far: must be beyond the camera's near plane at 0.3 m, got '0.1'"},
        {"poses --yaws 0", "--yaws: must be a whole number from 1 to 360, got '0'"},
        {"sweep --yaws 2.5", "--yaws: must be a whole number from 1 to 360, got '2.5'"},
        {"paths --threads 99999999999999999999",
         "--threads: must be a whole number from 1 to 1024, got '99999999999999999999'"},
    });
}

// CLI11 reads "010" as octal 8; whole numbers are decimal everywhere.
TEST(CliOptions, WholeNumbersWithALeadingZeroAreDecimal) {
    const auto padded = test::run_cli("poses --yaws 010");
    const auto plain = test::run_cli("poses --yaws 10");
    ASSERT_EQ(padded.status, 0) << padded.err;
    EXPECT_EQ(padded.out, plain.out);
    EXPECT_NE(padded.out, test::run_cli("poses --yaws 8").out);
}

TEST(CliOptions, ParserErrorsAreOneLine) {
    expect_rejected({
        {"poses --room 1 2 3", "--room: At least 4 required but received 3"},
        {"poses --bogus",
         "deltaseek poses: The following argument was not expected: --bogus"},
        {"sweep --yaws 1 1",
         "deltaseek sweep: The following argument was not expected: 1"},
        {"sweep --sensor tail", "--sensor: tail not in {chassis,wrist,both}"},
    });
    // Bare `deltaseek` prints the usage instead (cli_conventions_test.cpp).
    const auto result = test::run_cli("");
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.out.find("Subcommands:"), std::string::npos);
    const auto missing = test::run_cli("import --out x");
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err, "--ifc: is required\n");
}

// Each of the three reasons a rectangle holds no candidate is named: beside the scene
// (E10: it blamed the obstacles), between the grid points, or on obstacles only.
TEST(CliOptions, EmptyCandidateSetIsAnInputError) {
    const std::string outside =
        "--room: the room rectangle 20 20 21 21 lies outside the scene's extent (x 1.80 "
        "to 10.97, y -7.32 to 7.37 m, where the candidate grid lies): no candidate "
        "position there";
    const std::string between =
        "--room: the room rectangle 5 0 5.1 0.1 holds no point of the candidate grid (x "
        "= 1.796 + k * 1 m, y = -7.319 + k * 1 m): make it larger or the --spacing finer";
    const std::string blocked =
        "--room: no free candidate position in the room rectangle 2.7 -0.4 2.9 0.7: no "
        "point of the 1 m grid there is 0.605662 m (the robot's radius) clear of every "
        "obstacle";
    for (const auto& [room, why] :
         {std::pair{std::string("20 20 21 21"), outside},
          std::pair{std::string("5 0 5.1 0.1"), between},
          std::pair{std::string("2.7 -0.4 2.9 0.7"), blocked}}) {
        expect_rejected({
            {"poses --room " + room, why},
            {"sweep --room " + room, why},
            {"paths --room " + room, why},
            {"poses --json --room " + room, why},
        });
        const auto study = test::run_cli("study --quiet --room " + room);
        EXPECT_EQ(study.status, 2);
        EXPECT_EQ(study.err, why + "\n");
    }
}

TEST(CliOptions, OutFileTakesTextOutput) {
    for (const char* command : {"poses", "envelope", "paths"}) {
        const std::string out = fresh_out(std::string(command) + "_text.out");
        const auto to_file = test::run_cli(std::string(command) + " --out " + out);
        ASSERT_EQ(to_file.status, 0) << command << to_file.err;
        EXPECT_TRUE(to_file.out.empty()) << command;
        const auto to_stdout = test::run_cli(command);
        ASSERT_EQ(to_stdout.status, 0) << command;
        EXPECT_FALSE(to_stdout.out.empty()) << command;
        EXPECT_EQ(read_file(out), to_stdout.out) << command;
    }
    // The sweep's last line holds its run time; the table must match.
    const std::string out = fresh_out("sweep_text.out");
    const auto to_file = test::run_cli("sweep --sensor chassis --out " + out);
    ASSERT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_TRUE(to_file.out.empty());
    const std::string text = read_file(out);
    EXPECT_EQ(text.rfind("change ", 0), 0u) << text;
    EXPECT_NE(
        text.find(
            "T1-pallet-stack            trivial    unexpected               30 0.3333"),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("occlusion rays in"), std::string::npos);
}

TEST(CliOptions, TextOutputHasNoNegativeZero) {
    for (const char* command : {"poses", "envelope", "paths", "sweep"}) {
        const auto result = test::run_cli(command);
        ASSERT_EQ(result.status, 0) << command << result.err;
        EXPECT_EQ(result.out.find("-0.0"), std::string::npos) << command << result.out;
    }
}

TEST(CliOptions, SweepTableStaysAlignedPastOneHundredThousandPoses) {
    const auto result = test::run_cli("sweep --sensor chassis --spacing 0.1 --yaws 36");
    ASSERT_EQ(result.status, 0) << result.err;
    std::istringstream lines(result.out);
    std::string header;
    std::getline(lines, header);
    ASSERT_NE(header.find("chassis/"), std::string::npos) << header;
    const std::size_t poses = std::stoul(
        header.substr(header.find("chassis/") + std::string("chassis/").size()));
    ASSERT_GT(poses, 100000u);
    int rows = 0;
    for (std::string line; std::getline(lines, line) && line.rfind("counts", 0) != 0;) {
        EXPECT_EQ(line.size(), header.size()) << header << "\n" << line;
        // The count column ends where the header's pose count does.
        ++rows;
    }
    EXPECT_EQ(rows, 8);
}

TEST(CliOptions, NoProgressWhenStderrIsNotATerminal) {
    for (const char* command : {"poses", "sweep --sensor chassis", "paths", "study"}) {
        const auto result = test::run_cli(command);
        ASSERT_EQ(result.status, 0) << command << result.err;
        EXPECT_TRUE(result.err.empty()) << command << ": " << result.err;
    }
}

// script(1) gives the command a terminal; skipped where util-linux's script is missing.
TEST(CliOptions, ProgressOnATerminalUnlessQuiet) {
    if (std::system("command -v script >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "no script(1)";
    const auto on_terminal = [](const std::string& args) {
        return test::run_command("script -qec '" + test::cli_path() + " " + args +
                                 " >/dev/null' /dev/null");
    };
    auto result = on_terminal("sweep --sensor chassis");
    ASSERT_EQ(result.status, 0) << result.out;
    EXPECT_NE(result.out.find("sweep chassis poses: 0% (0 of 240), estimating time left"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("\r\033[K"), std::string::npos) << "the line is erased";
    result = on_terminal("paths");
    ASSERT_EQ(result.status, 0) << result.out;
    EXPECT_NE(result.out.find("paths: distance fields: 0% (0 of 59)"), std::string::npos)
        << result.out;
    result = on_terminal("study --config chassis");
    ASSERT_EQ(result.status, 0) << result.out;
    EXPECT_NE(result.out.find("study: 0% (stage 1 of 5), candidates: 60 positions"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("study: 80% (stage 5 of 5), route chassis"),
              std::string::npos)
        << result.out;
    for (const char* quiet : {"sweep --sensor chassis --quiet", "paths --quiet",
                              "poses --quiet", "study --quiet"}) {
        result = on_terminal(quiet);
        ASSERT_EQ(result.status, 0) << quiet << result.out;
        EXPECT_TRUE(result.out.empty()) << quiet << ": " << result.out;
    }
}

}  // namespace
}  // namespace deltaseek
