// `deltaseek sweep --shard K/N` and `deltaseek merge`: the merged parts print exactly
// what the unsharded sweep prints, and every bad part is refused with one line.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// Hall B at 8 yaws; kSweep: both embodiments, 11,040 sensor poses over 1,840 base poses.
const std::string kSweepAt = "sweep --quiet";
const std::string kSweep = kSweepAt + " --sensor both --spacing 0.5 --yaws 8";

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::path(test::write_temp_file("shard/" + name + "/.keep", "")).parent_path();
    fs::remove(dir / ".keep");
    return dir;
}

// Sweeps shards 1..count into DIR/part-K.json; returns their paths.
std::vector<std::string> sweep_parts(const fs::path& dir, int count,
                                     const std::string& extra = "",
                                     const std::string& sweep = kSweep) {
    std::vector<std::string> paths;
    for (int k = 1; k <= count; ++k) {
        const std::string path = (dir / ("part-" + std::to_string(k) + ".json")).string();
        const auto result =
            test::run_cli(sweep + extra + " --shard " + std::to_string(k) + "/" +
                          std::to_string(count) + " --out " + path);
        EXPECT_EQ(result.status, 0) << result.err;
        EXPECT_TRUE(result.out.empty());
        paths.push_back(path);
    }
    return paths;
}

std::string joined(const std::vector<std::string>& paths) {
    std::string text;
    for (const std::string& p : paths) text += " " + p;
    return text;
}

std::string without_seconds(const std::string& text) {
    json doc = json::parse(text);
    doc.erase("seconds");
    return doc.dump(2);
}

// The table up to its last line's " in 12.3 ms".
std::string without_timing(const std::string& table) {
    const std::size_t at = table.rfind(" in ");
    return at == std::string::npos ? table : table.substr(0, at);
}

void write(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

TEST(CliShard, MergedPartsPrintTheUnshardedSweep) {
    const fs::path dir = fresh_dir("three");
    const auto paths = sweep_parts(dir, 3);
    const auto whole_json = test::run_cli(kSweep + " --json");
    const auto whole_table = test::run_cli(kSweep);
    ASSERT_EQ(whole_json.status, 0) << whole_json.err;
    ASSERT_EQ(whole_table.status, 0) << whole_table.err;
    EXPECT_EQ(json::parse(whole_json.out)["distinct_poses"], 11040);

    // Any order, as a glob gives them.
    const std::string shuffled = " " + paths[1] + " " + paths[2] + " " + paths[0];
    const auto merged_json = test::run_cli("merge --json" + shuffled);
    ASSERT_EQ(merged_json.status, 0) << merged_json.err;
    EXPECT_EQ(without_seconds(merged_json.out), without_seconds(whole_json.out));
    const auto merged_table = test::run_cli("merge" + shuffled);
    ASSERT_EQ(merged_table.status, 0) << merged_table.err;
    EXPECT_EQ(without_timing(merged_table.out), without_timing(whole_table.out));
    EXPECT_EQ(merged_table.err, "");

    // The merged time is the sum of the parts'.
    double seconds = 0.0;
    std::int64_t first = 0;
    for (const std::string& path : paths) {
        const json part = json::parse(test::read_file(path));
        seconds += part["seconds"].get<double>();
        ASSERT_EQ(part["embodiments"].size(), 2u);
        for (const json& e : part["embodiments"]) {
            EXPECT_EQ(e["base_poses"], 1840);
        }
        EXPECT_EQ(part["embodiments"][0]["first_base"], first);
        first = part["embodiments"][0]["end_base"].get<std::int64_t>();
    }
    EXPECT_EQ(first, 1840);
    EXPECT_NEAR(json::parse(merged_json.out)["seconds"].get<double>(), seconds, 1e-6);

    // --out writes the same document.
    const std::string out = (dir / "merged.json").string();
    const auto to_file = test::run_cli("merge --json --quiet --out " + out + shuffled);
    ASSERT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_EQ(to_file.out, "");
    EXPECT_EQ(without_seconds(test::read_file(out)), without_seconds(whole_json.out));
}

TEST(CliShard, OneShardIsTheWholeSweep) {
    const fs::path dir = fresh_dir("one");
    const auto paths =
        sweep_parts(dir, 1, " --sensor chassis --spacing 0.5 --yaws 8", kSweepAt);
    const auto whole =
        test::run_cli(kSweepAt + " --sensor chassis --spacing 0.5 --yaws 8 --json");
    ASSERT_EQ(whole.status, 0) << whole.err;
    const auto merged = test::run_cli("merge --json" + joined(paths));
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_EQ(without_seconds(merged.out), without_seconds(whole.out));
    const json part = json::parse(test::read_file(paths[0]));
    // E17: a part says "schema_version", first, as every other JSON output does.
    EXPECT_EQ(part.begin().key(), "schema_version");
    EXPECT_EQ(part["schema_version"], 1);
    EXPECT_EQ(part["kind"], "deltaseek sweep part");
    EXPECT_FALSE(part.contains("format"));
    EXPECT_FALSE(part.contains("version"));
    EXPECT_EQ(part["shard"], json({{"index", 1}, {"count", 1}}));
    ASSERT_EQ(part["embodiments"].size(), 1u);
    EXPECT_EQ(part["embodiments"][0]["sensor"], "chassis");
    EXPECT_EQ(part["embodiments"][0]["poses"], 1840);
}

// More shards than base poses: the last shards are empty and still merge.
TEST(CliShard, EmptySharesMerge) {
    const fs::path dir = fresh_dir("empty");
    const std::string small = " --sensor chassis --spacing 1 --yaws 1";
    std::vector<std::string> paths;
    const auto whole = test::run_cli(kSweepAt + small + " --json");
    ASSERT_EQ(whole.status, 0) << whole.err;
    const int bases = json::parse(whole.out)["distinct_poses"].get<int>();
    const int count = bases + 2;
    for (int k = 1; k <= count; ++k) {
        const std::string path = (dir / ("p" + std::to_string(k) + ".json")).string();
        ASSERT_EQ(test::run_cli(kSweepAt + small + " --shard " + std::to_string(k) + "/" +
                                std::to_string(count) + " --out " + path)
                      .status,
                  0);
        paths.push_back(path);
    }
    std::reverse(paths.begin(), paths.end());
    const auto merged = test::run_cli("merge --json" + joined(paths));
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_EQ(without_seconds(merged.out), without_seconds(whole.out));
}

// The hash covers the files' bytes, not where they are: the same scene and robot
// copied elsewhere (another node's paths) merge, and the document names part 1's.
TEST(CliShard, TheSameFilesElsewhereMerge) {
    const fs::path dir = fresh_dir("elsewhere");
    const fs::path copy = dir / "copy";
    fs::create_directories(copy);
    fs::copy(test::hall_b_dir(), copy / "hall_b");
    fs::copy_file(test::robot_path(), copy / "robot.yaml");
    const auto paths = sweep_parts(dir, 2);
    const std::string moved = (dir / "part-2-elsewhere.json").string();
    const auto second =
        test::run_cli(kSweep + " --scene " + (copy / "hall_b").string() + " --robot " +
                      (copy / "robot.yaml").string() + " --shard 2/2 --out " + moved);
    ASSERT_EQ(second.status, 0) << second.err;
    const json a = json::parse(test::read_file(paths[1]));
    const json b = json::parse(test::read_file(moved));
    EXPECT_NE(a["provenance"]["files"], b["provenance"]["files"]);
    EXPECT_EQ(a["content_hash"], b["content_hash"]);
    const auto merged = test::run_cli("merge --json " + moved + " " + paths[0]);
    ASSERT_EQ(merged.status, 0) << merged.err;
    const auto whole = test::run_cli(kSweep + " --json");
    EXPECT_EQ(without_seconds(merged.out), without_seconds(whole.out));
}

// With --matrix each shard writes the header and its rows; the header of part 1, then
// each sensor's rows of parts 1..N, is the unsharded matrix.
TEST(CliShard, MatrixRowsJoinIntoTheUnshardedMatrix) {
    const fs::path dir = fresh_dir("matrix");
    const std::string whole = (dir / "m.csv").string();
    ASSERT_EQ(test::run_cli(kSweep + " --matrix " + whole).status, 0);
    std::vector<std::string> matrices;
    for (int k = 1; k <= 3; ++k) {
        const std::string m = (dir / ("m-" + std::to_string(k) + ".csv")).string();
        const std::string part = (dir / ("p-" + std::to_string(k) + ".json")).string();
        const auto result = test::run_cli(kSweep + " --shard " + std::to_string(k) +
                                          "/3 --out " + part + " --matrix " + m);
        ASSERT_EQ(result.status, 0) << result.err;
        matrices.push_back(test::read_file(m));
    }
    std::string header;
    std::string rows[2];
    for (std::size_t k = 0; k < matrices.size(); ++k) {
        std::istringstream in(matrices[k]);
        std::string line;
        std::getline(in, line);
        if (k == 0) header = line + "\n";
        while (std::getline(in, line))
            rows[line.rfind("chassis,", 0) == 0 ? 0 : 1] += line + "\n";
    }
    EXPECT_EQ(header + rows[0] + rows[1], test::read_file(whole));
}

TEST(CliShard, BadShardValuesAreOneLine) {
    for (const char* value : {"0/4", "5/4", "4", "a/b", "2/0", "1/3x", "-1/3", "1/"}) {
        const auto result = test::run_cli(kSweep + " --shard " + value);
        EXPECT_EQ(result.status, 2) << value;
        EXPECT_EQ(result.err, std::string("--shard: must be K/N with 1 <= K <= N <= "
                                          "1000000, got '") +
                                  value + "'\n");
        EXPECT_EQ(result.out, "");
    }
}

TEST(CliShard, MergeWithoutPartsNamesTheCommand) {
    const auto result = test::run_cli("merge");
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err, "deltaseek merge: parts is required\n");
    EXPECT_EQ(result.out, "");
}

class CliMergeRefuses : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new fs::path(fresh_dir("refuse"));
        parts_ = new std::vector<std::string>(sweep_parts(*dir_, 3));
    }
    static void TearDownTestSuite() {
        delete parts_;
        delete dir_;
    }

    // Merges `args`, expecting exit 2, `error` as the whole stderr, and no --out file.
    static void expect_refused(const std::string& args, const std::string& error) {
        const std::string out = (*dir_ / "merged.json").string();
        fs::remove(out);
        const auto result = test::run_cli("merge --json --out " + out + " " + args);
        EXPECT_EQ(result.status, 2) << args;
        EXPECT_EQ(result.err, error + "\n");
        EXPECT_EQ(result.out, "");
        EXPECT_FALSE(fs::exists(out));
    }

    static std::string part(int k) { return (*parts_)[static_cast<std::size_t>(k - 1)]; }
    static std::string file(const std::string& name) { return (*dir_ / name).string(); }

    static fs::path* dir_;
    static std::vector<std::string>* parts_;
};

fs::path* CliMergeRefuses::dir_ = nullptr;
std::vector<std::string>* CliMergeRefuses::parts_ = nullptr;

TEST_F(CliMergeRefuses, AMissingPart) {
    expect_refused(part(3) + " " + part(1), "deltaseek merge: part 2 of 3 is missing");
}

TEST_F(CliMergeRefuses, ADuplicatedPart) {
    const std::string again = file("again.json");
    fs::copy_file(part(2), again, fs::copy_options::overwrite_existing);
    expect_refused(part(1) + " " + part(2) + " " + again + " " + part(3),
                   again + ": part 2 of 3 again (" + part(2) + " is that part too)");
}

TEST_F(CliMergeRefuses, PartsOfDifferentShardCounts) {
    const std::string four = file("four.json");
    ASSERT_EQ(test::run_cli(kSweep + " --shard 2/4 --out " + four).status, 0);
    expect_refused(part(1) + " " + four + " " + part(3),
                   four + ": part 2 of 4, but " + part(1) + " is part 1 of 3");
}

TEST_F(CliMergeRefuses, PartsOfOtherOptions) {
    const std::string other = file("spacing.json");
    ASSERT_EQ(
        test::run_cli(kSweepAt +
                      " --sensor both --spacing 0.25 --yaws 8 --shard 2/3 --out " + other)
            .status,
        0);
    expect_refused(part(1) + " " + other + " " + part(3),
                   other + ": content hash differs from " + part(1) +
                       "'s: a run of other inputs; differing: option spacing (0.25 vs "
                       "0.5)");
}

TEST_F(CliMergeRefuses, PartsOfAnotherScenarioNameTheFile) {
    const fs::path scene = *dir_ / "edited_hall_b";
    fs::remove_all(scene);
    fs::copy(test::hall_b_dir(), scene);
    const std::string scenario = (scene / "changes.yaml").string();
    write(scenario, test::read_file(scenario) + "# edited\n");
    const std::string other = file("scenario.json");
    ASSERT_EQ(test::run_cli(kSweep + " --scene " + scene.string() + " --robot " +
                            test::robot_path() + " --shard 3/3 --out " + other)
                  .status,
              0);
    const std::string ours =
        json::parse(test::read_file(part(1)))["provenance"]["files"][2]["sha256"];
    const std::string theirs =
        json::parse(test::read_file(other))["provenance"]["files"][2]["sha256"];
    expect_refused(other + " " + part(2) + " " + part(1),
                   other + ": content hash differs from " + part(1) +
                       "'s: a run of other inputs; differing: the scenario file " +
                       scenario + " (sha256 " + theirs.substr(0, 12) + " vs " +
                       ours.substr(0, 12) + ")");
}

TEST_F(CliMergeRefuses, PartsOfAnotherBackend) {
    const std::string other = file("scalar.json");
    ASSERT_EQ(
        test::run_cli(kSweep + " --backend scalar --shard 2/3 --out " + other).status, 0);
    expect_refused(part(1) + " " + other + " " + part(3),
                   other + ": content hash differs from " + part(1) +
                       "'s: a run of other inputs; differing: the backend (scalar vs "
                       "embree)");
}

TEST_F(CliMergeRefuses, RangesWithAGap) {
    json doc = json::parse(test::read_file(part(2)));
    const std::int64_t first = doc["embodiments"][0]["first_base"];
    doc["embodiments"][0]["first_base"] = first + 1;
    const std::string gap = file("gap.json");
    write(gap, doc.dump(2));
    expect_refused(part(1) + " " + gap + " " + part(3),
                   gap +
                       ": part 2 of 3 does not follow part 1 (the next part starts at "
                       "base pose " +
                       std::to_string(first + 1) + ", expected " + std::to_string(first) +
                       "): the ranges overlap or leave a gap");
}

TEST_F(CliMergeRefuses, RangesThatOverlap) {
    json doc = json::parse(test::read_file(part(3)));
    const std::int64_t first = doc["embodiments"][1]["first_base"];
    doc["embodiments"][1]["first_base"] = first - 1;
    const std::string overlap = file("overlap.json");
    write(overlap, doc.dump(2));
    expect_refused(part(1) + " " + part(2) + " " + overlap,
                   overlap +
                       ": part 3 of 3 does not follow part 2 (the next part starts "
                       "at base pose " +
                       std::to_string(first - 1) + ", expected " + std::to_string(first) +
                       "): the ranges overlap or leave a gap");
}

TEST_F(CliMergeRefuses, ATruncatedFile) {
    const std::string text = test::read_file(part(2));
    const std::string cut = file("cut.json");
    write(cut, text.substr(0, text.size() / 2));
    // Where nlohmann stops: the end of what is left.
    const std::string left = text.substr(0, text.size() / 2);
    const int line = static_cast<int>(std::count(left.begin(), left.end(), '\n')) + 1;
    const auto result = test::run_cli("merge " + part(1) + " " + cut + " " + part(3));
    EXPECT_EQ(result.status, 2);
    const std::string prefix =
        cut + ":" + std::to_string(line) + ": truncated JSON at column ";
    EXPECT_EQ(result.err.rfind(prefix, 0), 0u) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1);
    expect_refused(part(1) + " " + cut + " " + part(3),
                   result.err.substr(0, result.err.size() - 1));
}

TEST_F(CliMergeRefuses, AnEmptyFile) {
    const std::string empty = file("empty.json");
    write(empty, "");
    expect_refused(empty,
                   empty +
                       ":1: truncated JSON at column 1: syntax error while parsing "
                       "value - unexpected end of input; expected '[', '{', or a "
                       "literal");
}

TEST_F(CliMergeRefuses, MalformedJson) {
    const std::string bad = file("bad.json");
    write(bad, "{\n  \"schema_version\": 1,\n  \"kind\": \"deltaseek sweep part\",\n}\n");
    expect_refused(bad, bad +
                            ":4: malformed JSON at column 1: syntax error while parsing "
                            "object key - unexpected '}'; expected string literal");
}

TEST_F(CliMergeRefuses, AFileThatIsNotAPart) {
    const std::string sweep = file("sweep.json");
    ASSERT_EQ(test::run_cli(kSweep + " --json --out " + sweep).status, 0);
    expect_refused(part(1) + " " + sweep,
                   sweep +
                       ": not a sweep part (no \"kind\": \"deltaseek sweep part\"; write "
                       "one with deltaseek sweep --shard K/N)");
}

TEST_F(CliMergeRefuses, AMissingField) {
    json doc = json::parse(test::read_file(part(2)));
    doc["embodiments"][1].erase("admissible");
    const std::string missing = file("missing.json");
    write(missing, doc.dump(2));
    expect_refused(part(1) + " " + missing + " " + part(3),
                   missing + ": 'embodiments[1].admissible' is missing");
}

TEST_F(CliMergeRefuses, ACountThatIsNotAWholeNumber) {
    json doc = json::parse(test::read_file(part(2)));
    doc["embodiments"][0]["admissible"][3] = 2.5;
    const std::string fraction = file("fraction.json");
    write(fraction, doc.dump(2));
    expect_refused(
        part(1) + " " + fraction + " " + part(3),
        fraction + ": 'embodiments[0].admissible[3]' must be a whole number >= 0");
}

TEST_F(CliMergeRefuses, AnotherPartVersion) {
    json doc = json::parse(test::read_file(part(2)));
    doc["schema_version"] = 2;
    const std::string later = file("later.json");
    write(later, doc.dump(2));
    expect_refused(
        part(1) + " " + later + " " + part(3),
        later + ": sweep part schema_version 2, this deltaseek reads schema_version 1");
}

TEST_F(CliMergeRefuses, ButReadsAPartOfDeltaseek02) {
    // deltaseek 0.2 wrote "format" and "version" for "kind" and "schema_version"; such a
    // part still merges with today's parts of the same run.
    const json doc = json::parse(test::read_file(part(2)));
    json old;
    for (const auto& [key, value] : doc.items()) {
        if (key == "schema_version") {
            old["format"] = doc["kind"];
            old["version"] = value;
        } else if (key != "kind") {
            old[key] = value;
        }
    }
    const std::string legacy = file("legacy.json");
    write(legacy, old.dump(2));
    const auto result =
        test::run_cli("merge --json " + part(1) + " " + legacy + " " + part(3));
    ASSERT_EQ(result.status, 0) << result.err;
    const auto today =
        test::run_cli("merge --json " + part(1) + " " + part(2) + " " + part(3));
    EXPECT_EQ(result.out, today.out);
}

TEST_F(CliMergeRefuses, AnEditedOption) {
    json doc = json::parse(test::read_file(part(2)));
    doc["provenance"]["options"]["yaws"] = 16;
    const std::string edited = file("edited.json");
    write(edited, doc.dump(2));
    expect_refused(
        part(1) + " " + edited + " " + part(3),
        edited + ": 'content_hash' does not match the inputs and options it lists");
}

TEST_F(CliMergeRefuses, AnotherBuild) {
    json doc = json::parse(test::read_file(part(2)));
    const std::string version = doc["deltaseek"]["version"];
    const std::string commit = doc["deltaseek"]["commit"];
    doc["deltaseek"]["commit"] = "0000000";
    const std::string old = file("old.json");
    write(old, doc.dump(2));
    expect_refused(part(1) + " " + old + " " + part(3),
                   old + ": written by deltaseek " + version +
                       " (commit 0000000), this is " + version + " (commit " + commit +
                       "): merge with the deltaseek that wrote the parts");
}

TEST_F(CliMergeRefuses, AFileThatCannotBeRead) {
    const std::string none = file("none.json");
    expect_refused(part(1) + " " + none, none + ": cannot open for reading");
}

}  // namespace
}  // namespace deltaseek

namespace deltaseek {
namespace {

// The synthetic storey, three seeds, both arm settings and distance models, random tie
// orders: every part of a comparison's result.
const std::string kCompare =
    "compare --storey-seed 1 --seeds 5..7 --spacing 3 --budget 20 --arm both "
    "--distance both --tie-break random --tie-seeds 2";

std::vector<std::string> compare_parts(const fs::path& dir, int count,
                                       const std::string& extra = "") {
    std::vector<std::string> paths;
    for (int k = 1; k <= count; ++k) {
        const std::string path = (dir / ("c-" + std::to_string(k) + ".json")).string();
        const auto result =
            test::run_cli(kCompare + extra + " --shard " + std::to_string(k) + "/" +
                          std::to_string(count) + " --out " + path);
        EXPECT_EQ(result.status, 0) << result.err;
        EXPECT_EQ(result.out, "");
        paths.push_back(path);
    }
    return paths;
}

TEST(CliCompareShard, MergedPartsWriteTheUnshardedComparison) {
    const fs::path dir = fresh_dir("compare");
    for (const int count : {1, 2, 3}) {
        const auto paths = compare_parts(dir, count);
        std::vector<std::string> shuffled(paths.rbegin(), paths.rend());
        for (const char* json : {"", " --json"}) {
            const std::string tag = std::to_string(count) + (*json ? "_json" : "");
            const fs::path whole_dir = dir / ("whole" + tag);
            const fs::path merged_dir = dir / ("merged" + tag);
            const auto whole =
                test::run_cli(kCompare + json + " --out " + whole_dir.string());
            ASSERT_EQ(whole.status, 0) << whole.err;
            const auto merged = test::run_cli(std::string("merge") + json + " --out " +
                                              merged_dir.string() + joined(shuffled));
            ASSERT_EQ(merged.status, 0) << merged.err;
            EXPECT_EQ(merged.out, whole.out) << count << json;
            for (const char* name :
                 {"compare.json", "compare.csv", "compare.md", "index.html",
                  "figure_compare_curves.svg", "figure_compare_arm.svg"}) {
                ASSERT_TRUE(fs::exists(merged_dir / name)) << name;
                EXPECT_EQ(test::read_file((merged_dir / name).string()),
                          test::read_file((whole_dir / name).string()))
                    << name;
            }
        }
        const json part = json::parse(test::read_file(paths[0]));
        EXPECT_EQ(part["schema_version"], 1);
        EXPECT_EQ(part["kind"], "deltaseek compare part");
        EXPECT_EQ(part["seeds"], json({5, 6, 7}));
        EXPECT_EQ(part["ties"], 2);
    }
}

TEST(CliCompareShard, MoreShardsThanSeedsIsOneLine) {
    const auto result = test::run_cli(kCompare + " --shard 1/4");
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err,
              "--shard: N must be at most the number of seeds (3), got '1/4'\n");
    const auto bad = test::run_cli(kCompare + " --shard 4/3");
    EXPECT_EQ(bad.status, 2);
    EXPECT_EQ(bad.err, "--shard: must be K/N with 1 <= K <= N <= 1000000, got '4/3'\n");
}

TEST(CliCompareShard, MergeRefusesMismatchedParts) {
    const fs::path dir = fresh_dir("compare_refuse");
    const auto paths = compare_parts(dir, 3);
    const std::string other = (dir / "budget.json").string();
    ASSERT_EQ(
        test::run_cli(kCompare + " --density 0.3 --shard 2/3 --out " + other).status, 0);
    const std::string out = (dir / "out").string();
    const auto differ = test::run_cli("merge --out " + out + " " + paths[0] + " " +
                                      other + " " + paths[2]);
    EXPECT_EQ(differ.status, 2);
    EXPECT_EQ(differ.err,
              other + ": content hash differs from " + paths[0] +
                  "'s: a run of other inputs; differing: option density (0.3 vs "
                  "0.2)\n");
    EXPECT_FALSE(fs::exists(out));
    const auto missing =
        test::run_cli("merge --out " + out + " " + paths[2] + " " + paths[0]);
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.err, "deltaseek merge: part 2 of 3 is missing\n");
    EXPECT_FALSE(fs::exists(out));

    // A sweep part among compare parts, and the other way round.
    const std::string sweep = (dir / "sweep.json").string();
    ASSERT_EQ(test::run_cli(kSweep + " --shard 2/3 --out " + sweep).status, 0);
    const auto mixed = test::run_cli("merge " + paths[0] + " " + sweep + " " + paths[2]);
    EXPECT_EQ(mixed.status, 2);
    EXPECT_EQ(mixed.err, sweep +
                             ": not a compare part (no \"kind\": \"deltaseek compare "
                             "part\"; write one with deltaseek compare --shard K/N)\n");
    const auto other_way = test::run_cli("merge " + sweep + " " + paths[1]);
    EXPECT_EQ(other_way.status, 2);
    EXPECT_EQ(other_way.err, paths[1] +
                                 ": not a sweep part (no \"kind\": \"deltaseek sweep "
                                 "part\"; write one with deltaseek sweep --shard K/N)\n");

    // Seeds that do not follow: part 2 edited to hold part 3's seed.
    json doc = json::parse(test::read_file(paths[1]));
    doc["result"]["seeds"] = json::array({7});
    const std::string edited = (dir / "seeds.json").string();
    write(edited, doc.dump(2));
    const auto seeds = test::run_cli("merge " + paths[0] + " " + edited + " " + paths[2]);
    EXPECT_EQ(seeds.status, 2);
    EXPECT_EQ(seeds.err, edited + ": its seeds do not follow part 1 of the seeds of " +
                             paths[0] + "\n");
}

}  // namespace
}  // namespace deltaseek
