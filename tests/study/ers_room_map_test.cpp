// E3 on the storey the review rendered: study --manifest ers_nominal.yaml --scenario
// ers_deviations.yaml --out DIR, then the room map read back.
#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "study/report_test_data.h"
#include "study/svg_test_parse.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

TEST(ErsRoomMap, NoOpaqueStoreyBoxAndNoOverlappingLabels) {
    const std::string ers = test::shared_reference_dir() + "/generated/ers/";
    const std::string dir = testing::TempDir() + "ers_room_map";
    std::filesystem::remove_all(dir);
    const auto result =
        test::run_cli("study --quiet --manifest " + ers + "ers_nominal.yaml --scenario " +
                      ers + "ers_deviations.yaml --out " + dir);
    ASSERT_EQ(result.status, 0) << result.err;
    const std::string svg = test::read_file(dir + "/figure_room_map.svg");
    ASSERT_FALSE(svg.empty());
    std::smatch frame;
    ASSERT_TRUE(std::regex_search(
        svg, frame,
        std::regex("<rect x=\"[0-9.]+\" y=\"[0-9.]+\" width=\"([0-9.]+)\" height=\"([0-9."
                   "]+)\" fill=\"none\" stroke=\"#555555\"")));
    const double map_width = std::stod(frame[1]);
    EXPECT_GE(map_width, 900.0);  // the plan takes the width, not a strip
    // No filled change box wider than a quarter of the map (the 39.2 m rotated
    // ceiling covering was an opaque grey box over the plan).
    const std::string changes = test::svg_group(svg, "changes");
    const std::regex polygon("<polygon points=\"([^\"]*)\"([^>]*)/>");
    int filled = 0;
    for (auto it = std::sregex_iterator(changes.begin(), changes.end(), polygon);
         it != std::sregex_iterator(); ++it) {
        const std::string fill = test::attribute_of((*it)[2].str(), "fill");
        if (fill == "none") continue;
        std::string points = (*it)[1].str();
        for (char& c : points) c = c == ',' ? ' ' : c;
        std::istringstream in(points);
        double x, y, lo = 1e300, hi = -1e300;
        while (in >> x >> y) {
            lo = std::min(lo, x);
            hi = std::max(hi, x);
        }
        ++filled;
        EXPECT_LT(hi - lo, 0.25 * map_width) << (*it)[0].str();
    }
    EXPECT_GT(filled, 10);
    // 33 labels, none overlapping by the writer's measure.
    const std::vector<test::SvgText> labels =
        test::svg_texts(test::svg_group(svg, "change labels"));
    ASSERT_EQ(labels.size(), 33u);
    for (std::size_t i = 0; i < labels.size(); ++i) {
        for (std::size_t j = i + 1; j < labels.size(); ++j) {
            const test::SvgText& a = labels[i];
            const test::SvgText& b = labels[j];
            EXPECT_FALSE(a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1)
                << a.content << " and " << b.content;
        }
    }
    // One class swatch (all 33 unclassified), no per-change swatches.
    EXPECT_NE(svg.find(">unclassified (33 changes)</text>"), std::string::npos);
    EXPECT_EQ(test::count_of(test::svg_group(svg, "change key"), "<rect"), 1);
}

}  // namespace
}  // namespace deltaseek
