#include "deltaseek/study_report.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "study/report_test_data.h"

namespace deltaseek {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

TEST(ReportCsvStudy, HeaderAndOneRowPerConfigurationAndChange) {
    const test::ReportInputs in = test::report_inputs();
    const std::string csv = study_csv(in.result, in.bundle, in.robot);
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv.back(), '\n');
    const std::vector<std::string> lines = lines_of(csv);
    ASSERT_EQ(lines.size(), 1u + 3u * 4u);
    EXPECT_EQ(lines[0],
              "configuration,deviation,class,type,detected,distance_m,resolved_by,"
              "best_visible_fraction,miss,admissible_poses");
    EXPECT_EQ(lines[1],
              "chassis,T1-box,trivial,unexpected,true,0.0000,chassis,0.3100,,5");
    EXPECT_EQ(lines[2], "chassis,H1-tote,height,unexpected,false,,,0.0000,capability,0");
    EXPECT_EQ(lines[3],
              "chassis,I1-win&shift,incidence,displaced,false,,,0.0186,routing,2");
    // An id with a comma is quoted.
    EXPECT_EQ(
        lines[4],
        "chassis,\"O1<behind>,rack\",occluded,missing,true,1.5000,chassis,0.1100,,3");
    EXPECT_EQ(lines[8],
              "wrist,\"O1<behind>,rack\",occluded,missing,false,,,0.0000,capability,0");
    // "both": chassis + wrist admissible poses.
    EXPECT_EQ(lines[9], "both,T1-box,trivial,unexpected,true,0.0000,wrist,0.3700,,14");
    EXPECT_EQ(lines[10], "both,H1-tote,height,unexpected,true,1.5000,wrist,0.1300,,4");
}

TEST(ReportCsvStudy, QuotesQuotesAndIsDeterministic) {
    test::ReportInputs in = test::report_inputs();
    in.result.configurations[0].outcomes[0].change_id = "say \"hi\"";
    const std::string csv = study_csv(in.result, in.bundle, in.robot);
    EXPECT_NE(csv.find("chassis,\"say \"\"hi\"\"\",trivial"), std::string::npos) << csv;
    EXPECT_EQ(csv, study_csv(in.result, in.bundle, in.robot));
}

TEST(ReportCsvStudy, NoConfigurationsGivesTheHeaderOnly) {
    test::ReportInputs in = test::report_inputs();
    in.result.configurations.clear();
    EXPECT_EQ(lines_of(study_csv(in.result, in.bundle, in.robot)).size(), 1u);
}

}  // namespace
}  // namespace deltaseek
