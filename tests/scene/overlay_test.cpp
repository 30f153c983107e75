#include <string>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/ifc_import.h"
#include "located_error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

void expect_rejected(const std::string& name, const std::string& text, int line,
                     const std::string& says) {
    const std::string path = test::write_temp_file("overlay_" + name + ".yaml", text);
    test::expect_located_error(name, load_overlay, path, line, says);
}

TEST(Overlay, ShippedFitOutLoads) {
    EXPECT_EQ(
        load_overlay(test::source_dir() + "/scenes/overlays/hall_b_fitout.yaml").size(),
        2u);
}

// An overlay size of 1e-308 was written into the manifest as 0.0, which the reader
// then rejected: now the overlay itself is refused, with its line.
TEST(Overlay, AbsurdValuesAreLocatedErrors) {
    const std::string head = "elements:\n  - id: rack\n    pose: {xyz: [1, 2, 0.5]}\n";
    expect_rejected("tiny", head + "    geometry: {type: box, size: [1e-308, 1, 1]}\n", 4,
                    "element 'rack': 'size'[0] = 1e-308 is outside [1e-06, 1e+06] m");
    expect_rejected("far",
                    "elements:\n  - id: rack\n    pose: {xyz: [1, 1e300, 0.5]}\n"
                    "    geometry: {type: box, size: [1, 1, 1]}\n",
                    3, "'xyz'[1] = 1e300 is outside");
    expect_rejected("dup",
                    head + "    geometry: {type: box, size: [1, 1, 1]}\n    id: b\n", 5,
                    "duplicate key 'id' (first at line 2)");
}

}  // namespace
}  // namespace deltaseek
