#include "deltaseek/study_report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "study/report_test_data.h"

namespace deltaseek {
namespace {

using test::count_of;

bool contains(const std::string& text, const std::string& needle) {
    return text.find(needle) != std::string::npos;
}

void expect_well_formed(const Figure& figure) {
    SCOPED_TRACE(figure.file_name);
    const std::string& svg = figure.svg;
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    ASSERT_GE(svg.size(), 7u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(test::markup_error(svg), "");
    EXPECT_TRUE(contains(svg, "<title>" + figure.title + "</title>"));
    EXPECT_TRUE(
        contains(svg, ">" + figure.title + "</text>"));  // drawn, not just metadata
    EXPECT_FALSE(contains(svg, "nan"));
    EXPECT_FALSE(contains(svg, "inf\""));
    // Ids with markup characters are escaped everywhere.
    EXPECT_FALSE(contains(svg, "O1<behind>"));
    EXPECT_FALSE(contains(svg, "win&shift"));
}

TEST(ReportFigures, FourFiguresInOrderWellFormedAndDeterministic) {
    const test::ReportInputs in = test::report_inputs();
    const std::vector<Figure> figures = study_figures(in.result, in.bundle, in.robot);
    ASSERT_EQ(figures.size(), 4u);
    EXPECT_EQ(figures[0].file_name, "figure_envelope.svg");
    EXPECT_EQ(figures[1].file_name, "figure_pose_share.svg");
    EXPECT_EQ(figures[2].file_name, "figure_distance.svg");
    EXPECT_EQ(figures[3].file_name, "figure_room_map.svg");
    const std::vector<Figure> again = study_figures(in.result, in.bundle, in.robot);
    for (std::size_t i = 0; i < figures.size(); ++i) {
        expect_well_formed(figures[i]);
        EXPECT_EQ(figures[i].svg, again[i].svg) << figures[i].file_name;
    }
    // For looking at them: DELTASEEK_FIGURE_DIR=/tmp/figs deltaseek_tests.
    if (const char* dir = std::getenv("DELTASEEK_FIGURE_DIR")) {
        for (const Figure& f : figures)
            std::ofstream(std::string(dir) + "/" + f.file_name) << f.svg;
    }
}

TEST(ReportFigures, EnvelopeShowsReachesCeilingBandAndHeightChanges) {
    const test::ReportInputs in = test::report_inputs();
    const std::string svg = envelope_figure(in.result, in.bundle, in.robot).svg;
    EXPECT_TRUE(contains(svg, "chassis reach 2.238 m"));
    EXPECT_TRUE(contains(svg, "wrist reach 4.627 m"));
    EXPECT_TRUE(contains(svg, "ceiling 2.440 m"));
    EXPECT_TRUE(contains(svg, "wrist-only band 0.202 m"));
    EXPECT_TRUE(contains(svg, "H1-tote: bottom 2.220 m, 18.2 mm below chassis reach"));
    EXPECT_TRUE(contains(svg, ">Legend</text>"));
    EXPECT_TRUE(contains(svg, "horizontal distance from the camera, x (m)"));
    EXPECT_TRUE(contains(svg, "height above the floor, z (m)"));
    // Two wedges; one box per height change (plus background, frame, band, legend
    // swatches).
    EXPECT_EQ(count_of(svg, "<polygon"), 2);
    EXPECT_TRUE(contains(svg, "<g data-label=\"height changes\">\n    <rect"));
}

TEST(ReportFigures, PoseShareBarsCountsAndZeros) {
    const test::ReportInputs in = test::report_inputs();
    const std::string svg = pose_share_figure(in.result, in.bundle, in.robot).svg;
    EXPECT_TRUE(contains(svg, "chassis camera (of 8 poses)"));
    EXPECT_TRUE(contains(svg, "wrist camera (of 16 poses)"));
    EXPECT_TRUE(contains(svg, ">5 of 8 (62.5 %)</text>"));
    EXPECT_TRUE(contains(svg, ">9 of 16 (56.2 %)</text>"));
    // Zero bars are marked, not left out.
    EXPECT_TRUE(contains(svg, ">0 of 8 chassis poses</text>"));
    EXPECT_TRUE(contains(svg, ">0 of 16 wrist poses</text>"));
    EXPECT_TRUE(contains(svg, ">O1&lt;behind&gt;,rack</text>"));
    EXPECT_TRUE(contains(svg, ">I1-win&amp;shift</text>"));
    for (const char* c : {"trivial", "height", "incidence", "occluded"}) {
        EXPECT_TRUE(contains(svg, std::string(">") + c + " class</text>")) << c;
    }
    // One group per change, two bars each.
    EXPECT_EQ(count_of(svg, "<g data-label="), 1 + 4);
}

TEST(ReportFigures, DistanceBarsMissesAndMedians) {
    const test::ReportInputs in = test::report_inputs();
    const std::string svg = distance_figure(in.result, in.bundle, in.robot).svg;
    EXPECT_TRUE(contains(svg, ">chassis: missed (capability)</text>"));
    EXPECT_TRUE(contains(svg, ">chassis: missed (routing)</text>"));
    EXPECT_TRUE(contains(svg, ">wrist: missed (capability)</text>"));
    EXPECT_TRUE(contains(svg, ">2.20 m</text>"));
    EXPECT_TRUE(contains(svg, ">3.30 m (chassis)</text>"));
    EXPECT_TRUE(contains(svg, ">0.00 m, first station</text>"));
    EXPECT_TRUE(contains(svg, ">median chassis 0.00 m</text>"));
    EXPECT_TRUE(contains(svg, ">median wrist 2.20 m</text>"));
    EXPECT_TRUE(contains(svg, "chassis route (2 of 4 observed)"));
    EXPECT_TRUE(contains(svg, "both route (4 of 4 observed)"));
    EXPECT_TRUE(contains(
        svg, "drivable distance from the first station to first observation (m)"));
}

TEST(ReportFigures, RoomMapElementsChangesAndRoutes) {
    const test::ReportInputs in = test::report_inputs();
    const std::string svg = room_map_figure(in.result, in.bundle, in.robot).svg;
    // 5 nominal footprints (the slab and the ceiling are left out), T1, H1 and the
    // displaced window filled, the window's and the missing box's vacated outlines, two
    // arrow heads.
    EXPECT_EQ(count_of(svg, "<polygon"), 5 + 3 + 2 + 2);
    EXPECT_EQ(count_of(svg, "<polyline"), 3);  // one route per configuration
    // 4 candidate positions, 2 + 2 + 2 distinct stop positions, the start, 2 legend dots.
    EXPECT_EQ(count_of(svg, "<circle"), 4 + 6 + 1 + 2);
    // Stops, not stations: the chassis route's stations 2 and 3 share a base position;
    // the "both" route comes back to its first position.
    const auto group = [&](const std::string& label) {
        const std::size_t begin = svg.find("<g data-label=\"" + label + "\">");
        return begin == std::string::npos
                   ? std::string()
                   : svg.substr(begin, svg.find("</g>", begin) - begin);
    };
    EXPECT_TRUE(contains(group("both route"), ">1,3</text>"));
    EXPECT_TRUE(contains(group("chassis route"), ">2</text>"));
    EXPECT_FALSE(contains(group("chassis route"), ">3</text>"));
    EXPECT_TRUE(contains(svg, ">start</text>"));
    EXPECT_TRUE(contains(svg, ">Routes</text>"));
    EXPECT_TRUE(contains(svg, "chassis: 2 stops, 3 viewpoints, 1.5 m, 2/4 seen"));
    EXPECT_TRUE(contains(svg, ">#4: O1&lt;behind&gt;,rack (missing)</text>"));
    EXPECT_TRUE(contains(svg, ">x (m)</text>"));
    EXPECT_TRUE(contains(svg, ">y (m)</text>"));
    // D21: no slab or ceiling outline crossing the room.
    EXPECT_FALSE(contains(svg, "stroke-dasharray=\"2 3\""));
}

TEST(ReportFigures, RoomMapHasEqualAspect) {
    test::ReportInputs in = test::report_inputs();
    // A square element drawn as a square: its four corners' pixel extents match.
    in.bundle.nominal.elements = {
        test::box_element("sq", "IfcColumn", {2.0, 1.5, 1.0}, 0.0, {1.0, 1.0, 2.0})};
    const std::string svg = room_map_figure(in.result, in.bundle, in.robot).svg;
    const std::size_t at = svg.find("<g data-label=\"nominal model\">");
    ASSERT_NE(at, std::string::npos);
    const std::size_t p = svg.find("points=\"", at) + 8;
    const std::string points = svg.substr(p, svg.find('"', p) - p);
    double xs[4], ys[4];
    ASSERT_EQ(std::sscanf(points.c_str(), "%lf,%lf %lf,%lf %lf,%lf %lf,%lf", &xs[0],
                          &ys[0], &xs[1], &ys[1], &xs[2], &ys[2], &xs[3], &ys[3]),
              8);
    EXPECT_NEAR(std::abs(xs[0] - xs[1]), std::abs(ys[1] - ys[2]), 0.02);
}

}  // namespace
}  // namespace deltaseek
