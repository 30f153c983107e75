// deltaseek generate scenario: every bad input is one line and exit 2 with nothing
// written; the file it writes reads back, and the ERS run reproduces the reference.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/manifest.h"
#include "deltaseek/scenario.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string hall_b() { return test::hall_b_dir() + "/nominal.yaml"; }
std::string ers_dir() { return test::shared_reference_dir() + "/generated/ers"; }

// A path for --out holding `previous`, to show a failed run leaves it alone.
std::string out_holding(const std::string& name, const std::string& previous) {
    return test::write_temp_file("generate_scenario/" + name, previous);
}

struct Rejection {
    std::string args;  // after "generate scenario"
    std::string line;  // the whole of stderr, without its newline
};

void expect_rejected(const std::vector<Rejection>& cases) {
    for (const Rejection& c : cases) {
        const std::string out = out_holding("rejected.yaml", "previous\n");
        const auto result =
            test::run_cli("generate scenario " + c.args + " --out " + out);
        EXPECT_EQ(result.status, 2) << c.args;
        EXPECT_EQ(result.err, c.line + "\n") << c.args;
        EXPECT_TRUE(result.out.empty()) << c.args;
        EXPECT_EQ(test::read_file(out), "previous\n") << c.args;
    }
}

TEST(GenerateScenarioCli, BadNumbersAreRejectedInOneLine) {
    const std::string m = "--manifest " + hall_b() + " --seed 1 ";
    expect_rejected({
        {m + "--density 1.5", "--density: must be between 0 and 1, got '1.5'"},
        {m + "--density -0.1", "--density: must be between 0 and 1, got '-0.1'"},
        {m + "--density nan", "--density: must be a finite number, got 'nan'"},
        {m + "--density abc", "--density: must be a number, got 'abc'"},
        {m + "--unexpected-rate -0.05",
         "--unexpected-rate: must be between 0 and 1000, got '-0.05'"},
        {m + "--displacement-range -0.1 0.6",
         "--displacement-range: must be between 0 and 1000, got '-0.1'"},
        {m + "--rotation-range 0.1 7",
         "--rotation-range: must be between 0 and 6.28319, "
         "got '7'"},
        {m + "--scale-range 0.5", "--scale-range: At least 2 required but received 1"},
    });
}

TEST(GenerateScenarioCli, EmptyRangesAreRejected) {
    const std::string m = "--manifest " + hall_b() + " --seed 1 ";
    expect_rejected({
        {m + "--displacement-range 0.6 0.15",
         "--displacement-range: MIN must not exceed MAX, got 0.6 0.15"},
        {m + "--rotation-range 0.45 0.1",
         "--rotation-range: MIN must not exceed MAX, got 0.45 0.1"},
        {m + "--scale-range 0.45 0.15",
         "--scale-range: MIN must not exceed MAX, got 0.45 0.15"},
    });
}

TEST(GenerateScenarioCli, BadTypesAreRejected) {
    const std::string m = "--manifest " + hall_b() + " --seed 1 ";
    expect_rejected({
        {m + "--types displaced,melted",
         "--types: unknown change type 'melted' (expected displaced, rotated, missing or "
         "resized)"},
        {m + "--types unexpected",
         "--types: no modifying type to draw (give one or more of displaced, rotated, "
         "missing, resized; unexpected objects come from --unexpected-rate)"},
        {m + "--types ,",
         "--types: no modifying type to draw (give one or more of "
         "displaced, rotated, missing, resized; unexpected objects come "
         "from --unexpected-rate)"},
    });
}

TEST(GenerateScenarioCli, BadSeedsAreRejected) {
    const std::string m = "--manifest " + hall_b() + " ";
    const std::string says = "--seed: must be a whole number from 0 to 2147483647, got ";
    expect_rejected({
        {m + "--seed -1", says + "'-1'"},
        {m + "--seed 1.5", says + "'1.5'"},
        {m + "--seed 2147483648", says + "'2147483648'"},
        {m + "--seed one", says + "'one'"},
        {m, "--seed: is required"},
    });
}

TEST(GenerateScenarioCli, BadManifestsAreRejected) {
    const std::string empty = test::write_temp_file("generate_scenario/empty.yaml",
                                                    "schema_version: 1\n"
                                                    "elements: []\n");
    const std::string broken = test::write_temp_file(
        "generate_scenario/broken.yaml", "schema_version: 1\nelements:\n  - id: a\n");
    const std::string missing = empty + ".absent";
    expect_rejected({
        {"--seed 1 --manifest " + empty,
         empty + ": the manifest has no elements: nothing to sample"},
        {"--seed 1 --manifest " + broken,
         broken + ":3: element 'a': missing field 'pose'"},
        {"--seed 1 --manifest " + missing, "--manifest: File does not exist: " + missing},
    });
}

// Python's int("010") is 10; CLI11 on its own would read the octal 8.
TEST(GenerateScenarioCli, SeedIsDecimal) {
    const std::string out = out_holding("seed010.yaml", "");
    const auto result = test::run_cli("generate scenario --quiet --manifest " + hall_b() +
                                      " --seed 010 --out " + out);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(load_scenario(out, load_manifest(hall_b())).seed, 10);
}

TEST(GenerateScenarioCli, OutIsRequired) {
    const auto result =
        test::run_cli("generate scenario --seed 1 --manifest " + hall_b());
    EXPECT_EQ(result.status, 2);
    EXPECT_EQ(result.err, "--out: is required\n");
}

TEST(GenerateScenarioCli, HelpExplainsEveryOption) {
    const auto result = test::run_cli("generate scenario --help");
    ASSERT_EQ(result.status, 0) << result.err;
    for (const char* says : {"--manifest",
                             "--seed",
                             "2147483647",
                             "--density",
                             "=0.25",
                             "--unexpected-rate",
                             "=0.05",
                             "--displacement-range",
                             "[0.15,0.6]",
                             "--rotation-range",
                             "[0.1,0.45]",
                             "--scale-range",
                             "[0.15,0.45]",
                             "--types",
                             "displaced,rotated,missing,resized",
                             "--id",
                             "=sampled",
                             "--out",
                             "half to even",
                             "random.Random"}) {
        EXPECT_NE(result.out.find(says), std::string::npos) << says;
    }
}

TEST(GenerateScenarioCli, WrittenFileReadsBack) {
    const std::string out = out_holding("hall_b.yaml", "previous\n");
    const auto result =
        test::run_cli("generate scenario --manifest " + hall_b() +
                      " --seed 12 --density 0.5 --unexpected-rate 0.1 --id hall_b_s12 "
                      "--types displaced,rotated --out " +
                      out);
    ASSERT_EQ(result.status, 0) << result.err;
    const Scene nominal = load_manifest(hall_b());
    const Scenario scenario = load_scenario(out, nominal);
    const std::size_t n = nominal.elements.size();
    const std::size_t modifying = static_cast<std::size_t>(std::nearbyint(0.5 * n));
    const std::size_t unexpected = static_cast<std::size_t>(std::nearbyint(0.1 * n));
    ASSERT_EQ(scenario.changes.size(), modifying + unexpected);
    for (std::size_t i = 0; i < modifying; ++i) {
        const ChangeType type = scenario.changes[i].type;
        EXPECT_TRUE(type == ChangeType::kDisplaced || type == ChangeType::kRotated);
    }
    EXPECT_EQ(scenario.id, "hall_b_s12");
    EXPECT_EQ(scenario.seed, 12);
    EXPECT_EQ(scenario.density, 0.5);
    EXPECT_EQ(scenario.unexpected_rate, 0.1);
    EXPECT_EQ(result.err, "generate scenario: wrote " + out + ": " +
                              std::to_string(modifying + unexpected) + " deviations (" +
                              std::to_string(modifying) + " modifying, " +
                              std::to_string(unexpected) + " unexpected) from " +
                              std::to_string(n) + " elements, seed 12\n");
    EXPECT_TRUE(result.out.empty());
    // --quiet: no summary.
    const auto quiet = test::run_cli("generate scenario --quiet --manifest " + hall_b() +
                                     " --seed 12 --out " + out);
    ASSERT_EQ(quiet.status, 0) << quiet.err;
    EXPECT_TRUE(quiet.err.empty());
}

TEST(GenerateScenarioCli, ErsRunReproducesTheReferenceFile) {
    const std::string reference = ers_dir() + "/ers_deviations.yaml";
    if (!std::filesystem::exists(reference)) GTEST_SKIP() << "no " << reference;
    const std::string out = out_holding("ers_d20_s1.yaml", "");
    const auto result = test::run_cli("generate scenario --manifest " + ers_dir() +
                                      "/ers_nominal.yaml --seed 1 --density 0.2 "
                                      "--unexpected-rate 0.05 --id ers_d20_s1 --out " +
                                      out);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.err, "generate scenario: wrote " + out +
                              ": 33 deviations (26 modifying, 7 unexpected) from 131 "
                              "elements, seed 1\n");
    EXPECT_EQ(test::read_file(out), test::read_file(reference));
}

}  // namespace
}  // namespace deltaseek
