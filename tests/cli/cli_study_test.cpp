// The sweep, paths and study commands' contracts.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace deltaseek {
namespace {

TEST(CliSweep, ChassisJsonContract) {
    const auto result = test::run_cli("sweep --sensor chassis --json");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::ordered_json::parse(result.out);
    EXPECT_EQ(doc["sensor"], "chassis");
    EXPECT_EQ(doc["distinct_poses"], 240);
    EXPECT_GT(doc["rays"].get<int>(), 0);
    EXPECT_EQ(doc["counts"]["T1-pallet-stack"], 30);
    EXPECT_EQ(doc["counts"]["I2-standing-panel"], 14);
    EXPECT_EQ(doc["counts"]["H1-rack-tote"], 0);
    EXPECT_NEAR(doc["best"]["T1-pallet-stack"].get<double>(), 0.3333, 1e-4);
    EXPECT_TRUE(doc.contains("seconds"));
    // Scenario order.
    EXPECT_EQ(doc["counts"].begin().key(), "T1-pallet-stack");
}

TEST(CliSweep, BothWithMatrixAndThreadsAgree) {
    const std::string matrix = test::write_temp_file("sweep_matrix.csv", "");
    std::filesystem::remove(matrix);
    const auto one =
        test::run_cli("sweep --sensor both --json --threads 1 --matrix " + matrix);
    ASSERT_EQ(one.status, 0) << one.err;
    const auto two =
        test::run_cli("sweep --sensor both --json --threads 2 --backend scalar");
    ASSERT_EQ(two.status, 0) << two.err;
    auto a = nlohmann::json::parse(one.out);
    auto b = nlohmann::json::parse(two.out);
    EXPECT_EQ(a["distinct_poses"], 1440);
    EXPECT_EQ(a["counts"], b["counts"]);
    EXPECT_EQ(a["per_sensor"]["wrist"]["distinct_poses"], 1200);
    std::ifstream csv(matrix);
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header.rfind("sensor,base_x,base_y,base_yaw,posture,T1-pallet-stack", 0),
              0u);
    int rows = 0;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_EQ(rows, 1440);
}

// --matrix streams to a temporary file: a folder that cannot take it fails before any
// tracing, with the one line of any unwritable output, and leaves nothing behind.
TEST(CliSweep, MatrixIntoAMissingFolderFailsAndWritesNothing) {
    const std::string out = test::write_temp_file("sweep_matrix_out.json", "");
    std::filesystem::remove(out);
    const auto result =
        test::run_cli("sweep --json --matrix /nonexistent-deltaseek/m.csv --out " + out);
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(
        result.err,
        "/nonexistent-deltaseek/m.csv: cannot write: folder '/nonexistent-deltaseek' "
        "does not exist\n");
    EXPECT_TRUE(result.out.empty());
    EXPECT_FALSE(std::filesystem::exists(out));
}

// The streamed matrix is the same file at any thread count, one row per pose.
TEST(CliSweep, StreamedMatrixIsTheSameAtAnyThreadCount) {
    const std::string one = test::write_temp_file("sweep_matrix_t1.csv", "");
    const std::string two = test::write_temp_file("sweep_matrix_t2.csv", "");
    ASSERT_EQ(
        test::run_cli("sweep --quiet --threads 1 --spacing 0.5 --matrix " + one).status,
        0);
    ASSERT_EQ(
        test::run_cli("sweep --quiet --threads 2 --spacing 0.5 --matrix " + two).status,
        0);
    const std::string a = test::read_file(one);
    EXPECT_EQ(a, test::read_file(two));
    EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 1441);
}

TEST(CliPaths, JsonContract) {
    const auto result = test::run_cli("paths --json");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::json::parse(result.out);
    EXPECT_EQ(doc["pairs"], 1770);
    EXPECT_NEAR(doc["ratio_mean"].get<double>(), 1.045, 2e-3);
    EXPECT_NEAR(doc["ratio_sd"].get<double>(), 0.037, 2e-3);
    EXPECT_NEAR(doc["ratio_max"].get<double>(), 1.39, 1e-2);
    EXPECT_DOUBLE_EQ(doc["resolution"].get<double>(), 0.06);
    EXPECT_DOUBLE_EQ(doc["inflation"].get<double>(), 0.6057);
}

TEST(CliStudy, SummaryNamesCapabilityAndRoutingMisses) {
    const auto result = test::run_cli("study --quiet");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_TRUE(result.err.empty()) << result.err;
    EXPECT_NE(result.out.find("chassis route: observes 5 of 8"), std::string::npos)
        << result.out;
    // Stops (where the base halts) and viewpoints (camera poses) by their names.
    EXPECT_NE(result.out.find("chassis route: observes 5 of 8 (11 stops, 75 viewpoints, "
                              "24.59 m driven"),
              std::string::npos)
        << result.out;
    EXPECT_EQ(result.out.find(" stations,"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("wrist route: observes 8 of 8"), std::string::npos);
    EXPECT_NE(result.out.find("H1-rack-tote             missed: capability limit"),
              std::string::npos);
    EXPECT_NE(result.out.find("I2-standing-panel        missed: routing outcome, "
                              "admissible from 14 of 240"),
              std::string::npos);
}

TEST(CliStudy, JsonContractAndOutFolder) {
    const std::string dir = test::write_temp_file("study_out/.keep", "");
    std::filesystem::remove_all(std::filesystem::path(dir).parent_path());
    const std::string out = std::filesystem::path(dir).parent_path().string();
    const auto result = test::run_cli("study --json --out " + out);
    ASSERT_EQ(result.status, 0) << result.err;
    // No progress off a terminal: stderr holds only the note of the files written.
    EXPECT_EQ(result.err.find("capability sweep"), std::string::npos) << result.err;
    EXPECT_EQ(result.err.rfind("wrote ", 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    const auto doc = nlohmann::json::parse(result.out);
    const auto& chassis = doc["configurations"]["chassis"];
    ASSERT_EQ(chassis.size(), 8u);
    EXPECT_EQ(chassis[0]["deviation"], "T1-pallet-stack");
    EXPECT_EQ(chassis[0]["class"], "trivial");
    EXPECT_EQ(chassis[0]["type"], "unexpected");
    EXPECT_EQ(chassis[0]["detected"], true);
    EXPECT_NEAR(chassis[0]["distance_m"].get<double>(), 14.203, 1e-3);
    EXPECT_EQ(chassis[0]["resolved_by"], "chassis");
    EXPECT_TRUE(chassis[2]["distance_m"].is_null());
    EXPECT_EQ(doc["pose_counts"]["chassis"]["distinct_poses"], 240);
    EXPECT_EQ(doc["pose_counts"]["chassis"]["counts"]["I2-standing-panel"], 14);
    EXPECT_EQ(doc["chassis_capability"].size(), 6u);
    EXPECT_EQ(doc["candidate_base_poses"], 240);
    EXPECT_NEAR(doc["median_distance_m"]["wrist"].get<double>(), 6.0, 0.05);
    EXPECT_NEAR(doc["median_distance_m"]["chassis"].get<double>(), 14.2, 0.05);
    EXPECT_EQ(doc["paths"]["pairs"], 1770);
    EXPECT_NEAR(doc["envelope"]["chassis"]["reach"].get<double>(), 2.238, 1e-3);
    EXPECT_FALSE(doc["routes"]["wrist"].empty());
    EXPECT_TRUE(doc["routes"]["wrist"][0].contains("posture"));
    EXPECT_DOUBLE_EQ(doc["routes"]["wrist"][0]["cumulative_m"].get<double>(), 0.0);
    // The folder holds the same document.
    std::ifstream written(out + "/study.json");
    std::stringstream text;
    text << written.rdbuf();
    EXPECT_EQ(nlohmann::json::parse(text.str()), doc);
    for (const char* name :
         {"study.csv", "study.md", "index.html", "figure_envelope.svg",
          "figure_pose_share.svg", "figure_distance.svg", "figure_room_map.svg"}) {
        EXPECT_TRUE(std::filesystem::exists(out + "/" + name)) << name;
    }
}

TEST(CliStudy, OptionsAndBadInput) {
    auto result =
        test::run_cli("study --quiet --json --config chassis --budget 10 --start 4 -4");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::json::parse(result.out);
    EXPECT_TRUE(doc["configurations"].contains("chassis"));
    EXPECT_FALSE(doc["configurations"].contains("wrist"));
    EXPECT_LE(doc["budget_used_m"]["chassis"].get<double>(), 10.0);
    result = test::run_cli("study --config tricycle");
    EXPECT_EQ(result.status, 2);
    result = test::run_cli("study --out /nonexistent/folder/x");
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.err.find("does not exist"), std::string::npos) << result.err;
}

// --sensing stations is the default: the same bytes, text and JSON. Continuous
// sensing says what it found beside the stations-only result.
TEST(CliStudy, SensingOption) {
    const auto plain = test::run_cli("study --quiet");
    const auto stations = test::run_cli("study --quiet --sensing stations");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(stations.out, plain.out);
    EXPECT_EQ(test::run_cli("study --quiet --json --sensing stations").out,
              test::run_cli("study --quiet --json").out);
    EXPECT_EQ(plain.out.find("continuous"), std::string::npos);
    const auto continuous = test::run_cli("study --quiet --sensing continuous");
    ASSERT_EQ(continuous.status, 0) << continuous.err;
    EXPECT_NE(continuous.out.find("recovered I2-standing-panel (incidence)"),
              std::string::npos)
        << continuous.out;
    EXPECT_NE(continuous.out.find("chassis holds (incidence +1, height +0)"),
              std::string::npos)
        << continuous.out;
    // Which count is which, in words: not "(stations 5; N samples)".
    EXPECT_NE(
        continuous.out.find("  chassis: stations only 5 of 8; along the path 6 of 8 ("),
        std::string::npos)
        << continuous.out;
    EXPECT_EQ(continuous.out.find("(stations "), std::string::npos) << continuous.out;
}

// --planner picks any of the four planners; the paper's stays the default and leaves
// the output as it was (no "planner" key, no provenance option).
TEST(CliStudy, PlannerOption) {
    const auto plain = test::run_cli("study --quiet --json");
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(test::run_cli("study --quiet --json --planner deviation-seeking").out,
              plain.out);
    EXPECT_EQ(nlohmann::json::parse(plain.out).count("planner"), 0u);
    for (const char* planner : {"coverage", "frontier", "goal-directed"}) {
        const auto result =
            test::run_cli(std::string("study --quiet --json --planner ") + planner);
        ASSERT_EQ(result.status, 0) << result.err;
        const auto doc = nlohmann::json::parse(result.out);
        EXPECT_EQ(doc["planner"], planner);
        EXPECT_EQ(doc["inputs"]["options"]["planner"], planner) << result.out;
        EXPECT_NE(result.out, plain.out);
        EXPECT_LE(doc["budget_used_m"]["chassis"].get<double>(), 25.0);
    }
    const auto bad = test::run_cli("study --quiet --planner astar");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(
        bad.err,
        "--planner: astar not in {deviation-seeking,coverage,frontier,goal-directed}\n");
}

TEST(CliStudy, SensingBadInput) {
    const struct {
        const char* args;
        const char* line;
    } cases[] = {
        {"--sensing sometimes", "--sensing: sometimes not in {stations,continuous}"},
        {"--sensing continuous --sample-step 0",
         "--sample-step: must be a positive finite number, got '0'"},
        {"--sensing continuous --sample-step 1.5",
         "--sample-step: must be at most 1, got '1.5'"},
        {"--sensing continuous --sample-step nan",
         "--sample-step: must be a positive finite number, got 'nan'"},
        {"--sensing continuous --turn-step-deg 0",
         "--turn-step-deg: must be a positive finite number, got '0'"},
        {"--sensing continuous --turn-step-deg 200",
         "--turn-step-deg: must be at most 180, got '200'"},
    };
    for (const auto& c : cases) {
        const auto result = test::run_cli(std::string("study --quiet ") + c.args);
        EXPECT_EQ(result.status, 2) << c.args;
        EXPECT_EQ(result.err, std::string(c.line) + "\n") << c.args;
        EXPECT_TRUE(result.out.empty()) << c.args;
    }
}

}  // namespace
}  // namespace deltaseek
