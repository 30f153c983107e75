// deltaseek replay: the report's contract, --out DIR, and bad input (exit 2,
// one located line, nothing written).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace deltaseek {
namespace {

// Three stops in Hall B's free floor by the start, with a wrist and a chassis camera.
std::string hall_b_trajectory(const std::string& name) {
    return test::write_temp_file(
        name,
        "schema_version: 1\n"
        "trajectory: {id: by_the_start, frame_id: world}\n"
        "viewpoints:\n"
        "  - base: {xyz: [6.8, 4.7, 0], yaw: 3.1416}\n"
        "    camera: {xyz: [6.8, 4.7, 1.2], rpy: [0, 0, 3.1416]}\n"
        "  - base: {xyz: [6.8, 3.7, 0], yaw: -1.5708}\n"
        "    camera: {xyz: [6.8, 3.7, 1.2], rpy: [0, 0, -1.5708]}\n"
        "    sensors:\n"
        "      wrist: {xyz: [6.8, 3.7, 1.2], rpy: [0, 0, -1.5708]}\n"
        "      chassis: {xyz: [6.8, 3.24, 0.42], rpy: [0, 0.17, -1.5708]}\n"
        "  - base: {xyz: [6.8, 0.7, 0], yaw: 0}\n"
        "    camera: {xyz: [6.8, 0.7, 1.2], rpy: [0, 0.3, 0]}\n");
}

TEST(CliReplay, JsonContract) {
    const std::string trajectory = hall_b_trajectory("replay_hall_b.yaml");
    const auto result =
        test::run_cli("replay --json --distance euclidean --trajectory " + trajectory);
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::ordered_json::parse(result.out);
    EXPECT_EQ(doc["command"], "replay");
    EXPECT_EQ(doc["inputs"]["options"]["distance"], "euclidean");
    EXPECT_EQ(doc["inputs"]["options"]["sensors"], "both");
    EXPECT_DOUBLE_EQ(doc["inputs"]["options"]["far"].get<double>(), 5.0);
    bool has_trajectory = false;
    for (const auto& f : doc["inputs"]["files"])
        has_trajectory |= f["role"] == "trajectory";
    EXPECT_TRUE(has_trajectory);
    EXPECT_EQ(doc["trajectory_id"], "by_the_start");
    EXPECT_EQ(doc["summary"]["deviation_count"], 8);
    EXPECT_EQ(doc["summary"]["viewpoint_count"], 3);
    EXPECT_DOUBLE_EQ(doc["summary"]["total_traversal_distance"].get<double>(), 4.0);
    const std::vector<std::string> keys{"25%", "50%", "75%", "100%"};
    std::vector<std::string> got;
    for (const auto& [key, value] : doc["detection_rate_at_budget"].items())
        got.push_back(key);
    EXPECT_EQ(got, keys);
    EXPECT_DOUBLE_EQ(doc["detection_rate_at_budget"]["50%"]["distance"].get<double>(),
                     2.0);
    ASSERT_EQ(doc["budget_curve"].size(), 3u);
    ASSERT_EQ(doc["detections"].size(), 8u);
    EXPECT_EQ(doc["poses_scored"]["wrist"], 3);
    EXPECT_EQ(doc["poses_scored"]["chassis"], 1);
    // The summary's keys, in the reference's order.
    std::vector<std::string> summary_keys;
    for (const auto& [key, value] : doc["summary"].items()) summary_keys.push_back(key);
    EXPECT_EQ(summary_keys, (std::vector<std::string>{"deviation_count", "detected_count",
                                                      "detection_rate", "viewpoint_count",
                                                      "total_traversal_distance"}));
}

TEST(CliReplay, OutIsAlwaysAReportFolder) {
    // E6: --out DIR makes the folder even without a trailing slash, as study and
    // compare do; the text still goes to stdout.
    const std::string trajectory = hall_b_trajectory("replay_hall_b_out.yaml");
    const std::string folder = trajectory + ".r3";
    std::filesystem::remove_all(folder);
    auto result =
        test::run_cli("replay --quiet --trajectory " + trajectory + " --out " + folder);
    ASSERT_EQ(result.status, 0) << result.err;
    ASSERT_TRUE(std::filesystem::is_directory(folder));
    EXPECT_TRUE(std::filesystem::exists(folder + "/replay.md"));
    EXPECT_TRUE(std::filesystem::exists(folder + "/replay.json"));
    EXPECT_NE(result.out.find("# Replay of trajectory by_the_start"), std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("| 100% |"), std::string::npos);
    // An existing file at DIR is refused, not overwritten.
    const std::string file = trajectory + ".md";
    { std::ofstream(file) << "keep\n"; }
    result =
        test::run_cli("replay --quiet --trajectory " + trajectory + " --out " + file);
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_NE(result.err.find("not a folder"), std::string::npos) << result.err;
    EXPECT_EQ(test::read_file(file), "keep\n");

    const std::string dir = trajectory + ".report/";
    std::filesystem::remove_all(dir);
    result = test::run_cli("replay --quiet --trajectory " + trajectory + " --out " + dir);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_TRUE(result.err.empty());
    EXPECT_NE(result.out.find("# Replay"), std::string::npos);
    for (const char* name :
         {"replay.json", "replay.md", "index.html", "figure_detection_distance.svg"}) {
        EXPECT_TRUE(std::filesystem::exists(dir + name)) << name;
    }
    const std::string svg = test::read_file(dir + "figure_detection_distance.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("data-label=\"detections\""), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(test::read_file(dir + "replay.json"))["command"],
              "replay");
    // E7, E19: the report embeds its figure and ends with the provenance; index.html.
    const std::string md = test::read_file(dir + "replay.md");
    EXPECT_NE(md.find("](figure_detection_distance.svg)"), std::string::npos);
    EXPECT_NE(md.find("## Provenance"), std::string::npos);
    EXPECT_NE(md.find("- command: `deltaseek replay`"), std::string::npos);
    const std::string html = test::read_file(dir + "index.html");
    EXPECT_NE(html.find("<h2>Provenance</h2>"), std::string::npos);
    EXPECT_NE(html.find(svg), std::string::npos);  // the figure inline
}

TEST(CliReplay, HelpAndACameraOnlyTrajectoryWithTheChassis) {
    auto result = test::run_cli("replay --help");
    EXPECT_EQ(result.status, 0);
    EXPECT_NE(result.out.find("--trajectory"), std::string::npos);
    const std::string bare = test::write_temp_file(
        "replay_bare.yaml", "viewpoints:\n  - camera: {xyz: [6.8, 4.7, 1.2]}\n");
    result = test::run_cli("replay --sensors chassis --trajectory " + bare);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("No camera pose scored: the trajectory has no chassis "
                              "camera (a viewpoint without a `sensors` mapping has one "
                              "camera, its `camera` pose, read as the wrist camera)."),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("- detected: 0 of 8"), std::string::npos);
}

struct BadCase {
    std::string args;
    std::string err;  // exact stderr
};

TEST(CliReplay, BadInputExitsTwoAndWritesNothing) {
    const std::string empty =
        test::write_temp_file("replay_empty.yaml", "schema_version: 1\nviewpoints: []\n");
    const std::string sensor = test::write_temp_file(
        "replay_sensor.yaml",
        "viewpoints:\n  - camera: {xyz: [6.8, 4.7, 1.2]}\n    sensors:\n      head: "
        "{xyz: [0, 0, 1]}\n");
    const std::string nocamera = test::write_temp_file(
        "replay_nocamera.yaml", "viewpoints:\n  - base: {xyz: [6.8, 4.7, 0]}\n");
    const std::string list = test::write_temp_file(
        "replay_list.yaml",
        "viewpoints:\n  - camera: {xyz: [6.8, 4.7, 1.2], rpy: [0]}\n");
    const std::string nan = test::write_temp_file(
        "replay_nan.yaml", "viewpoints:\n  - camera: {xyz: [6.8, .inf, 1.2]}\n");
    const std::string off = test::write_temp_file(
        "replay_off.yaml",
        "viewpoints:\n  - camera: {xyz: [6.8, 4.7, 1.2]}\n  - camera: {xyz: [100, 100, "
        "1.2]}\n");
    const std::string good = hall_b_trajectory("replay_good.yaml");
    const std::vector<BadCase> cases{
        {"--trajectory " + empty,
         empty + ":2: 'viewpoints' is empty: a trajectory needs at least one viewpoint"},
        {"--trajectory " + sensor,
         sensor + ":4: viewpoint 0: unknown sensor 'head' (expected wrist or chassis)"},
        {"--trajectory " + nocamera,
         nocamera + ":2: viewpoint 0: missing field 'camera'"},
        {"--trajectory " + list, list + ":2: viewpoint 0: 'rpy' needs 3 numbers, got 1"},
        {"--trajectory " + nan, nan + ":2: 'xyz'[1] must be a finite number, got '.inf'"},
        {"--trajectory " + off,
         off + ":3: viewpoint 1: base (100.000, 100.000) is inside an obstacle (inflated "
               "by 0.605662 m) or off the grid, with no free cell within 1 m (--distance "
               "grid; --distance euclidean measures straight lines)"},
        {"--trajectory /nonexistent.yaml", "/nonexistent.yaml: file not found"},
        {"--trajectory " + good + " --far 0.2",
         "--far: must be beyond the camera's near plane at 0.3 m, got '0.2'"},
        {"--trajectory " + good + " --sensors head",
         "--sensors: head not in {chassis,wrist,both}"},
        {"--trajectory " + good + " --distance manhattan",
         "--distance: manhattan not in {grid,euclidean}"},
        {"--json", "--trajectory: is required"},
        // E14: nothing to detect without a scenario.
        {"--trajectory " + good + " --manifest " + test::hall_b_dir() + "/nominal.yaml",
         "--scenario: replay needs changes to detect: give --scenario FILE with "
         "--manifest, or --scene DIR whose scene.yaml names a scenario"},
    };
    for (const BadCase& c : cases) {
        const std::string out = test::write_temp_file("replay_out_probe", "") + ".json";
        const std::string dir = out + ".dir/";
        for (const std::string& target : {out, dir}) {
            const auto result = test::run_cli("replay " + c.args + " --out " + target);
            EXPECT_EQ(result.status, 2) << c.args;
            EXPECT_EQ(result.err, c.err + "\n") << c.args;
            EXPECT_TRUE(result.out.empty()) << c.args;
            EXPECT_FALSE(std::filesystem::exists(target)) << c.args;
        }
    }
}

}  // namespace
}  // namespace deltaseek
