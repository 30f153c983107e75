// The command-line contract: JSON documents, exit status 2 with one
// "FILE:LINE: what" line on bad input, and no output file left behind.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace deltaseek {
namespace {

TEST(Cli, PosesJsonContract) {
    const auto result = test::run_cli("poses --json");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::json::parse(result.out);
    EXPECT_EQ(doc["positions"], 60);
    EXPECT_EQ(doc["base_poses"], 240);
    EXPECT_EQ(doc["sensor_poses"]["chassis"], 240);
    EXPECT_EQ(doc["sensor_poses"]["wrist"], 1200);
    EXPECT_NEAR(doc["start"][0].get<double>(), 6.796, 5e-4);
    EXPECT_NEAR(doc["start"][1].get<double>(), 4.681, 5e-4);
    ASSERT_EQ(doc["poses"].size(), 1440u);
    const auto& wrist = doc["poses"][240];
    EXPECT_EQ(wrist["sensor"], "wrist");
    EXPECT_EQ(wrist["posture"], "forward");
    EXPECT_EQ(wrist["base"].size(), 3u);
    EXPECT_EQ(wrist["xyz"].size(), 3u);
}

TEST(Cli, PosesOptions) {
    const auto result =
        test::run_cli("poses --json --spacing 0.5 --yaws 16 --room 2.9 -6.2 9.9 6.3");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::json::parse(result.out);
    EXPECT_EQ(doc["base_poses"].get<int>(), 16 * doc["positions"].get<int>());
}

TEST(Cli, ManifestWithoutRoomUsesTheWholeScene) {
    const std::string dir = test::hall_b_dir();
    const auto result =
        test::run_cli("poses --json --manifest " + dir + "/nominal.yaml --scenario " +
                      dir + "/changes.yaml");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_GT(nlohmann::json::parse(result.out)["positions"].get<int>(), 60);
}

TEST(Cli, EnvelopeJsonContract) {
    const auto result = test::run_cli("envelope --json");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::json::parse(result.out);
    EXPECT_DOUBLE_EQ(doc["far"].get<double>(), 5.0);
    EXPECT_NEAR(doc["ceiling"].get<double>(), 2.44, 5e-3);
    EXPECT_NEAR(doc["chassis"]["height"].get<double>(), 0.4175, 1e-4);
    EXPECT_NEAR(doc["chassis"]["reach"].get<double>(), 2.238, 1e-3);
    EXPECT_NEAR(doc["wrist_reach"].get<double>(), 4.627, 1e-3);
    EXPECT_NEAR(doc["band"].get<double>(), 0.20, 5e-3);
    EXPECT_LT(doc["numeric_max_error"].get<double>(), 3e-3);
    ASSERT_EQ(doc["wrist"].size(), 5u);
    EXPECT_EQ(doc["wrist"][1]["posture"], "raised");
    EXPECT_NEAR(doc["wrist"][1]["height"].get<double>(), 1.019, 5e-4);
}

TEST(Cli, EnvelopeFarOption) {
    const auto result = test::run_cli("envelope --json --far 3");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(result.out)["far"].get<double>(), 3.0);
}

TEST(Cli, EveryCommandHasHelp) {
    for (const char* command :
         {"", "poses ", "envelope ", "sweep ", "paths ", "study "}) {
        const auto result = test::run_cli(std::string(command) + "--help");
        EXPECT_EQ(result.status, 0) << command;
        EXPECT_NE(result.out.find("Usage"), std::string::npos) << command;
    }
}

TEST(Cli, BadInputExitsTwoWithOneLocatedLineAndWritesNothing) {
    const std::string manifest =
        test::write_temp_file("cli_bad.yaml",
                              "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: "
                              "[0, 0]}\n    geometry: {type: box, size: [1, 1, 1]}\n");
    const std::string out = manifest + ".json";
    const auto result =
        test::run_cli("poses --json --manifest " + manifest + " --out " + out);
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err, manifest + ":4: element 'a': 'xyz' needs 3 numbers, got 2\n");
    EXPECT_TRUE(result.out.empty());
    EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, BadScenarioAndBadFlags) {
    const std::string dir = test::hall_b_dir();
    const std::string scenario = test::write_temp_file(
        "cli_bad_scenario.yaml",
        "scenario: {id: x}\ndeviations:\n  - {id: c, type: melted, target: x}\n");
    auto result =
        test::run_cli("poses --manifest " + dir + "/nominal.yaml --scenario " + scenario);
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find(scenario + ":3: change 'c': unknown change type 'melted'"),
              std::string::npos)
        << result.err;
    result = test::run_cli("poses --spacing -1");
    EXPECT_EQ(result.status, 2);
    result = test::run_cli("poses --room 1 2 3");
    EXPECT_EQ(result.status, 2);
    result = test::run_cli("poses --scene /nonexistent");
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err, "/nonexistent: scene folder not found\n");
    result = test::run_cli("frobnicate");
    EXPECT_EQ(result.status, 2);
}

}  // namespace
}  // namespace deltaseek
