#include "deltaseek/study_report.h"

#include <string>

#include <gtest/gtest.h>

#include "study/report_test_data.h"

namespace deltaseek {
namespace {

using test::count_of;

bool contains(const std::string& text, const std::string& needle) {
    return text.find(needle) != std::string::npos;
}

// The lines of `text` from the heading `heading` to the next heading of any level.
std::string section(const std::string& text, const std::string& heading) {
    const std::size_t begin = text.find(heading + "\n");
    if (begin == std::string::npos) return "";
    const std::size_t end = text.find("\n#", begin + heading.size());
    return text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

TEST(ReportMarkdown, TitleAndResultsSummary) {
    const test::ReportInputs in = test::report_inputs();
    const std::string md = study_markdown(in.result, in.bundle, in.robot);
    EXPECT_EQ(md.rfind("# deltaseek study: synthetic_hall\n", 0), 0u) << md.substr(0, 80);
    const std::string results = section(md, "## Results");
    ASSERT_FALSE(results.empty());
    EXPECT_TRUE(contains(
        results,
        "- **chassis** route: observed 2 of 4 changes (trivial 1/1, height 0/1, "
        "incidence 0/1, occluded 1/1); 2 stops, 3 viewpoints, 1.5 m driven of the 25.0 m "
        "budget."))
        << results;
    EXPECT_TRUE(contains(results, "- **wrist** route: observed 3 of 4 changes"));
    EXPECT_TRUE(contains(results, "- **both** route: observed 4 of 4 changes"));
    // Capability limits and routing outcomes, with the counts of that embodiment.
    EXPECT_TRUE(contains(
        results,
        "  - H1-tote: capability limit — admissible from 0 of 8 chassis poses, so "
        "no route could observe it (best V over all of them 0.000)."))
        << results;
    EXPECT_TRUE(
        contains(results,
                 "  - I1-win\\&shift: routing outcome — admissible from 2 of 8 chassis "
                 "poses, the route did not reach one (best V along the route 0.019)."))
        << results;
    EXPECT_TRUE(contains(results, "  - O1\\<behind\\>,rack: capability limit"));
    EXPECT_TRUE(contains(results, "0 of 16 wrist poses"));
    EXPECT_TRUE(
        contains(results,
                 "Over the 1 changes both the chassis and the wrist routes observe, the "
                 "median drivable distance to first observation is 2.2 m (wrist) "
                 "against 0.0 m (chassis)."))
        << results;
}

TEST(ReportMarkdown, TablePerConfigurationAndChange) {
    const test::ReportInputs in = test::report_inputs();
    const std::string md = study_markdown(in.result, in.bundle, in.robot);
    const std::string changes = section(md, "### chassis");
    ASSERT_FALSE(changes.empty());
    EXPECT_EQ(count_of(changes, "\n| "), 1 + 4)
        << changes;  // header + one row per change
    EXPECT_TRUE(contains(
        changes,
        "| T1-box | trivial | unexpected | yes | 0.00 | 1 | chassis | 0.310 | — | 5 |"))
        << changes;
    EXPECT_TRUE(
        contains(changes,
                 "| I1-win\\&shift | incidence | displaced | no | — | — | — | 0.019 | "
                 "routing outcome | 2 |"))
        << changes;
    // "both" counts the chassis and the wrist poses together.
    const std::string both = section(md, "### both");
    EXPECT_TRUE(contains(both,
                         "| O1\\<behind\\>,rack | occluded | missing | yes | 3.30 | 3 | "
                         "chassis | 0.110 | — | 3 |"))
        << both;
    EXPECT_TRUE(contains(
        both,
        "| T1-box | trivial | unexpected | yes | 0.00 | 1 | wrist | 0.370 | — | 14 |"));
}

TEST(ReportMarkdown, CapabilityPathsEnvelopeRoutesAndFigures) {
    const test::ReportInputs in = test::report_inputs();
    const std::string md = study_markdown(in.result, in.bundle, in.robot);
    const std::string capability = section(md, "## Capability (exhaustive)");
    EXPECT_TRUE(contains(capability, "| Chassis poses (of 8) |"));
    EXPECT_TRUE(contains(capability, "| Wrist poses (of 16) |"));
    EXPECT_TRUE(contains(
        capability, "| T1-box | trivial | 5 | 62.5 % | 0.315 | 9 | 56.2 % | 0.370 |"))
        << capability;
    EXPECT_TRUE(contains(
        capability, "| H1-tote | height | 0 | 0.0 % | 0.000 | 4 | 25.0 % | 0.130 |"));

    EXPECT_TRUE(contains(md, "chassis 0.00 m, wrist 2.20 m."));
    const std::string paths = section(md, "## Path statistics");
    EXPECT_TRUE(contains(paths, "- Pairs: 6 (left out: 0 unreachable, 0 coincident)."));
    EXPECT_TRUE(contains(paths,
                         "- Ratio, over the reachable pairs only: mean 1.041, SD 0.032, "
                         "min 1.000, max 1.123 (between "
                         "(1.000, 1.000) and (2.500, 2.000))."))
        << paths;
    const std::string envelope = section(md, "## Vertical sensing envelope");
    EXPECT_TRUE(contains(envelope, "- Chassis reach: 2.2382 m."));
    EXPECT_TRUE(contains(envelope, "- Wrist reach (best posture): 4.6267 m."));
    EXPECT_TRUE(contains(envelope, "- Ceiling: 2.4400 m."));
    EXPECT_TRUE(
        contains(envelope, "band between the chassis reach and the ceiling: 0.2018 m."));
    EXPECT_TRUE(contains(
        envelope, "- H1-tote: bottom at 2.2200 m, 18.2 mm below the chassis reach."));
    EXPECT_TRUE(contains(envelope, "| wrist, raised | 1.0190 |"));

    const std::string route = section(md, "### chassis route");
    EXPECT_TRUE(contains(route, "2 stops, 3 viewpoints, 1.50 m driven"));
    EXPECT_TRUE(contains(route,
                         "| 1 | 1 | 1.000 | 1.000 | 0.0000 | forward | 0.00 | 0.00 | "
                         "0.350 | T1-box (chassis) |"))
        << route;
    EXPECT_TRUE(contains(route,
                         "| 2 | 2 | 2.500 | 1.000 | 0.0000 | raised | 1.50 | 1.50 | "
                         "0.200 | — |"));
    EXPECT_TRUE(contains(route,
                         "| 3 | 2 | 2.500 | 1.000 | 0.0000 | forward | 0.00 | 1.50 | "
                         "0.100 | O1\\<behind\\>,rack (chassis) |"));
    EXPECT_TRUE(contains(section(md, "### both route"), "3 stops, 3 viewpoints"));

    for (const char* file : {"figure_envelope.svg", "figure_pose_share.svg",
                             "figure_distance.svg", "figure_room_map.svg"}) {
        EXPECT_TRUE(contains(md, "](" + std::string(file) + ")\n")) << file;
    }
    EXPECT_EQ(count_of(md, "\n!["), 4);
}

TEST(ReportMarkdown, NumbersComeFromTheResult) {
    test::ReportInputs in = test::report_inputs();
    in.result.chassis_capability.admissible_counts[2] = 7;
    in.result.configurations[0].route.budget_used = 12.34;
    in.result.median_wrist = 6.04;
    const std::string md = study_markdown(in.result, in.bundle, in.robot);
    EXPECT_TRUE(contains(md, "admissible from 7 of 8 chassis poses"));
    EXPECT_TRUE(contains(md, "12.3 m driven"));
    EXPECT_TRUE(contains(md, "is 6.0 m (wrist)"));
}

TEST(ReportMarkdown, ByteIdenticalWhenCalledTwice) {
    const test::ReportInputs in = test::report_inputs();
    EXPECT_EQ(study_markdown(in.result, in.bundle, in.robot),
              study_markdown(in.result, in.bundle, in.robot));
}

TEST(ReportMarkdown, EmptyStudyStillReads) {
    test::ReportInputs in = test::report_inputs();
    in.result = StudyResult{};
    const std::string md = study_markdown(in.result, in.bundle, in.robot);
    EXPECT_TRUE(contains(md, "No route configuration was run."));
    EXPECT_TRUE(contains(md, "- Median: none"));
}

}  // namespace
}  // namespace deltaseek
