// The planner comparison (docs/compare.md): determinism over threads, the tie orders,
// the golden table of a small seeded run, and bad input (exit 2, one line, nothing
// written).
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/comparison.h"
#include "deltaseek/comparison_report.h"
#include "deltaseek/deltaseek.h"
#include "study/svg_test_parse.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

// A small, fast comparison: the storey at 3 m spacing, two seeds, a 20 m budget.
ComparisonOptions small_options() {
    ComparisonOptions options;
    options.seeds = {5, 6};
    options.budget = 20.0;
    options.candidates.spacing = 3.0;
    options.sensors = Configuration::kWrist;
    options.camera.far = 5.0;
    options.arms = {ArmSetting::kAll, ArmSetting::kForward};
    options.distances = {TravelModel::kGrid, TravelModel::kEuclidean};
    return options;
}

SceneBundle storey_bundle() { return storey_scene(1); }

TEST(Compare, TieOrderIsASeededPermutation) {
    const std::vector<int> a = tie_order(50, 1);
    const std::vector<int> b = tie_order(50, 1);
    const std::vector<int> c = tie_order(50, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(std::set<int>(a.begin(), a.end()).size(), 50u);
    EXPECT_EQ(*std::min_element(a.begin(), a.end()), 0);
    EXPECT_EQ(*std::max_element(a.begin(), a.end()), 49);
}

// E4: titles and every other text fit the canvas by the writer's measure, the share
// axis says what it counts, "±" not "+-", Okabe-Ito colours, not red/green. E7, E19:
// compare.json starts with the provenance header; index.html; compare.md shows every
// figure written and ends with the provenance block; figures named figure_*.svg.
void figures_and_report_folder(const ComparisonResult& result) {
    for (const std::string& svg :
         {comparison_curves_svg(result), comparison_arm_svg(result)}) {
        ASSERT_FALSE(svg.empty());
        const double width = test::svg_width(svg);
        for (const test::SvgText& t : test::svg_texts(svg)) {
            if (t.rotated) continue;
            EXPECT_GE(t.x0, 0.0) << t.content;
            EXPECT_LE(t.x1, width) << t.content;
        }
        EXPECT_NE(svg.find(">injected changes detected (%)</text>"), std::string::npos);
        EXPECT_EQ(svg.find("+-"), std::string::npos);
        EXPECT_NE(svg.find("±"), std::string::npos);
        for (const char* red_green : {"#d62728", "#2ca02c", "#1f77b4"})
            EXPECT_EQ(svg.find(red_green), std::string::npos) << red_green;
        EXPECT_NE(svg.find("#0072b2"), std::string::npos);
    }
    Provenance provenance;
    provenance.command = "compare";
    provenance.inputs.push_back({"robot", "robots/x.yaml", std::string(64, 'a')});
    provenance.add_option("budget", 20.0);
    const nlohmann::ordered_json doc =
        nlohmann::ordered_json::parse(comparison_json(provenance, result));
    std::vector<std::string> keys;
    for (const auto& item : doc.items()) keys.push_back(item.key());
    ASSERT_GE(keys.size(), 4u);
    EXPECT_EQ(
        std::vector<std::string>(keys.begin(), keys.begin() + 4),
        (std::vector<std::string>{"schema_version", "deltaseek", "command", "inputs"}));
    EXPECT_EQ(doc["command"], "compare");
    EXPECT_EQ(doc["inputs"]["files"][0]["sha256"], std::string(64, 'a'));
    const FileSet files = comparison_files(provenance, result);
    std::map<std::string, std::string> by_name(files.begin(), files.end());
    ASSERT_TRUE(by_name.count("index.html"));
    ASSERT_TRUE(by_name.count("compare.md"));
    const std::string& md = by_name["compare.md"];
    int svgs = 0;
    for (const auto& [name, text] : files) {
        if (name.size() < 4 || name.substr(name.size() - 4) != ".svg") continue;
        ++svgs;
        EXPECT_EQ(name.rfind("figure_", 0), 0u) << name;
        EXPECT_NE(md.find("](" + name + ")"), std::string::npos) << name;
        EXPECT_NE(by_name["index.html"].find(text), std::string::npos) << name;
    }
    EXPECT_EQ(svgs, 2);
    EXPECT_NE(md.find("## Provenance"), std::string::npos);
    EXPECT_NE(md.find("robot: robots/x.yaml (aaaaaaaaaaaa)"), std::string::npos) << md;
    EXPECT_NE(md.find("budget 20"), std::string::npos) << md;
    EXPECT_NE(by_name["index.html"].find("<h2>Provenance</h2>"), std::string::npos);
}

TEST(Compare, SameJsonAtOneAndTwoThreads) {
    const SceneBundle bundle = storey_bundle();
    const Robot robot = load_robot(default_robot_path());
    ComparisonOptions options = small_options();
    options.camera = robot.camera;
    options.camera.far = 5.0;
    options.tie_break = TieBreak::kRandom;
    options.tie_seeds = 3;
    options.threads = 1;
    const std::string one =
        comparison_json(Provenance{}, run_comparison(bundle, robot, options));
    options.threads = 2;
    const ComparisonResult two_result = run_comparison(bundle, robot, options);
    EXPECT_EQ(one, comparison_json(Provenance{}, two_result));
    // The figures: a panel per distance model, four planners' bands in each; the arm
    // chart with a bar per planner and arm setting on the grid model.
    const std::string curves = comparison_curves_svg(two_result);
    EXPECT_NE(curves.find("drivable distance (grid)"), std::string::npos);
    EXPECT_NE(curves.find("straight-line distance (euclidean)"), std::string::npos);
    std::size_t polygons = 0;
    for (std::size_t at = curves.find("<polygon"); at != std::string::npos;
         at = curves.find("<polygon", at + 1))
        ++polygons;
    EXPECT_EQ(polygons, 8u);
    const std::string arm = comparison_arm_svg(two_result);
    EXPECT_NE(arm.find("forward only (arm frozen)"), std::string::npos);
    EXPECT_NE(arm.find("data-label=\"coverage forward\""), std::string::npos);
    EXPECT_EQ(comparison_files(Provenance{}, two_result).size(), 6u);
    // 2 arms x 2 distances x 4 planners x 2 seeds, one summary per setting.
    ASSERT_EQ(two_result.runs.size(), 32u);
    ASSERT_EQ(two_result.summary.size(), 16u);
    for (const ComparisonSummary& s : two_result.summary) {
        ASSERT_EQ(s.curve_mean.size(), 121u);
        EXPECT_DOUBLE_EQ(s.grid.back(), 20.0);
        EXPECT_DOUBLE_EQ(s.grid[1], 20.0 / 120.0);
        ASSERT_TRUE(s.tie_spread);
        EXPECT_LE(s.tie_spread->min, s.tie_spread->median);
        EXPECT_LE(s.tie_spread->median, s.tie_spread->max);
        for (std::size_t g = 1; g < s.curve_mean.size(); ++g)
            EXPECT_GE(s.curve_mean[g], s.curve_mean[g - 1]);
    }
    for (const ComparisonRun& run : two_result.runs) {
        EXPECT_LE(run.spent, 20.0 + 1e-9);
        EXPECT_LE(run.at_budget[0], run.at_budget[1]);
        EXPECT_LE(run.at_budget[2], run.at_budget[3]);
        EXPECT_EQ(run.at_budget[3], run.found);
        EXPECT_NEAR(run.curve.back(), 100.0 * run.found / run.deviations, 1e-9);
    }
    figures_and_report_folder(two_result);
}

// The runs of two seed subsets, put together block by block in seed order, summarise
// to exactly the comparison over all seeds (what deltaseek-mpi compare relies on), with
// random tie orders too; run counts that do not fit are refused.
TEST(Compare, SummaryOfSeedSubsetsEqualsTheWholeRun) {
    const SceneBundle bundle = storey_bundle();
    const Robot robot = load_robot(default_robot_path());
    ComparisonOptions options = small_options();
    options.camera = robot.camera;
    options.camera.far = 5.0;
    options.seeds = {5, 6, 7};
    options.tie_break = TieBreak::kRandom;
    options.tie_seeds = 2;
    options.threads = 2;
    const ComparisonResult whole = run_comparison(bundle, robot, options);
    options.seeds = {5};
    const ComparisonResult first = run_comparison(bundle, robot, options);
    options.seeds = {6, 7};
    const ComparisonResult rest = run_comparison(bundle, robot, options);

    ComparisonResult merged = first;
    merged.seeds = {5, 6, 7};
    merged.runs.clear();
    merged.tie_runs.clear();
    const std::size_t blocks = first.runs.size();
    ASSERT_EQ(blocks, 2u * 2u * 4u);  // arms x distances x planners
    for (std::size_t b = 0; b < blocks; ++b) {
        merged.runs.push_back(first.runs[b]);
        merged.runs.insert(merged.runs.end(), rest.runs.begin() + 2 * b,
                           rest.runs.begin() + 2 * b + 2);
        merged.tie_runs.insert(merged.tie_runs.end(), first.tie_runs.begin() + 2 * b,
                               first.tie_runs.begin() + 2 * b + 2);
        merged.tie_runs.insert(merged.tie_runs.end(), rest.tie_runs.begin() + 4 * b,
                               rest.tie_runs.begin() + 4 * b + 4);
    }
    summarize_comparison(merged, 2);
    EXPECT_EQ(comparison_json(Provenance{}, merged),
              comparison_json(Provenance{}, whole));
    EXPECT_EQ(comparison_csv(merged), comparison_csv(whole));
    EXPECT_NE(comparison_json(Provenance{}, first),
              comparison_json(Provenance{}, whole));  // one seed alone is not it

    merged.tie_runs.pop_back();
    EXPECT_THROW(summarize_comparison(merged, 2), std::invalid_argument);
    ComparisonResult other_ties = whole;
    EXPECT_THROW(summarize_comparison(other_ties, 3), std::invalid_argument);
}

TEST(Compare, SmallRunMatchesGoldenTable) {
    const std::string golden =
        test::read_file(test::source_dir() + "/tests/compare/small_storey_table.md");
    const auto result = test::run_cli(
        "compare --storey-seed 1 --seeds 5..6 --budget 20 --spacing 3 --sensors wrist "
        "--arm both --distance both --threads 2");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.out, golden);
}

TEST(Compare, OutFolderHoldsJsonCsvAndMarkdown) {
    const std::string dir = testing::TempDir() + "compare_out";
    std::filesystem::remove_all(dir);
    const auto result = test::run_cli(
        "compare --storey-seed 1 --seeds 5 --budget 15 "
        "--spacing 3 --sensors wrist --json --out " +
        dir);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(test::read_file(dir + "/compare.json"), result.out);
    const auto doc = nlohmann::ordered_json::parse(result.out);
    EXPECT_EQ(doc["schema_version"], 1);
    EXPECT_EQ(doc["seeds"], nlohmann::ordered_json::array({5}));
    EXPECT_EQ(doc["runs"].size(), 4u);
    EXPECT_EQ(doc["summary"][0]["curve"].size(), 121u);
    EXPECT_FALSE(doc["summary"][0].contains("tie_spread"));
    EXPECT_NE(test::read_file(dir + "/compare.csv").find("planner,arm,distance,seed"),
              std::string::npos);
    EXPECT_NE(test::read_file(dir + "/compare.md").find("injected deviations"),
              std::string::npos);
    // One arm setting: the curves, no arm-vs-forward chart.
    EXPECT_NE(test::read_file(dir + "/figure_compare_curves.svg").find("<polyline"),
              std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir + "/figure_compare_arm.svg"));
    // E19: no other figure names; compare.md shows the one figure; index.html. E7: the
    // JSON's provenance header.
    EXPECT_FALSE(std::filesystem::exists(dir + "/compare_curves.svg"));
    EXPECT_NE(test::read_file(dir + "/compare.md").find("](figure_compare_curves.svg)"),
              std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/index.html"));
    EXPECT_EQ(doc["command"], "compare");
    EXPECT_TRUE(doc["deltaseek"].contains("commit"));
    EXPECT_FALSE(doc["inputs"]["files"].empty());
}

TEST(Compare, ManifestAndScenarioGiveOneRunPerPlanner) {
    const std::string dir = test::hall_b_dir();
    const auto result = test::run_cli(
        "compare --json --manifest " + dir + "/nominal.yaml --scenario " + dir +
        "/changes.yaml --seeds 5..9 --budget 15 --planners coverage,deviation-seeking");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto doc = nlohmann::ordered_json::parse(result.out);
    ASSERT_EQ(doc["seeds"].size(), 1u);  // the scenario's own, not 5..9
    ASSERT_EQ(doc["runs"].size(), 2u);
    EXPECT_EQ(doc["runs"][0]["planner"], "coverage");
    EXPECT_EQ(doc["runs"][1]["planner"], "deviation-seeking");
    EXPECT_EQ(doc["runs"][0]["deviations"], 8);
    EXPECT_EQ(doc["summary"][0]["final_sd"], 0.0);
}

struct BadInput {
    std::string args;
    std::string error;
};

TEST(Compare, BadInputExitsTwoWithOneLineAndWritesNothing) {
    const std::string dir = testing::TempDir() + "compare_bad";
    const std::string base = "compare --spacing 3 --seeds 5 --out " + dir + " ";
    // One 20 m box over the whole grid: every candidate base is blocked.
    const std::string blocked = test::write_temp_file(
        "compare_blocked.yaml",
        "schema_version: 1\nelements:\n  - id: slab\n    pose: "
        "{xyz: [0, 0, 1]}\n    geometry: {type: box, size: [20, 20, "
        "2]}\n");
    const std::string scenario = test::write_temp_file(
        "compare_blocked_scenario.yaml", "scenario: {id: none}\ndeviations: []\n");
    const std::vector<BadInput> cases{
        {base + "--storey-seed 1 --planners coverage,astar",
         "--planners: unknown 'astar' (known: deviation-seeking, coverage, frontier, "
         "goal-directed)\n"},
        {"compare --storey-seed 1 --seeds 9..5 --out " + dir,
         "--seeds: the seed range '9..5' is empty\n"},
        {base + "--storey-seed 1 --budget 0",
         "--budget: must be a positive number of metres\n"},
        {base + "--storey-seed 1 --budget -3",
         "--budget: must be a positive number of metres\n"},
        {base + "--storey-seed 1 --start 500 500",
         "--start: (500, 500) is outside every free cell of the occupancy grid\n"},
        {"compare --manifest " + blocked + " --scenario " + scenario + " --out " + dir,
         blocked + ": no free base position in the scene\n"},
    };
    for (const BadInput& c : cases) {
        std::filesystem::remove_all(dir);
        const auto result = test::run_cli(c.args);
        EXPECT_EQ(result.status, 2) << c.args;
        EXPECT_EQ(result.err, c.error) << c.args;
        EXPECT_EQ(result.out, "") << c.args;
        EXPECT_FALSE(std::filesystem::exists(dir)) << c.args;
    }
}

}  // namespace
}  // namespace deltaseek
