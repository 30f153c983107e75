// `--out DIR` writes deltaseek's own files and leaves everything else alone;
// JSON outputs say where they came from; --version names the build.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/version.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) { return test::read_file(path.string()); }

TEST(CliOutDir, StudyKeepsTheUsersFiles) {
    const fs::path dir =
        fs::path(test::write_temp_file("study_keep/thesis.tex", "my thesis"))
            .parent_path();
    const auto result = test::run_cli("study --quiet --out " + dir.string());
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(read(dir / "thesis.tex"), "my thesis");
    for (const char* name :
         {"study.json", "study.csv", "study.md", "index.html", "figure_room_map.svg"}) {
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    }
}

TEST(CliOutDir, StudyIntoTheCurrentFolder) {
    const fs::path dir =
        fs::path(test::write_temp_file("study_dot/notes.txt", "notes")).parent_path();
    const auto result = test::run_command("cd " + dir.string() + " && " +
                                          test::cli_path() + " study --quiet --out .");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_TRUE(fs::exists(dir / "study.md"));
    EXPECT_EQ(read(dir / "notes.txt"), "notes");
}

TEST(CliOutDir, JsonStartsWithItsProvenance) {
    const auto result = test::run_cli("paths --json");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::ordered_json::parse(result.out);
    ASSERT_GE(doc.size(), 4u);
    auto key = doc.begin();
    EXPECT_EQ(key.key(), "schema_version");
    EXPECT_EQ(key.value(), 1);
    EXPECT_EQ((++key).key(), "deltaseek");
    EXPECT_EQ((++key).key(), "command");
    EXPECT_EQ((++key).key(), "inputs");
    EXPECT_EQ(doc["deltaseek"]["version"], DELTASEEK_VERSION_STRING);
    const auto& files = doc["inputs"]["files"];
    ASSERT_EQ(files.size(), 4u);  // scene.yaml, manifest, scenario, robot
    EXPECT_EQ(files[0]["role"], "scene");
    EXPECT_EQ(files[3]["role"], "robot");
    for (const auto& file : files) {
        EXPECT_EQ(file["sha256"].get<std::string>().size(), 64u);
        EXPECT_TRUE(fs::exists(file["path"].get<std::string>()));
    }
    EXPECT_DOUBLE_EQ(doc["inputs"]["options"]["resolution"].get<double>(), 0.06);
    EXPECT_DOUBLE_EQ(doc["inputs"]["options"]["spacing"].get<double>(), 1.0);
}

TEST(CliOutDir, ProvenanceHashChangesWithTheFile) {
    const std::string nominal = test::hall_b_dir() + "/nominal.yaml";
    std::string text = read(nominal);
    const std::string copy = test::write_temp_file("provenance/nominal.yaml", text);
    const auto first = test::run_cli("poses --json --manifest " + copy);
    ASSERT_EQ(first.status, 0) << first.err;
    std::ofstream(copy, std::ios::app) << "# a comment changes the bytes\n";
    const auto second = test::run_cli("poses --json --manifest " + copy);
    ASSERT_EQ(second.status, 0) << second.err;
    const auto a = nlohmann::json::parse(first.out)["inputs"]["files"][0];
    const auto b = nlohmann::json::parse(second.out)["inputs"]["files"][0];
    EXPECT_EQ(a["role"], "manifest");
    EXPECT_NE(a["sha256"], b["sha256"]);
}

TEST(CliOutDir, VersionNamesCommitAndLibraries) {
    const auto result = test::run_cli("--version");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(
        result.out.rfind(std::string("deltaseek ") + DELTASEEK_VERSION_STRING + "\n", 0),
        0u)
        << result.out;
    EXPECT_NE(result.out.find("\ncommit "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("Embree 3."), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("assimp 5."), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("Eigen 3."), std::string::npos) << result.out;
}

}  // namespace
}  // namespace deltaseek
