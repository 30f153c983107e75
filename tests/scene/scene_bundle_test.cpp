#include "deltaseek/scene_bundle.h"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

// A scene folder `name` whose scene.yaml names the shipped Hall B manifest, robot and
// (unless `scenario` is given) changes, with `study` as its study block.
std::string scene_folder(const std::string& name, const std::string& study,
                         const std::string& manifest = "",
                         const std::string& scenario = "") {
    const std::string hall_b = test::hall_b_dir();
    const std::string text =
        "schema_version: 1\nmanifest: " +
        (manifest.empty() ? hall_b + "/nominal.yaml" : manifest) +
        "\nscenario: " + (scenario.empty() ? hall_b + "/changes.yaml" : scenario) +
        "\nrobot: " + test::robot_path() + "\nstudy:\n" + study;
    return fs::path(test::write_temp_file(name + "/scene.yaml", text))
        .parent_path()
        .string();
}

TEST(SceneBundle, ShippedFolderLoads) {
    const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    EXPECT_EQ(bundle.name, "hall_b");
    ASSERT_TRUE(bundle.defaults.start);
    EXPECT_EQ(*bundle.defaults.start, Eigen::Vector2d(6.4, 4.5));
}

TEST(SceneBundle, BadStudyValuesAreLocatedErrors) {
    const struct {
        const char* name;
        const char* study;
        const char* says;
    } cases[] = {
        {"start_overflow", "  start: [1.8e308, 4.5]\n",
         "'start'[0] = 1.8e308 overflows a double"},
        {"start_nan", "  start: [.nan, 4.5]\n", "'start'[0] must be a finite number"},
        {"start_far", "  start: [6.4, -2e6]\n",
         "'start'[1] = -2e6 is outside [-1e+06, 1e+06] m"},
        {"room_far", "  room: [0, 0, 1e12, 1]\n", "'room'[2] = 1e12 is outside"},
        {"dup_budget", "  budget: 25.0\n  budget: 5.0\n",
         "duplicate key 'budget' (first at line 6)"},
    };
    for (const auto& c : cases) {
        const std::string dir = scene_folder(std::string("bundle_") + c.name, c.study);
        const std::string path = dir + "/scene.yaml";
        try {
            load_scene_folder(dir);
            FAIL() << c.name << ": accepted";
        } catch (const InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind(path + ":", 0), 0u) << c.name << ": " << what;
            EXPECT_GT(e.line(), 5) << c.name << ": " << what;
            EXPECT_NE(what.find(c.says), std::string::npos) << c.name << ": " << what;
        }
    }
}

// The inputs that made the CLI hang or run out of memory: now one line, exit 2, at once.
test::CommandResult run_cli(const std::string& args) {
    return test::run_command("timeout 60 " + test::cli_path() + " " + args);
}

void expect_one_line_exit_2(const test::CommandResult& r, const std::string& prefix,
                            const std::string& says) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST(SceneBundleCommand, ScenarioCoordinateFarAwayIsRefused) {
    const std::string scenario =
        test::write_temp_file("cli_far/changes.yaml", R"(scenario: {id: far}
deviations:
  - id: crate
    type: unexpected
    element:
      id: crate
      pose: {xyz: [123456789012, 4.5, 0.5]}
      geometry: {type: box, size: [1, 1, 1]}
)");
    const auto r = run_cli("study --manifest " + test::hall_b_dir() + "/nominal.yaml" +
                           " --scenario " + scenario);
    expect_one_line_exit_2(
        r, scenario + ":7: ", "element 'crate': 'xyz'[0] = 123456789012 is outside");
}

TEST(SceneBundleCommand, ManifestCoordinateBeyondDoublePrecisionIsRefused) {
    const std::string manifest =
        test::write_temp_file("cli_exact/nominal.yaml", R"(schema_version: 1
elements:
  - id: wall
    pose: {xyz: [9007199254740993, 0, 1]}
    geometry: {type: box, size: [4, 0.2, 2]}
  - id: column
    pose: {xyz: [2, 2, 1]}
    geometry: {type: box, size: [0.4, 0.4, 2]}
)");
    const auto r = run_cli("paths --manifest " + manifest);
    expect_one_line_exit_2(r,
                           manifest + ":4: ", "'xyz'[0] = 9007199254740993 is outside");
}

TEST(SceneBundleCommand, OverflowingStartIsRefused) {
    const std::string dir = scene_folder("cli_start", "  start: [1.8e308, 4.5]\n");
    const auto r = run_cli("study --scene " + dir);
    expect_one_line_exit_2(r, dir + "/scene.yaml:6: ", "'start'[0] = 1.8e308 overflows");
}

}  // namespace
}  // namespace deltaseek
