// What every command shares: the command list and unknown commands, --progress and
// --quiet, provenance paths that do not depend on the checkout, and the envelope's
// band (user trial 3, E5, E9, E12, E15).
#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

TEST(CliConventions, BareDeltaseekPrintsTheUsageWithTheCommands) {
    const auto result = test::run_cli("");
    EXPECT_EQ(result.status, 2);  // a usage error, as git's bare `git` (1) is
    EXPECT_EQ(result.out.rfind("deltaseek: which sensor poses", 0), 0u) << result.out;
    EXPECT_NE(result.out.find("Usage: deltaseek [OPTIONS] SUBCOMMAND"), std::string::npos)
        << result.out;
    for (const char* command : {"poses", "envelope", "sweep", "paths", "study", "replay",
                                "compare", "merge", "import", "generate"}) {
        EXPECT_NE(result.out.find(std::string("\n  ") + command + " "), std::string::npos)
            << command;
    }
}

TEST(CliConventions, AnUnknownCommandIsNamedWithTheCommandsThereAre) {
    const auto result = test::run_cli("frobnicate --json");
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(
        result.err.rfind("deltaseek: unknown command 'frobnicate' (commands: poses, "
                         "envelope, ",
                         0),
        0u)
        << result.err;
    EXPECT_NE(result.err.find("compare"), std::string::npos);
    EXPECT_EQ(result.err.substr(result.err.size() - 2), ")\n");
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
}

TEST(CliConventions, UsageNamesTheProgramNotItsPath) {
    for (const char* args : {"--help", "poses --help", "generate storey --help"}) {
        const auto result = test::run_cli(args);
        ASSERT_EQ(result.status, 0) << args;
        const std::size_t usage = result.out.find("Usage: ");
        ASSERT_NE(usage, std::string::npos) << args;
        EXPECT_EQ(result.out.compare(usage, 17, "Usage: deltaseek "), 0)
            << args << ": " << result.out.substr(usage, 80);
    }
}

// compare on Hall B's own scenario: one run per planner, a few seconds.
std::string hall_b_compare() {
    const std::string dir = test::hall_b_dir();
    return "compare --manifest " + dir + "/nominal.yaml --scenario " + dir +
           "/changes.yaml --threads 2";
}

TEST(CliConventions, CompareShowsProgressIntoALogWhenAsked) {
    const auto plain = test::run_cli(hall_b_compare());
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(plain.err, "");  // not a terminal: silent by default
    const auto logged = test::run_cli(hall_b_compare() + " --progress always");
    ASSERT_EQ(logged.status, 0) << logged.err;
    EXPECT_EQ(logged.out, plain.out);  // the output is the same bytes
    EXPECT_EQ(logged.err.find('\r'), std::string::npos) << logged.err;
    EXPECT_EQ(logged.err.find('\033'), std::string::npos) << logged.err;
    EXPECT_NE(logged.err.find("compare: pose visibility: 0% (0 of 1)"), std::string::npos)
        << logged.err;
    EXPECT_NE(logged.err.find("compare: runs: 100% (4 of 4), done\n"), std::string::npos)
        << logged.err;
    for (const char* off : {" --progress never", " --quiet", " --progress auto"}) {
        const auto quiet = test::run_cli(hall_b_compare() + off);
        ASSERT_EQ(quiet.status, 0) << off << quiet.err;
        EXPECT_EQ(quiet.err, "") << off;
        EXPECT_EQ(quiet.out, plain.out) << off;
    }
}

TEST(CliConventions, EveryCommandWithProgressTakesTheOption) {
    const auto sweep = test::run_cli("sweep --sensor chassis --progress always");
    ASSERT_EQ(sweep.status, 0) << sweep.err;
    EXPECT_NE(sweep.err.find("sweep chassis poses: 100% (240 of 240), done\n"),
              std::string::npos)
        << sweep.err;
    const auto paths = test::run_cli("paths --progress always");
    ASSERT_EQ(paths.status, 0) << paths.err;
    EXPECT_NE(paths.err.find("paths: distance fields: 100%"), std::string::npos)
        << paths.err;
    const auto study = test::run_cli("study --config chassis --progress always");
    ASSERT_EQ(study.status, 0) << study.err;
    EXPECT_NE(study.err.find("study: 0% (stage 1 of "), std::string::npos) << study.err;
    for (const char* command : {"poses", "sweep", "paths", "study", "compare"}) {
        const auto help = test::run_cli(std::string(command) + " --help");
        EXPECT_NE(help.out.find("--progress"), std::string::npos) << command;
        const auto both =
            test::run_cli(std::string(command) + " --quiet --progress always");
        EXPECT_EQ(both.status, 2) << command;
        EXPECT_NE(both.err.find("excludes"), std::string::npos) << command << both.err;
        const auto bad = test::run_cli(std::string(command) + " --progress sometimes");
        EXPECT_EQ(bad.status, 2) << command;
        EXPECT_EQ(bad.err, "--progress: sometimes not in {auto,always,never}\n")
            << command;
    }
}

TEST(CliConventions, NoNegativeWristOnlyBand) {
    // The d455 at 6 m: the chassis camera reaches above the ceiling, so there is no
    // band only the wrist sees.
    auto result = test::run_cli("envelope --far 6 --camera d455 --json");
    ASSERT_EQ(result.status, 0) << result.err;
    json doc = json::parse(result.out);
    EXPECT_EQ(doc["band"].get<double>(), 0.0);
    EXPECT_EQ(doc["higher_reach"], "equal");
    EXPECT_GT(doc["chassis"]["reach"].get<double>(), doc["ceiling"].get<double>());
    result = test::run_cli("envelope --far 6 --camera d455");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.out.find("band -"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("no wrist-only band: the chassis camera already reaches "
                              "the ceiling ("),
              std::string::npos)
        << result.out;
    // The paper's Hall B numbers stay as they were.
    result = test::run_cli("envelope --json");
    ASSERT_EQ(result.status, 0) << result.err;
    doc = json::parse(result.out);
    EXPECT_EQ(doc["chassis"]["reach"].get<double>(), 2.2382);
    EXPECT_EQ(doc["wrist_reach"].get<double>(), 4.6267);
    EXPECT_EQ(doc["band"].get<double>(), 0.2002);
    EXPECT_EQ(doc["higher_reach"], "wrist");
    result = test::run_cli("envelope");
    EXPECT_NE(
        result.out.find("wrist-only band 0.2002 m between the chassis reach and the "
                        "ceiling\n"),
        std::string::npos)
        << result.out;
}

// A copy of the shipped Hall B scene and robot under `root`, as scene/ and robots/.
void copy_scene(const fs::path& root) {
    fs::remove_all(root);
    fs::create_directories(root);
    const fs::path scenes = fs::path(test::source_dir()) / "scenes";
    fs::copy(scenes / "hall_b", root / "hall_b", fs::copy_options::recursive);
    fs::copy(scenes / "robots", root / "robots", fs::copy_options::recursive);
}

TEST(CliConventions, ProvenancePathsDoNotDependOnTheCheckout) {
    const fs::path base =
        fs::path(test::write_temp_file("checkouts/probe", "")).parent_path();
    const fs::path a = base / "first" / "work";
    const fs::path b = base / "second_checkout" / "deeper" / "work";
    copy_scene(a);
    copy_scene(b);
    std::string outputs[2];
    for (int i = 0; i < 2; ++i) {
        const fs::path& root = i == 0 ? a : b;
        // Given relative in one run and absolute in the other: the same bytes.
        const std::string scene = i == 0 ? "hall_b" : (root / "hall_b").string();
        const auto result =
            test::run_command("cd " + root.string() + " && " + test::cli_path() +
                              " study --scene " + scene + " --config chassis --json");
        ASSERT_EQ(result.status, 0) << result.err;
        outputs[i] = result.out;
    }
    EXPECT_EQ(outputs[0], outputs[1]);
    const json doc = json::parse(outputs[0]);
    std::vector<std::string> paths;
    for (const auto& file : doc["inputs"]["files"]) paths.push_back(file["path"]);
    EXPECT_EQ(paths, (std::vector<std::string>{"hall_b/scene.yaml", "hall_b/nominal.yaml",
                                               "hall_b/changes.yaml",
                                               "robots/husky_a300_ur5e.yaml"}));
    // A file outside the working folder keeps its absolute path.
    const auto outside = test::run_command("cd " + (a / "hall_b").string() + " && " +
                                           test::cli_path() + " poses --json --robot " +
                                           (b / "robots/husky_a300_ur5e.yaml").string());
    ASSERT_EQ(outside.status, 0) << outside.err;
    const json files = json::parse(outside.out)["inputs"]["files"];
    EXPECT_EQ(files.back()["path"], (b / "robots/husky_a300_ur5e.yaml").string());
}

}  // namespace
}  // namespace deltaseek
