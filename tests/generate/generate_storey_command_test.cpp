// deltaseek generate storey, and paths / sweep / study on the scene it writes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/drivable_distance.h"
#include "deltaseek/manifest.h"
#include "deltaseek/manifest_writer.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/synthetic_storey.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

// A fresh, absent folder under the test temp folder.
std::string fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::path(test::write_temp_file(name + "/.keep", "")).parent_path();
    fs::remove_all(dir);
    return dir.string();
}

// The scene folder of `generate storey --seed 1` (made once).
const std::string& storey_dir() {
    static const std::string dir = [] {
        const std::string d = fresh_dir("cli_storey_seed1");
        const auto result = test::run_cli("generate storey --seed 1 --out " + d);
        if (result.status != 0) throw std::runtime_error(result.err);
        return d;
    }();
    return dir;
}

// "nan", "inf", "infinity" as words, any case ("inflation" is not one).
bool has_non_finite_text(const std::string& text) {
    static const std::regex word(R"(\b(nan|inf|infinity)\b)", std::regex::icase);
    return std::regex_search(text, word);
}

void expect_finite_numbers(const nlohmann::json& node, const std::string& where) {
    if (node.is_number()) {
        EXPECT_TRUE(std::isfinite(node.get<double>())) << where;
    }
    if (node.is_structured()) {
        for (const auto& [key, value] : node.items()) {
            expect_finite_numbers(value, where + "/" + key);
        }
    }
}

TEST(CliGenerateStorey, WritesTheSceneFolder) {
    const std::string dir = fresh_dir("cli_storey_write");
    const auto result = test::run_cli("generate storey --seed 1 --out " + dir);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.out, "generate storey: wrote " + dir +
                              "/nominal.yaml (110 elements) and " + dir +
                              "/scene.yaml\n"
                              "  IfcBuildingElementProxy      24\n"
                              "  IfcColumn                    10\n"
                              "  IfcFlowSegment               10\n"
                              "  IfcFurnishingElement         24\n"
                              "  IfcSlab                      1\n"
                              "  IfcWall                      41\n");
    // The manifest is the library's storey, byte for byte.
    StoreyOptions options;
    options.seed = 1;
    EXPECT_EQ(test::read_file(dir + "/nominal.yaml"),
              manifest_yaml(generate_storey(options)));
    const SceneBundle bundle = load_scene_folder(dir);
    EXPECT_EQ(bundle.name, "synthetic_storey_s1");
    EXPECT_EQ(bundle.nominal.elements.size(), 110u);
    EXPECT_TRUE(bundle.scenario.changes.empty());
    EXPECT_TRUE(bundle.robot_path.empty());  // the shipped robot
    EXPECT_FALSE(bundle.defaults.room);
    ASSERT_TRUE(bundle.defaults.start);
    EXPECT_EQ(*bundle.defaults.start, Eigen::Vector2d(1.0, 0.0));
    EXPECT_EQ(bundle.defaults.budget, 60.0);

    // Options reach the generator; the same options give the same bytes.
    const std::string small = fresh_dir("cli_storey_small");
    const auto two = test::run_cli(
        "generate storey --seed 9 --rooms-per-side 2 --room-width 5 --room-depth 4 "
        "--corridor-width 3 --wall-height 2.8 --wall-thickness 0.15 --door-width 1.1 "
        "--equipment-per-room 3 --world-name tiny --out " +
        small);
    ASSERT_EQ(two.status, 0) << two.err;
    StoreyOptions tiny{.seed = 9,
                       .world_name = "tiny",
                       .rooms_per_side = 2,
                       .room_width = 5.0,
                       .room_depth = 4.0,
                       .corridor_width = 3.0,
                       .wall_height = 2.8,
                       .wall_thickness = 0.15,
                       .door_width = 1.1,
                       .equipment_per_room = 3};
    EXPECT_EQ(test::read_file(small + "/nominal.yaml"),
              manifest_yaml(generate_storey(tiny)));
    EXPECT_EQ(load_manifest(small + "/nominal.yaml").elements.size(), 58u);
}

TEST(CliGenerateStorey, KeepsOtherFiles) {
    const fs::path dir =
        fs::path(test::write_temp_file("cli_storey_keep/notes.txt", "mine"))
            .parent_path();
    const auto result = test::run_cli("generate storey --seed 2 --out " + dir.string());
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(test::read_file((dir / "notes.txt").string()), "mine");
    EXPECT_TRUE(fs::exists(dir / "nominal.yaml"));
}

TEST(CliGenerateStorey, BadInputExitsTwoAndWritesNothing) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--seed 1 --rooms-per-side 0",
         "--rooms-per-side: must be a whole number from 1 to 1000, got '0'"},
        {"--seed 1 --rooms-per-side 1001",
         "--rooms-per-side: must be a whole number from 1 to 1000, got '1001'"},
        {"--seed 1 --rooms-per-side 2.5",
         "--rooms-per-side: must be a whole number from 1 to 1000, got '2.5'"},
        {"--seed 1 --door-width 7",
         "--door-width: must be less than the room width 6 m, got 7"},
        {"--seed 1 --door-width 6",
         "--door-width: must be less than the room width 6 m, got 6"},
        {"--seed 1 --room-width 1.2",
         "--door-width: must be less than the room width 1.2 m, got 1.3"},
        {"--seed 1 --door-width 0",
         "--door-width: must be a positive finite number, got '0'"},
        {"--seed 1 --wall-height 2",
         "--wall-height: must be more than the door height 2.1 m, got 2"},
        {"--seed -1",
         "--seed: must be a whole number from 0 to 9223372036854775807, got '-1'"},
        {"--seed 1.5",
         "--seed: must be a whole number from 0 to 9223372036854775807, got '1.5'"},
        {"--seed one",
         "--seed: must be a whole number from 0 to 9223372036854775807, got 'one'"},
        {"--seed 99999999999999999999",
         "--seed: must be a whole number from 0 to 9223372036854775807, got "
         "'99999999999999999999'"},
        {"", "--seed: is required"},
        {"--seed 1 --room-width -6",
         "--room-width: must be a positive finite number, got '-6'"},
        {"--seed 1 --room-depth nan",
         "--room-depth: must be a positive finite number, got 'nan'"},
        {"--seed 1 --corridor-width 1e9",
         "--corridor-width: must be at most 1000, got '1e9'"},
        {"--seed 1 --wall-thickness 0.001",
         "--wall-thickness: must be at least 0.01, got '0.001'"},
        {"--seed 1 --equipment-per-room -1",
         "--equipment-per-room: must be a whole number from 0 to 100, got '-1'"},
        {"--seed 1 --equipment-per-room 101",
         "--equipment-per-room: must be a whole number from 0 to 100, got '101'"},
        {"--seed 1 --world-name ''", "--world-name: must not be empty"},
    };
    for (const auto& [args, message] : cases) {
        const std::string dir = fresh_dir("cli_storey_bad");
        const auto result = test::run_cli("generate storey " + args + " --out " + dir);
        EXPECT_EQ(result.status, 2) << args;
        EXPECT_EQ(result.err, message + "\n") << args;
        EXPECT_TRUE(result.out.empty()) << args;
        EXPECT_FALSE(fs::exists(dir)) << args;
    }
    const auto no_out = test::run_cli("generate storey --seed 1");
    EXPECT_EQ(no_out.status, 2);
    EXPECT_EQ(no_out.err, "--out: is required\n");
    // A parent that does not exist: named, nothing written.
    const std::string orphan = fresh_dir("cli_storey_orphan") + "/inner";
    const auto missing = test::run_cli("generate storey --seed 1 --out " + orphan);
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err.rfind(fs::path(orphan).parent_path().string(), 0), 0u)
        << missing.err;
    EXPECT_FALSE(fs::exists(orphan));
}

// paths on the storey: its doorways leave about 0.09 m after inflation, so some
// positions are cut off; their pairs are counted, and the ratios are over the rest.
TEST(CliGenerateStorey, PathsCountsUnreachablePairs) {
    const auto json =
        test::run_cli("paths --quiet --json --spacing 1.5 --scene " + storey_dir());
    ASSERT_EQ(json.status, 0) << json.err;
    EXPECT_FALSE(has_non_finite_text(json.out)) << json.out;
    const auto doc = nlohmann::json::parse(json.out);
    expect_finite_numbers(doc, "");
    const int unreachable = doc["unreachable_pairs"].get<int>();
    const int pairs = doc["pairs"].get<int>();
    EXPECT_GT(unreachable, 0);
    EXPECT_GT(pairs, 0);
    EXPECT_EQ(doc["ratios_over"], "reachable_pairs");
    EXPECT_GT(doc["ratio_mean"].get<double>(), 1.0);
    EXPECT_GE(doc["ratio_max"].get<double>(), doc["ratio_mean"].get<double>());

    // The same count, pair by pair with distance() (not path_statistics' one field per
    // source).
    const SceneBundle bundle = load_scene_folder(storey_dir());
    const Robot robot = load_robot(default_robot_path());
    CandidateOptions candidate;
    candidate.spacing = 1.5;
    candidate.inflation = robot.circumscribed_radius;
    const CandidateSet candidates = generate_candidates(bundle.nominal, candidate);
    OccupancyGridOptions grid;
    grid.inflation = robot.circumscribed_radius;
    const DrivableDistance distance(OccupancyGrid(bundle.nominal, grid));
    const auto& p = candidates.positions;
    int none = 0;
    int some = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            (distance.distance(p[i], p[j]) ? some : none) += 1;
        }
    }
    EXPECT_EQ(unreachable, none);
    EXPECT_EQ(pairs, some);

    const auto text =
        test::run_cli("paths --quiet --spacing 1.5 --scene " + storey_dir());
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_FALSE(has_non_finite_text(text.out)) << text.out;
    // The first count is of every pair, reachable or not.
    EXPECT_NE(text.out.find(std::to_string(p.size() * (p.size() - 1) / 2) + " pairs of " +
                            std::to_string(p.size()) + " candidate positions (" +
                            std::to_string(unreachable) + " unreachable)"),
              std::string::npos)
        << text.out;
    EXPECT_NE(
        text.out.find("over the " + std::to_string(pairs) + " reachable pairs only"),
        std::string::npos)
        << text.out;
}

// Doors narrower than the robot: every room is sealed off from the corridor.
TEST(CliGenerateStorey, PathsWithSealedRooms) {
    const std::string dir = fresh_dir("cli_storey_sealed");
    ASSERT_EQ(
        test::run_cli("generate storey --seed 1 --door-width 0.9 --out " + dir).status,
        0);
    const auto result = test::run_cli("paths --quiet --json --scene " + dir);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_FALSE(has_non_finite_text(result.out));
    const auto doc = nlohmann::json::parse(result.out);
    expect_finite_numbers(doc, "");
    EXPECT_GT(doc["unreachable_pairs"].get<int>(), doc["pairs"].get<int>() / 4);
}

TEST(CliGenerateStorey, SweepAndStudyWithNoChanges) {
    const auto sweep = test::run_cli("sweep --quiet --json --scene " + storey_dir());
    ASSERT_EQ(sweep.status, 0) << sweep.err;
    EXPECT_TRUE(nlohmann::json::parse(sweep.out)["counts"].empty());
    const auto study = test::run_cli("study --quiet --scene " + storey_dir());
    ASSERT_EQ(study.status, 0) << study.err;
    EXPECT_NE(study.out.find("synthetic_storey_s1, 0 changes"), std::string::npos)
        << study.out;
    EXPECT_FALSE(has_non_finite_text(study.out)) << study.out;
}

// A hand scenario on the seed-1 storey: a cabinet moved, a low fitting gone, a crate
// left in the corridor.
TEST(CliGenerateStorey, StudyWithAScenario) {
    const std::string dir = fresh_dir("cli_storey_scenario");
    ASSERT_EQ(test::run_cli("generate storey --seed 1 --out " + dir).status, 0);
    std::ofstream(dir + "/changes.yaml") << R"(schema_version: 1
scenario:
  id: storey_hand
  seed: 0
deviations:
  - id: moved-cabinet
    type: displaced
    target: SYN-IfcFurnishingElement-0000
    translation: [0.4, -0.3, 0.0]
  - id: gone-fitting
    type: missing
    target: SYN-IfcBuildingElementProxy-0000
  - id: corridor-crate
    type: unexpected
    element:
      id: corridor-crate
      ifc_class: IfcBuildingElementProxy
      pose: {xyz: [9.0, -0.4, 0.4], rpy: [0, 0, 0.3]}
      geometry: {type: box, size: [0.8, 0.8, 0.8]}
)";
    std::ofstream(dir + "/scene.yaml", std::ios::app) << "scenario: changes.yaml\n";
    const auto result = test::run_cli("study --quiet --json --scene " + dir);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_FALSE(has_non_finite_text(result.out));
    const auto doc = nlohmann::json::parse(result.out);
    ASSERT_EQ(doc["configurations"]["both"].size(), 3u);
    int detected = 0;
    for (const auto& outcome : doc["configurations"]["both"])
        detected += outcome["detected"].get<bool>() ? 1 : 0;
    EXPECT_GT(detected, 0);  // the crate in the corridor at least
    EXPECT_GT(doc["paths"]["unreachable_pairs"].get<int>(), 0);
}

}  // namespace
}  // namespace deltaseek
