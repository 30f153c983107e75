#include "deltaseek/manifest.h"

#include <filesystem>
#include <ostream>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

TEST(Manifest, ReadsHallB) {
    const Scene scene = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    ASSERT_EQ(scene.elements.size(), 14u);
    EXPECT_EQ(scene.schema_version, 1);
    EXPECT_EQ(scene.source.ifc_schema, "IFC2X3");
    ASSERT_TRUE(scene.source.room.has_value());
    EXPECT_DOUBLE_EQ(scene.source.room->bounds[2], 10.1);
    const Element* rack = scene.find("fitout-rack-a");
    ASSERT_NE(rack, nullptr);
    EXPECT_DOUBLE_EQ(rack->geometry.size.z(), 2.25);
    EXPECT_DOUBLE_EQ(rack->pose.rpy.z(), -0.0157);
    EXPECT_GT(rack->line, 0);
}

// The shipped scene holds the reference figures exactly.
TEST(Manifest, ShippedHallBMatchesTheReference) {
    const std::string reference = test::shared_reference_dir() +
                                  "/ros2_ws/src/deltaseek_gazebo/config/benchmarks/"
                                  "hall_b_ablation_nominal.yaml";
    if (!std::filesystem::exists(reference)) GTEST_SKIP() << "no " << reference;
    const Scene ours = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    const Scene theirs = load_manifest(reference);
    ASSERT_EQ(ours.elements.size(), theirs.elements.size());
    for (std::size_t i = 0; i < ours.elements.size(); ++i) {
        EXPECT_EQ(ours.elements[i].id, theirs.elements[i].id);
        EXPECT_EQ(ours.elements[i].pose.xyz, theirs.elements[i].pose.xyz);
        EXPECT_EQ(ours.elements[i].pose.rpy, theirs.elements[i].pose.rpy);
        EXPECT_EQ(ours.elements[i].geometry.size, theirs.elements[i].geometry.size);
    }
}

TEST(Manifest, CylindersAndSpheresBecomeBoxes) {
    const std::string path = test::write_temp_file("shapes.yaml", R"(schema_version: 1
elements:
  - id: pipe
    pose: {xyz: [0, 0, 1]}
    geometry: {type: cylinder, radius: 0.1, length: 2.0}
  - id: ball
    pose: {xyz: [1, 0, 1]}
    geometry: {type: sphere, radius: 0.25}
)");
    const Scene scene = load_manifest(path);
    EXPECT_EQ(scene.find("pipe")->box_size(), Eigen::Vector3d(0.2, 0.2, 2.0));
    EXPECT_EQ(scene.find("ball")->box_size(), Eigen::Vector3d(0.5, 0.5, 0.5));
}

// Each bad manifest must give "FILE:LINE: message" naming what is wrong.
struct BadManifest {
    const char* name;
    const char* text;
    int line;
    const char* says;
};

// gtest names the case by its name (the test list shows it), not by its bytes.
void PrintTo(const BadManifest& c, std::ostream* os) { *os << c.name; }

class ManifestBadInput : public ::testing::TestWithParam<BadManifest> {};

TEST_P(ManifestBadInput, SaysFileLineAndWhat) {
    const BadManifest& bad = GetParam();
    const std::string path =
        test::write_temp_file(std::string(bad.name) + ".yaml", bad.text);
    try {
        load_manifest(path);
        FAIL() << "accepted a bad manifest";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.line(), bad.line) << e.what();
        EXPECT_NE(std::string(e.what()).find(bad.says), std::string::npos) << e.what();
        EXPECT_EQ(
            std::string(e.what()).rfind(path + ":" + std::to_string(bad.line) + ": ", 0),
            0u)
            << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ManifestBadInput,
    ::testing::Values(
        BadManifest{"syntax", "schema_version: 1\nelements: [\n  {id: a,\n", 4,
                    "YAML syntax error"},
        BadManifest{"no_schema", "elements: []\n", 1, "missing field 'schema_version'"},
        BadManifest{"schema2", "schema_version: 2\nelements: []\n", 1,
                    "unknown schema_version 2"},
        BadManifest{"no_pose",
                    "schema_version: 1\nelements:\n  - id: a\n    geometry: {type: box, "
                    "size: [1, 1, 1]}\n",
                    3, "element 'a': missing field 'pose'"},
        BadManifest{"typed",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, zero, "
                    "0]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "must be a number, got 'zero'"},
        BadManifest{"nan",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    ".nan]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "must be a finite number"},
        BadManifest{"size0",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: box, size: [1, 0, 1]}\n",
                    5, "size needs 3 positive numbers"},
        BadManifest{"size2",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: box, size: [1, 1]}\n",
                    5, "'size' needs 3 numbers, got 2"},
        BadManifest{"shape",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: cone, size: [1, 1, 1]}\n",
                    5, "unknown geometry type 'cone'"},
        BadManifest{
            "dup",
            "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, 0]}\n    "
            "geometry: {type: box, size: [1, 1, 1]}\n  - id: a\n    pose: {xyz: [0, 0, "
            "0]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
            6, "duplicate element id 'a'"},
        BadManifest{"dup_schema", "schema_version: 1\nelements: []\nschema_version: 2\n",
                    3, "duplicate key 'schema_version' (first at line 1)"},
        BadManifest{
            "dup_pose",
            "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, 0]}\n    "
            "geometry: {type: box, size: [1, 1, 1]}\n    pose: {xyz: [5, 0, 0]}\n",
            6, "duplicate key 'pose' (first at line 4)"},
        BadManifest{"dup_flow",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, 0], "
                    "xyz: [1, 1, 1]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "duplicate key 'xyz'"},
        BadManifest{"dup_quoted", "schema_version: 1\n\"elements\": []\nelements: []\n",
                    3, "duplicate key 'elements' (first at line 2)"},
        BadManifest{"two_documents",
                    "schema_version: 1\nelements: []\n---\nschema_version: 1\n", 3,
                    "a second YAML document"},
        BadManifest{"empty", "", 1, "empty file"},
        BadManifest{"overflow",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [1e400, 0, "
                    "0]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "'xyz'[0] = 1e400 overflows a double"},
        BadManifest{"overflow_neg",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, "
                    "-1.8e308, 0]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "'xyz'[1] = -1.8e308 overflows a double"},
        BadManifest{"underflow",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "1e-400]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "'xyz'[2] = 1e-400 is too small for a double"},
        BadManifest{"inf",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "-.inf]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "must be a finite number"},
        BadManifest{"far",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: "
                    "[123456789012, 0, 0]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "'xyz'[0] = 123456789012 is outside [-1e+06, 1e+06] m"},
        BadManifest{"far_exact",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, "
                    "9007199254740993, 0]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "'xyz'[1] = 9007199254740993 is outside"},
        BadManifest{"tiny_size",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: box, size: [1e-308, 1, 1]}\n",
                    5, "'size'[0] = 1e-308 is outside [1e-06, 1e+06] m"},
        BadManifest{"huge_size",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: box, size: [1, 2e6, 1]}\n",
                    5, "'size'[1] = 2e6 is outside"},
        BadManifest{"rpy_degrees",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, 0], "
                    "rpy: [0, 0, 90]}\n    geometry: {type: box, size: [1, 1, 1]}\n",
                    4, "'rpy'[2] = 90 is outside [-12.5664, 12.5664] rad"},
        BadManifest{"radius",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: sphere,\n      radius: 1e-9}\n",
                    6, "'radius' = 1e-9 is outside"},
        BadManifest{"rgba",
                    "schema_version: 1\nelements:\n  - id: a\n    pose: {xyz: [0, 0, "
                    "0]}\n    geometry: {type: box, size: [1, 1, 1]}\n    material: "
                    "{rgba: [1, 0, 0, 255]}\n",
                    6, "'rgba'[3] = 255 is outside [0, 1]"},
        BadManifest{
            "int_overflow",
            "schema_version: 1\nsource:\n  skipped_degenerate_products: 1e12\nelements: "
            "[]\n",
            3,
            "'skipped_degenerate_products' = 1e12 is outside [-2147483648, 2147483647]"},
        BadManifest{"schema_huge", "schema_version: 9007199254740993\nelements: []\n", 1,
                    "'schema_version' = 9007199254740993 is outside"},
        BadManifest{"room_far",
                    "schema_version: 1\nsource:\n  room: {bounds: [0, 0, 1e7, 1], "
                    "z_range: [0, 3]}\nelements: []\n",
                    3, "'bounds'[2] = 1e7 is outside"},
        BadManifest{"elements_map", "schema_version: 1\nelements: {a: 1}\n", 2,
                    "'elements' must be a list"}),
    [](const auto& info) { return std::string(info.param.name); });

// yaml-cpp's parser recurses once per level: 10,000 levels are refused before it runs.
TEST(Manifest, DeepNestingIsALocatedError) {
    for (const char open : {'[', '{'}) {
        const std::string path = test::write_temp_file(
            std::string("deep") + open + ".yaml",
            "schema_version: 1\nelements: []\nx: " + std::string(10000, open) + "\n");
        try {
            load_manifest(path);
            FAIL() << "accepted 10,000 levels of " << open;
        } catch (const InputError& e) {
            EXPECT_EQ(std::string(e.what()), path + ":3: nested deeper than 64 levels");
        }
    }
}

TEST(Manifest, MissingFile) {
    try {
        load_manifest("/nonexistent/scene.yaml");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "/nonexistent/scene.yaml: file not found");
    }
}

TEST(Manifest, EmptyFile) {
    const std::string path = test::write_temp_file("empty.yaml", "");
    EXPECT_THROW(load_manifest(path), InputError);
}

}  // namespace
}  // namespace deltaseek
