// `deltaseek generate world` end to end: the files and lines it writes, the same
// bytes twice, and every bad input as one line, exit 2 and nothing written.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::path(test::write_temp_file("generate_world/" + name + ".keep", ""))
            .parent_path() /
        name;
    fs::remove_all(dir);
    return dir;
}

std::string reference(const std::string& path) {
    return test::shared_reference_dir() + "/generated/ers/" + path;
}

TEST(GenerateWorldCommand, WritesBothWorldsAndTheGroundTruth) {
    const fs::path out = fresh_dir("ers");
    const std::string args = "generate world --manifest " +
                             reference("ers_nominal.yaml") + " --scenario " +
                             reference("ers_deviations.yaml") + " --out " + out.string();
    const auto r = test::run_cli(args);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, (out / "ers_d20_s1_nominal.sdf").string() + "\n" +
                         (out / "ers_d20_s1_deviated.sdf").string() + "\n" +
                         (out / "ers_d20_s1_ground_truth.yaml").string() + "\n" +
                         "Gazebo world: deltaseek_ifc_nominal_ers_d20_s1\n");
    EXPECT_TRUE(r.err.empty()) << r.err;
    const std::string deviated =
        test::read_file((out / "ers_d20_s1_deviated.sdf").string());
    EXPECT_NE(deviated.find("<world name=\"deltaseek_ifc_nominal_ers_d20_s1\">"),
              std::string::npos);
    EXPECT_NE(test::read_file((out / "ers_d20_s1_nominal.sdf").string())
                  .find("<world name=\"deltaseek_ifc_nominal\">"),
              std::string::npos);
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++entries;
    EXPECT_EQ(entries, 3);
    // The same input again: the same bytes.
    const fs::path again = fresh_dir("ers_again");
    ASSERT_EQ(
        test::run_cli(args.substr(0, args.find(" --out ")) + " --out " + again.string())
            .status,
        0);
    for (const char* name : {"ers_d20_s1_nominal.sdf", "ers_d20_s1_deviated.sdf",
                             "ers_d20_s1_ground_truth.yaml"}) {
        EXPECT_EQ(test::read_file((again / name).string()),
                  test::read_file((out / name).string()))
            << name;
    }
}

TEST(GenerateWorldCommand, SceneFolderAndManifestAlone) {
    const fs::path out = fresh_dir("hall_b");
    auto r = test::run_cli("generate world --scene " + test::hall_b_dir() + " --out " +
                           out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("Gazebo world: deltaseek_hall_b_ablation_hall_b_ablation\n"),
              std::string::npos);
    EXPECT_EQ(test::read_file((out / "hall_b_ablation_deviated.sdf").string()),
              test::read_file(test::source_dir() +
                              "/tests/generate/golden/hall_b_ablation_deviated.sdf"));
    EXPECT_EQ(
        test::read_file((out / "hall_b_ablation_ground_truth.yaml").string()),
        test::read_file(test::source_dir() +
                        "/tests/generate/golden/hall_b_ablation_ground_truth.yaml"));
    // Without a scenario: the nominal world only, named after the manifest's file.
    const fs::path alone = fresh_dir("alone");
    r = test::run_cli("generate world --manifest " + test::hall_b_dir() +
                      "/nominal.yaml --out " + alone.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, (alone / "nominal_nominal.sdf").string() +
                         "\nGazebo world: deltaseek_hall_b_ablation\n");
    EXPECT_EQ(test::read_file((alone / "nominal_nominal.sdf").string()),
              test::read_file(test::source_dir() +
                              "/tests/generate/golden/hall_b_ablation_nominal.sdf"));
}

TEST(GenerateWorldCommand, BadInputIsOneLineExitTwoAndWritesNothing) {
    const std::string one = test::write_temp_file(
        "generate_world/one.yaml",
        "schema_version: 1\nelements:\n  - {id: a, pose: {xyz: [0, 0, 0]}, geometry: "
        "{type: box, size: [1, 1, 1]}}\n");
    const std::string empty = test::write_temp_file("generate_world/empty.yaml",
                                                    "schema_version: 1\nelements: []\n");
    const std::string bad_id = test::write_temp_file(
        "generate_world/bad_id.yaml", "scenario: {id: ../up}\ndeviations: []\n");
    const std::string unknown = test::write_temp_file(
        "generate_world/unknown.yaml",
        "scenario: {id: s}\ndeviations:\n  - {id: m, type: missing, target: zz}\n");
    const std::string a_file = test::write_temp_file("generate_world/a_file", "");
    const std::string missing = fs::path(one).parent_path().string() + "/nope.yaml";
    const struct {
        std::string args, line;
        bool out_dir = true;
    } cases[] = {
        {"--manifest " + one, "--out: is required", false},
        {"--manifest " + missing, "--manifest: File does not exist: " + missing},
        {"", "--manifest: is required (or --scene DIR)"},
        {"--scenario " + bad_id, "--scenario: requires --manifest"},
        {"--manifest " + one + " --scene " + test::hall_b_dir(),
         "--manifest: excludes --scene"},
        {"--manifest " + empty,
         empty + ": the manifest has no elements: a world needs one"},
        {"--manifest " + one + " --scenario " + bad_id,
         bad_id + ": id '../up' cannot name the output files: use letters, digits, '_', "
                  "'-' and "
                  "'.' (not first)"},
        {"--manifest " + one + " --scenario " + unknown,
         unknown + ":3: change 'm': target 'zz' is not an element of " + one},
        {"--scene " + a_file + "_dir", a_file + "_dir: scene folder not found"},
    };
    for (const auto& c : cases) {
        const fs::path out = fresh_dir("rejected");
        const auto r = test::run_cli("generate world " + c.args +
                                     (c.out_dir ? " --out " + out.string() : ""));
        EXPECT_EQ(r.status, 2) << c.args;
        EXPECT_EQ(r.err, c.line + "\n") << c.args;
        EXPECT_TRUE(r.out.empty()) << c.args;
        EXPECT_FALSE(fs::exists(out)) << c.args;
    }
    // --out naming a file: refused, and the file is left as it was.
    const auto r = test::run_cli("generate world --manifest " + one + " --out " + a_file);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, a_file + ": cannot write: exists and is not a folder\n");
    EXPECT_TRUE(fs::is_regular_file(a_file));
}

}  // namespace
}  // namespace deltaseek
