#include "fuzz/fuzz_loaders.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.h"

// Every input under tests/fuzz/regressions/<target>/ (a crash the fuzzers or the
// mutation campaign found, kept once the loader handles it) replays through the
// target's loader: it may load or throw InputError (caught by the call), nothing else.
namespace deltaseek {
namespace {

std::filesystem::path regressions_dir() {
    return std::filesystem::path(test::source_dir()) / "tests" / "fuzz" / "regressions";
}

std::vector<std::filesystem::path> sorted_entries(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> entries;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        entries.push_back(entry.path());
    }
    std::sort(entries.begin(), entries.end());
    return entries;
}

std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzRegressions, EveryFolderNamesATarget) {
    ASSERT_TRUE(std::filesystem::is_directory(regressions_dir()));
    for (const auto& dir : sorted_entries(regressions_dir())) {
        if (!std::filesystem::is_directory(dir)) continue;
        EXPECT_TRUE(fuzz::loader_named(dir.filename().string()).has_value())
            << dir << " is not a fuzz target (manifest, scenario, scene, robot, overlay, "
            << "step_scan)";
    }
}

TEST(FuzzRegressions, ReplayThroughTheirLoader) {
    int replayed = 0;
    for (const auto& dir : sorted_entries(regressions_dir())) {
        if (!std::filesystem::is_directory(dir)) continue;
        const auto call = fuzz::loader_named(dir.filename().string());
        if (!call) continue;
        for (const auto& file : sorted_entries(dir)) {
            if (!std::filesystem::is_regular_file(file) ||
                file.filename() == "README.md") {
                continue;
            }
            const std::string data = read_bytes(file);
            SCOPED_TRACE(file.string());
            EXPECT_NO_THROW(
                (*call)(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()));
            ++replayed;
        }
    }
    RecordProperty("replayed", replayed);
}

// The targets' own plumbing: a shipped file and an empty file both return (the
// empty one through the caught InputError), so a replay failure is the loader's.
TEST(FuzzRegressions, TargetsTakeShippedAndEmptyInputs) {
    const std::string manifest = read_bytes(test::hall_b_dir() + "/nominal.yaml");
    ASSERT_FALSE(manifest.empty());
    EXPECT_NO_THROW(fuzz::call_manifest(
        reinterpret_cast<const std::uint8_t*>(manifest.data()), manifest.size()));
    for (const char* target :
         {"manifest", "scenario", "scene", "robot", "overlay", "step_scan"}) {
        const auto call = fuzz::loader_named(target);
        ASSERT_TRUE(call.has_value()) << target;
        EXPECT_NO_THROW((*call)(reinterpret_cast<const std::uint8_t*>(""), 0)) << target;
    }
}

}  // namespace
}  // namespace deltaseek
