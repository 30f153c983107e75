#include <string>

#include <gtest/gtest.h>

#include "deltaseek/study_report.h"
#include "study/report_test_data.h"

namespace deltaseek {
namespace {

std::string grid_group(const std::string& svg) {
    const std::size_t begin = svg.find("<g data-label=\"grid\">");
    if (begin == std::string::npos) return {};
    return svg.substr(begin, svg.find("</g>", begin) - begin);
}

// The metre grid steps 1, 2, 5 x 10^k so that it draws at most ~100 lines a direction:
// a scene 1e10 m wide once looped in it at 3.5 GB and rising.
TEST(FigureRoomMap, MetreGridStaysBoundedWhateverTheExtent) {
    test::ReportInputs in = test::report_inputs();
    const std::string small =
        grid_group(room_map_figure(in.result, in.bundle, in.robot).svg);
    ASSERT_FALSE(small.empty());
    EXPECT_GT(test::count_of(small, "<line"), 4);
    EXPECT_NE(small.find(">1</text>"), std::string::npos);  // 1 m steps as before

    in.bundle.nominal.elements.push_back(
        test::box_element("far", "IfcColumn", {1e10, 5e9, 1.0}, 0.0, {1.0, 1.0, 2.0}));
    const std::string wide =
        grid_group(room_map_figure(in.result, in.bundle, in.robot).svg);
    ASSERT_FALSE(wide.empty());
    EXPECT_LE(test::count_of(wide, "<line"), 2 * 101);
    EXPECT_GE(test::count_of(wide, "<line"), 2 * 20);
    // Just over 1e10 m with the margins: 2e8 m steps, 51 lines along x.
    EXPECT_NE(wide.find(">200000000</text>"), std::string::npos) << wide;
}

}  // namespace
}  // namespace deltaseek
