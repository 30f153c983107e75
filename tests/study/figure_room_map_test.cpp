#include <algorithm>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "deltaseek/study_report.h"
#include "study/report_test_data.h"
#include "study/svg_test_parse.h"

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

// A storey as ERS is: a wide plan, a rotated ceiling covering over all of it, and 30
// more changes with long ids and no class, packed into one corner.
test::ReportInputs storey_inputs() {
    test::ReportInputs in = test::report_inputs();
    in.bundle.nominal.elements.push_back(test::box_element(
        "wall-east", "IfcWallStandardCase", {36.0, 1.5, 1.25}, 0.0, {0.2, 3.2, 2.5}));
    in.bundle.nominal.elements.push_back(test::box_element(
        "cover-1", "IfcCovering", {18.0, 1.5, 2.9}, 0.0, {38.0, 4.0, 0.05}));
    Scenario& scenario = in.bundle.scenario;
    Change rotated;
    rotated.id = "rotated-020";
    rotated.type = ChangeType::kRotated;
    rotated.target = "cover-1";
    rotated.rotation = {0.0, 0.0, 0.02};
    scenario.changes.push_back(rotated);
    for (int i = 0; i < 30; ++i) {
        Change c;
        c.id = "unexpected-" + std::to_string(100 + i);
        c.type = ChangeType::kUnexpected;
        c.target = c.id;
        c.element = test::box_element(c.id, "IfcBuildingElementProxy",
                                      {0.5 + 0.35 * (i % 6), 0.5 + 0.4 * (i / 6), 0.3},
                                      0.0, {0.2, 0.2, 0.6});
        scenario.changes.push_back(c);
    }
    in.bundle.actual = apply_scenario(in.bundle.nominal, scenario);
    for (ConfigurationResult& r : in.result.configurations) {
        while (r.outcomes.size() < scenario.changes.size()) {
            ChangeOutcome o;
            o.change_id = scenario.changes[r.outcomes.size()].id;
            o.type = scenario.changes[r.outcomes.size()].type;
            r.outcomes.push_back(o);
        }
    }
    return in;
}

struct Polygon {
    double x0, x1;
    std::string fill, opacity;
};

std::vector<Polygon> polygons(const std::string& svg) {
    std::vector<Polygon> out;
    const std::regex re("<polygon([^>]*)/>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re);
         it != std::sregex_iterator(); ++it) {
        const std::string attrs = (*it)[1].str();
        std::string points = test::attribute_of(attrs, "points");
        std::replace(points.begin(), points.end(), ',', ' ');
        std::istringstream in(points);
        double x, y, lo = 1e300, hi = -1e300;
        while (in >> x >> y) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        out.push_back({lo, hi, test::attribute_of(attrs, "fill"),
                       test::attribute_of(attrs, "fill-opacity")});
    }
    return out;
}

// E3: the rotated storey covering was an opaque box over the whole plan.
TEST(FigureRoomMap, StoreySizedCoveringIsAnOutlineNotABox) {
    const test::ReportInputs in = storey_inputs();
    const std::string svg = room_map_figure(in.result, in.bundle, in.robot).svg;
    const std::string changes = test::svg_group(svg, "changes");
    ASSERT_FALSE(changes.empty());
    const std::regex frame_re(
        "<rect x=\"([0-9.]+)\" y=\"[0-9.]+\" width=\"([0-9.]+)\"[^>]*"
        "fill=\"none\" stroke=\"#555555\"");
    std::smatch frame;
    ASSERT_TRUE(std::regex_search(svg, frame, frame_re));
    const double map_width = std::stod(frame[2]);
    int outlines = 0;
    for (const Polygon& p : polygons(changes)) {
        const bool opaque =
            p.fill != "none" && (p.opacity.empty() || std::stod(p.opacity) > 0.2);
        if (opaque) {
            EXPECT_LT(p.x1 - p.x0, 0.25 * map_width) << p.fill;
        } else if (p.x1 - p.x0 > 0.9 * map_width) {
            ++outlines;
        }
    }
    EXPECT_GE(outlines, 1);  // the covering is there, as an outline
    // Nominal slabs and ceilings: left out, no dotted outline across the room.
    const std::string nominal = test::svg_group(svg, "nominal model");
    EXPECT_EQ(nominal.find("stroke-dasharray"), std::string::npos);
    EXPECT_EQ(test::count_of(nominal, "<polygon"),
              static_cast<int>(in.bundle.nominal.elements.size()) - 3);
}

// E3: 31 long-id labels overlapped ("rotatresized-023"); now numbers placed apart,
// with a key.
TEST(FigureRoomMap, ChangeLabelsDoNotOverlap) {
    for (const bool storey : {false, true}) {
        const test::ReportInputs in = storey ? storey_inputs() : test::report_inputs();
        const std::string svg = room_map_figure(in.result, in.bundle, in.robot).svg;
        const std::vector<test::SvgText> labels =
            test::svg_texts(test::svg_group(svg, "change labels"));
        ASSERT_EQ(labels.size(), in.bundle.scenario.changes.size());
        for (std::size_t i = 0; i < labels.size(); ++i) {
            for (std::size_t j = i + 1; j < labels.size(); ++j) {
                const test::SvgText& a = labels[i];
                const test::SvgText& b = labels[j];
                const bool overlap =
                    a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
                EXPECT_FALSE(overlap) << a.content << " and " << b.content;
            }
        }
        if (storey) {
            EXPECT_NE(svg.find(">T1: T1-box (unexpected)</text>"), std::string::npos);
            EXPECT_NE(svg.find(">#5: rotated-020 (rotated)</text>"), std::string::npos);
        }
    }
}

// E3 and D21: one swatch per class (not one per change), unclassified unlike the
// nominal greys, no per-change swatches in the key, route colours unlike the classes.
TEST(FigureRoomMap, KeyByClassAndDistinctColours) {
    const test::ReportInputs in = storey_inputs();
    const std::string svg = room_map_figure(in.result, in.bundle, in.robot).svg;
    EXPECT_NE(svg.find(">unclassified (31 changes)</text>"), std::string::npos);
    EXPECT_NE(svg.find(">trivial (1 change)</text>"), std::string::npos);
    const std::string key = test::svg_group(svg, "change key");
    ASSERT_FALSE(key.empty());
    EXPECT_EQ(test::count_of(key, "<rect"), 1);  // its frame only
    const std::string unclassified = svg::class_colour("");
    for (const char* grey : {"#8c8c8c", "#d2d2d2", "#999999", "#777777"})
        EXPECT_NE(unclassified, grey);
    EXPECT_NE(test::svg_group(svg, "changes").find("fill=\"" + unclassified + "\""),
              std::string::npos);
    const std::set<std::string> classes{"#009e73", "#e69f00", "#cc79a7", "#56b4e9",
                                        "#f0e442", "#d55e00", "#0072b2"};
    for (const char* route : {"chassis route", "wrist route", "both route"}) {
        const std::string group = test::svg_group(svg, route);
        ASSERT_FALSE(group.empty()) << route;
        const std::string stroke =
            test::attribute_of(group.substr(group.find("<polyline")), "stroke");
        EXPECT_EQ(classes.count(stroke), 0u) << route << " " << stroke;
    }
}

// E3: a wide storey takes the figure's width, its legends below it, instead of a
// strip beside a 33-row legend.
TEST(FigureRoomMap, WidePlanIsNotSqueezedByTheLegend) {
    const test::ReportInputs in = storey_inputs();
    const std::string svg = room_map_figure(in.result, in.bundle, in.robot).svg;
    const std::regex frame_re(
        "<rect x=\"([0-9.]+)\" y=\"([0-9.]+)\" width=\"([0-9.]+)\" "
        "height=\"([0-9.]+)\" fill=\"none\" stroke=\"#555555\"");
    std::smatch frame;
    ASSERT_TRUE(std::regex_search(svg, frame, frame_re));
    EXPECT_GE(std::stod(frame[3]), 900.0);
    // Every text stays on the canvas.
    const double width = test::svg_width(svg);
    for (const test::SvgText& t : test::svg_texts(svg)) {
        if (t.rotated) continue;
        EXPECT_GE(t.x0, 0.0) << t.content;
        EXPECT_LE(t.x1, width) << t.content;
    }
}

}  // namespace
}  // namespace deltaseek
