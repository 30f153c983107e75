#include "study/svg_writer.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "study/report_test_data.h"

namespace deltaseek::svg {
namespace {

TEST(SvgWriter, EscapesMarkupAndControlCharacters) {
    EXPECT_EQ(escape("a<b & c>d \"e\" 'f'"),
              "a&lt;b &amp; c&gt;d &quot;e&quot; &apos;f&apos;");
    EXPECT_EQ(escape("tab\tok\nline"), "tab\tok\nline");
    EXPECT_EQ(escape(std::string("bell\x07") + "x"), "bell?x");
    EXPECT_EQ(escape("V ≥ 0.05"), "V ≥ 0.05");  // UTF-8 passes through
    EXPECT_EQ(escape("&amp;"), "&amp;amp;");    // no double-guessing of entities
}

TEST(SvgWriter, NumbersAreFixedAndTrimmed) {
    EXPECT_EQ(number(2.5), "2.5");
    EXPECT_EQ(number(2.50, 3), "2.5");
    EXPECT_EQ(number(3.0), "3");
    EXPECT_EQ(number(12.3456), "12.35");
    EXPECT_EQ(number(12.3456, 0), "12");
    EXPECT_EQ(number(-0.001), "0");
    EXPECT_EQ(number(-0.0), "0");
    EXPECT_EQ(number(-1.26, 1), "-1.3");
    EXPECT_EQ(number(1e-7), "0");
    EXPECT_EQ(number(123456.789, 2), "123456.79");
    EXPECT_EQ(number(std::numeric_limits<double>::quiet_NaN()), "0");
    EXPECT_EQ(number(std::numeric_limits<double>::infinity()), "0");
    EXPECT_EQ(fixed(2.24, 3), "2.240");
    EXPECT_EQ(fixed(-0.0004, 3), "0.000");
    EXPECT_EQ(fixed(-0.5, 1), "-0.5");
}

TEST(SvgWriter, DocumentIsWellFormedAndDeterministic) {
    const auto build = [] {
        Document doc(200.0, 100.0, "t<i>tle & co");
        Style s;
        s.fill = "#ff0000";
        s.fill_opacity = 0.5;
        s.stroke = "#000000";
        s.dash = "2 3";
        doc.begin_group("id<&>");
        doc.rect(1.0, 2.0, 3.333, 4.0, s);
        doc.line(0.0, 0.0, 10.0, 10.0, s);
        const std::vector<Point> points{{0.0, 0.0}, {1.5, 2.25}, {3.0, 0.126}};
        doc.polyline(points, s);
        doc.polygon(points, s);
        doc.circle(5.0, 5.0, 2.0, s);
        TextStyle t;
        t.rotate = -90.0;
        t.anchor = "middle";
        t.halo = 3.0;
        doc.text(10.0, 20.0, "a < b & c", t);
        doc.end_group();
        return doc.str();
    };
    const std::string svg = build();
    EXPECT_EQ(svg, build());
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(test::markup_error(svg), "");
    EXPECT_NE(svg.find("<title>t&lt;i&gt;tle &amp; co</title>"), std::string::npos);
    EXPECT_NE(svg.find("data-label=\"id&lt;&amp;&gt;\""), std::string::npos);
    EXPECT_NE(svg.find("width=\"3.33\""), std::string::npos);
    EXPECT_NE(svg.find("points=\"0,0 1.5,2.25 3,0.13\""), std::string::npos);
    EXPECT_NE(svg.find("fill-opacity=\"0.5\""), std::string::npos);
    EXPECT_NE(svg.find("stroke-dasharray=\"2 3\""), std::string::npos);
    EXPECT_NE(svg.find("transform=\"rotate(-90 10 20)\""), std::string::npos);
    // The halo is a second, white copy drawn first.
    EXPECT_EQ(test::count_of(svg, ">a &lt; b &amp; c</text>"), 2);
    EXPECT_EQ(test::count_of(svg, "<rect"), 2);  // background + one
    EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(SvgWriter, UnbalancedGroupsThrow) {
    Document doc(10.0, 10.0, "x");
    EXPECT_THROW(doc.end_group(), std::logic_error);
    doc.begin_group();
    EXPECT_THROW(doc.str(), std::logic_error);
    doc.end_group();
    EXPECT_NO_THROW(doc.str());
}

TEST(SvgWriter, TicksAreRoundAndCoverTheRange) {
    EXPECT_EQ(ticks(10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    EXPECT_EQ(ticks(14.23, 6), (std::vector<double>{0, 5, 10, 15}));
    EXPECT_EQ(ticks(0.0), (std::vector<double>{0, 1}));
    const std::vector<double> t = ticks(37.5, 6);
    EXPECT_GE(t.back(), 37.5);
    EXPECT_EQ(t[1], 10.0);
}

TEST(SvgWriter, WrapKeepsLinesWithinWidth) {
    const std::vector<std::string> lines =
        wrap("one two three four five six", 60.0, 10.0);
    ASSERT_GE(lines.size(), 2u);
    for (const std::string& line : lines) EXPECT_LE(text_width(line, 10.0), 60.0) << line;
    EXPECT_EQ(wrap("averyveryverylongword x", 30.0, 10.0).front(),
              "averyveryverylongword");
    EXPECT_DOUBLE_EQ(text_width("≥≥", 10.0), 12.0);  // characters, not bytes
}

TEST(SvgWriter, GroupsByClassInFirstAppearanceOrder) {
    const std::vector<ClassGroup> groups = group_by_class({"b", "a", "b", "", "a"});
    ASSERT_EQ(groups.size(), 3u);
    EXPECT_EQ(groups[0].observability_class, "b");
    EXPECT_EQ(groups[0].changes, (std::vector<int>{0, 2}));
    EXPECT_EQ(groups[1].changes, (std::vector<int>{1, 4}));
    EXPECT_EQ(groups[2].observability_class, "unclassified");
}

TEST(SvgWriter, LegendHeightMatchesWhatItDraws) {
    Document doc(300.0, 300.0, "legend");
    LegendEntry e;
    e.label = "a & b";
    e.style.fill = "#000000";
    const double h = legend(doc, 10.0, 10.0, 120.0, "Heading", {e, e, e});
    EXPECT_DOUBLE_EQ(h, legend_height("Heading", 3));
    const std::string svg = doc.str();
    EXPECT_EQ(test::markup_error(svg), "");
    EXPECT_EQ(test::count_of(svg, "a &amp; b"), 3);
}

}  // namespace
}  // namespace deltaseek::svg
