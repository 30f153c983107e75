#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/robot.h"
#include "located_error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string shipped_robot_text() {
    std::ifstream in(test::robot_path());
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The shipped robot with `from` replaced by `to` (which must occur once), loaded: the
// error must be "FILE:LINE: ..." at `line` and contain `says`.
void expect_rejected(const std::string& name, const std::string& from,
                     const std::string& to, int line, const std::string& says) {
    std::string text = shipped_robot_text();
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    ASSERT_EQ(text.find(from, at + 1), std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = test::write_temp_file("robot_" + name + ".yaml", text);
    test::expect_located_error(name, load_robot, path, line, says);
}

TEST(RobotYaml, ShippedRobotLoads) {
    const Robot robot = load_robot(test::robot_path());
    EXPECT_EQ(robot.postures.size(), 5u);
    EXPECT_EQ(robot.camera_presets.size(), 1u);
}

TEST(RobotYaml, BadValuesAreLocatedErrors) {
    expect_rejected("dup_name", "name: husky_a300_ur5e\n",
                    "name: husky_a300_ur5e\nname: other\n", 7,
                    "duplicate key 'name' (first at line 6)");
    expect_rejected("dup_dh", "    d: [0.1625,",
                    "    a: [0, 0, 0, 0, 0, 0]\n    d: [0.1625,", 34,
                    "duplicate key 'a' (first at line 32)");
    expect_rejected("nan_far", "far: 5.0 ", "far: .nan ", 19,
                    "'far' must be a finite number");
    expect_rejected("overflow_near", "near: 0.3 ", "near: 1e400 ", 18,
                    "'near' = 1e400 overflows a double");
    expect_rejected("far_huge", "far: 5.0 ", "far: 1e9 ", 19, "'far' = 1e9 is outside");
    expect_rejected("mount_far", "xyz: [0.460, 0.0, 0.417526]", "xyz: [0.460, 0.0, 4e17]",
                    27, "'xyz'[2] = 4e17 is outside [-1e+06, 1e+06] m");
    expect_rejected("footprint_tiny", "[0.495, 0.349]", "[0.495, 1e-300]", 11,
                    "'footprint_half_extents'[1] = 1e-300 is outside");
    expect_rejected("alpha_degrees", "alpha: [1.5707963267948966,", "alpha: [90,", 34,
                    "'alpha'[0] = 90 is outside");
    expect_rejected("posture_huge", "q: [0.0, -0.6,", "q: [1e300, -0.6,", 54,
                    "'q'[0] = 1e300 is outside");
    expect_rejected("preset_fov", "hfov_deg: 87.0", "hfov_deg: 180.0", 22,
                    "hfov_deg and vfov_deg must be below 180");
    expect_rejected("preset_far", "near: 0.4, far: 6.0", "near: 0.4, far: 0.1", 22,
                    "far must be beyond near");
    expect_rejected("deep", "min_camera_height: 0.25",
                    "min_camera_height: 0.25\n  x: " + std::string(5000, '[') +
                        std::string(5000, ']'),
                    50, "nested deeper than 64 levels");
}

}  // namespace
}  // namespace deltaseek
