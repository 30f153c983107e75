// What every YAML file must be before any loader reads a field of it: UTF-8 text,
// and every number in it finite, read or not.
#include "deltaseek/manifest.h"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string hall_b_manifest() {
    std::ifstream in(test::hall_b_dir() + "/nominal.yaml");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The manifest with `from` replaced by `to`, loaded; the error text, or "".
std::string error_after(const std::string& name, const std::string& from,
                        const std::string& to) {
    std::string text = hall_b_manifest();
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string path = test::write_temp_file("yaml_load/" + name + ".yaml", text);
    try {
        load_manifest(path);
    } catch (const InputError& e) {
        return std::string(e.what()).substr(path.size());
    }
    return "";
}

TEST(YamlLoad, NumbersInFieldsNoLoaderReadsAreCheckedToo) {
    EXPECT_EQ(error_after("nan", "gravity: [0, 0, -9.81]", "gravity: [0, 0, .NaN]"),
              ":27: 'gravity'[2] must be a finite number, got '.NaN'");
    EXPECT_EQ(error_after("inf", "gravity: [0, 0, -9.81]", "gravity: [0, 0, -.inf]"),
              ":27: 'gravity'[2] must be a finite number, got '-.inf'");
    EXPECT_EQ(
        error_after("overflow", "gravity: [0, 0, -9.81]", "gravity: [-1e999, 0, 0]"),
        ":27: 'gravity'[0] = -1e999 overflows a double");
    EXPECT_EQ(
        error_after("underflow", "gravity: [0, 0, -9.81]", "gravity: [1e-999, 0, 0]"),
        ":27: 'gravity'[0] = 1e-999 is too small for a double (reads as 0)");
    EXPECT_EQ(error_after("c_inf", "gravity: [0, 0, -9.81]", "gravity: [inf, 0, 0]"),
              ":27: 'gravity'[0] must be a finite number, got 'inf'");
    // Quoted text is text, not a number; so is a plain mapping value spelt like one.
    EXPECT_EQ(error_after("c_nan_text", "frame_id: world", "frame_id: Nan"), "");
    EXPECT_EQ(error_after("quoted", "gravity: [0, 0, -9.81]",
                          "note: '.nan'\n  gravity: [0, 0, -9.81]"),
              "");
}

TEST(YamlLoad, RefusesBytesThatAreNotUtf8) {
    const std::string world = "name: deltaseek_hall_b_ablation";  // line 25
    EXPECT_EQ(error_after("ff", world, "name: \xFF"),
              ":25: not UTF-8 text (a damaged or binary file?)");
    EXPECT_EQ(error_after("surrogate", world, "name: \xED\xA0\x80"),
              ":25: not UTF-8 text (a damaged or binary file?)");
    EXPECT_EQ(error_after("overlong", world, "name: \xC0\xAF"),
              ":25: not UTF-8 text (a damaged or binary file?)");
    EXPECT_EQ(error_after("cut", world, "name: \xE2\x82"),
              ":25: not UTF-8 text (a damaged or binary file?)");
    EXPECT_EQ(error_after("accent", world, "name: caf\xC3\xA9"), "");
}

}  // namespace
}  // namespace deltaseek
