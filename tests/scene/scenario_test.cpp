#include "deltaseek/scenario.h"

#include <filesystem>
#include <ostream>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/manifest.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

constexpr const char* kNominal = R"(schema_version: 1
elements:
  - id: wall
    pose: {xyz: [0, 0, 1]}
    geometry: {type: box, size: [4, 0.2, 2]}
  - id: column
    pose: {xyz: [2, 2, 1], rpy: [0, 0, 0.5]}
    geometry: {type: box, size: [0.4, 0.4, 2]}
  - id: beam
    pose: {xyz: [0, 2, 2.5]}
    geometry: {type: box, size: [3, 0.3, 0.3]}
  - id: duct
    pose: {xyz: [1, -2, 2.4]}
    geometry: {type: box, size: [2, 0.5, 0.4]}
)";

const Scene& nominal() {
    static const Scene scene =
        load_manifest(test::write_temp_file("nominal5.yaml", kNominal));
    return scene;
}

TEST(Scenario, AllFiveOperations) {
    const std::string path =
        test::write_temp_file("five.yaml", R"(scenario: {id: five, seed: 3}
deviations:
  - {id: c1, type: displaced, target: wall, translation: [0.5, 0, 0]}
  - {id: c2, type: rotated, target: column, rotation: [0, 0, 0.25]}
  - {id: c3, type: resized, target: duct, scale_factors: [1, 1.5, 1]}
  - {id: c4, type: missing, target: beam}
  - id: c5
    type: unexpected
    class: trivial
    element:
      id: crate
      pose: {xyz: [3, -3, 0.4]}
      geometry: {type: box, size: [0.8, 0.8, 0.8]}
)");
    const Scenario scenario = load_scenario(path, nominal());
    ASSERT_EQ(scenario.changes.size(), 5u);
    EXPECT_EQ(scenario.id, "five");
    EXPECT_EQ(scenario.seed, 3);
    EXPECT_EQ(scenario.changes[4].observability_class, "trivial");
    const Scene actual = apply_scenario(nominal(), scenario);
    ASSERT_EQ(actual.elements.size(), 4u);
    EXPECT_EQ(actual.find("wall")->pose.xyz, Eigen::Vector3d(0.5, 0, 1));
    EXPECT_DOUBLE_EQ(actual.find("column")->pose.rpy.z(), 0.75);
    EXPECT_DOUBLE_EQ(actual.find("duct")->geometry.size.y(), 0.75);
    EXPECT_EQ(actual.find("beam"), nullptr);
    ASSERT_NE(actual.find("crate"), nullptr);
    EXPECT_EQ(actual.elements.back().id, "crate");
    // The nominal scene is untouched.
    EXPECT_EQ(nominal().find("wall")->pose.xyz, Eigen::Vector3d(0, 0, 1));
}

// reference-pipeline §1: a cylinder's radius scales by (fx + fy) / 2 and its length
// by fz, a sphere's radius by (fx + fy + fz) / 3; a box by each factor on its axis.
TEST(Scenario, ResizeFollowsTheReferenceRuleForRoundShapes) {
    const std::string manifest =
        test::write_temp_file("round/nominal.yaml", R"(schema_version: 1
elements:
  - {id: pipe, pose: {xyz: [0, 0, 1]}, geometry: {type: cylinder, radius: 0.5, length: 2}}
  - {id: ball, pose: {xyz: [2, 0, 1]}, geometry: {type: sphere, radius: 0.3}}
  - {id: crate, pose: {xyz: [4, 0, 1]}, geometry: {type: box, size: [1, 2, 3]}}
)");
    const Scene round = load_manifest(manifest);
    const std::string path =
        test::write_temp_file("round/resize.yaml", R"(scenario: {id: r}
deviations:
  - {id: r1, type: resized, target: pipe, scale_factors: [1.2, 0.8, 1.5]}
  - {id: r2, type: resized, target: ball, scale_factors: [1.5, 0.9, 0.6]}
  - {id: r3, type: resized, target: crate, scale_factors: [2, 0.5, 1]}
)");
    const Scene actual = apply_scenario(round, load_scenario(path, round));
    EXPECT_EQ(actual.find("pipe")->geometry.radius, 0.5 * ((1.2 + 0.8) / 2.0));  // 0.5
    EXPECT_EQ(actual.find("pipe")->geometry.length, 2 * 1.5);
    EXPECT_EQ(actual.find("ball")->geometry.radius, 0.3 * ((1.5 + 0.9 + 0.6) / 3.0));
    EXPECT_DOUBLE_EQ(actual.find("ball")->geometry.radius, 0.3);
    EXPECT_EQ(actual.find("crate")->geometry.size, Eigen::Vector3d(2, 1, 3));
}

// A scenario may live in another folder than the manifest: an unexpected mesh
// element's file is found beside the scenario, as a manifest's is beside the manifest.
TEST(Scenario, UnexpectedMeshFileIsRelativeToTheScenario) {
    const std::string path = test::write_temp_file("changes_elsewhere/mesh.yaml",
                                                   R"(scenario: {id: mesh}
deviations:
  - id: m1
    type: unexpected
    element:
      id: tank
      pose: {xyz: [3, -3, 0.5]}
      geometry: {type: mesh, file: meshes/tank.ply, size: [1, 1, 1]}
)");
    const Scenario scenario = load_scenario(path, nominal());
    ASSERT_EQ(scenario.changes.size(), 1u);
    ASSERT_TRUE(scenario.changes[0].element.has_value());
    EXPECT_EQ(std::filesystem::path(scenario.changes[0].element->geometry.mesh_file),
              std::filesystem::path(path).parent_path() / "meshes/tank.ply");
}

TEST(Scenario, HallBHasEightChangesAndTwentyOneActualElements) {
    const Scene hall_b = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    const Scenario scenario = load_scenario(test::hall_b_dir() + "/changes.yaml", hall_b);
    ASSERT_EQ(scenario.changes.size(), 8u);
    const Scene actual = apply_scenario(hall_b, scenario);
    EXPECT_EQ(actual.elements.size(), 21u);
    const Element* window = actual.find("1s7WttW8LF3wo3GFHzG4IH");
    ASSERT_NE(window, nullptr);
    EXPECT_NEAR(window->pose.xyz.x(), 7.322898, 1e-9);
    EXPECT_NEAR(window->pose.xyz.z(), 1.15985, 1e-9);
}

TEST(Scenario, ReadsTheReferenceScenarios) {
    const std::string ers = test::shared_reference_dir() + "/generated/ers";
    if (!std::filesystem::exists(ers)) GTEST_SKIP() << "no " << ers;
    const Scene nominal = load_manifest(ers + "/ers_nominal.yaml");
    const Scenario scenario = load_scenario(ers + "/ers_deviations.yaml", nominal);
    EXPECT_GT(scenario.changes.size(), 20u);
    const Scene actual = apply_scenario(nominal, scenario);
    EXPECT_FALSE(actual.elements.empty());
}

struct BadScenario {
    const char* name;
    const char* text;
    int line;
    const char* says;
};

// gtest names the case by its name (the test list shows it), not by its bytes.
void PrintTo(const BadScenario& c, std::ostream* os) { *os << c.name; }

class ScenarioBadInput : public ::testing::TestWithParam<BadScenario> {};

TEST_P(ScenarioBadInput, SaysFileLineAndWhat) {
    const BadScenario& bad = GetParam();
    const std::string path =
        test::write_temp_file(std::string("s_") + bad.name + ".yaml", bad.text);
    try {
        load_scenario(path, nominal());
        FAIL() << "accepted a bad scenario";
    } catch (const InputError& e) {
        EXPECT_EQ(e.line(), bad.line) << e.what();
        EXPECT_NE(std::string(e.what()).find(bad.says), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind(path + ":", 0), 0u) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioBadInput,
    ::testing::Values(
        BadScenario{"type",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: teleported, "
                    "target: wall}\n",
                    3, "unknown change type 'teleported'"},
        BadScenario{
            "target",
            "scenario: {id: x}\ndeviations:\n  - {id: c, type: missing, target: roof}\n",
            3, "target 'roof' is not an element"},
        BadScenario{
            "twice",
            "scenario: {id: x}\ndeviations:\n  - {id: a, type: missing, target: wall}\n  "
            "- {id: b, type: displaced, target: wall, translation: [1, 0, 0]}\n",
            4, "already has change 'a'"},
        BadScenario{"no_translation",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: displaced, "
                    "target: wall}\n",
                    3, "missing field 'translation'"},
        BadScenario{"scale",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: resized, target: "
                    "wall, scale_factors: [1, -1, 1]}\n",
                    3, "scale_factors must be 3 numbers > 0"},
        BadScenario{"inf",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: displaced, "
                    "target: wall, translation: [.inf, 0, 0]}\n",
                    3, "must be a finite number"},
        BadScenario{"schema", "schema_version: 7\nscenario: {id: x}\ndeviations: []\n", 1,
                    "unknown schema_version 7"},
        BadScenario{"no_scenario", "deviations: []\n", 1, "missing field 'scenario'"},
        BadScenario{"taken",
                    "scenario: {id: x}\ndeviations:\n  - id: c\n    type: unexpected\n   "
                    " element:\n      id: wall\n      pose: {xyz: [0, 0, 0]}\n      "
                    "geometry: {type: box, size: [1, 1, 1]}\n",
                    3, "already in the nominal scene"},
        BadScenario{
            "far_element",
            "scenario: {id: x}\ndeviations:\n  - id: c\n    type: unexpected\n    "
            "element:\n      id: crate\n      pose: {xyz: [123456789012, 0, 0]}\n      "
            "geometry: {type: box, size: [1, 1, 1]}\n",
            7, "element 'crate': 'xyz'[0] = 123456789012 is outside [-1e+06, 1e+06] m"},
        BadScenario{"far_translation",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: displaced, "
                    "target: wall, translation: [0, 1e7, 0]}\n",
                    3, "'translation'[1] = 1e7 is outside"},
        BadScenario{"moved_beyond",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: displaced, "
                    "target: column, translation: [999999, 0, 0]}\n",
                    3, "moves 'column' beyond 1e6 m"},
        BadScenario{"rotation_degrees",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: rotated, target: "
                    "wall, rotation: [0, 0, 45]}\n",
                    3, "'rotation'[2] = 45 is outside"},
        BadScenario{"scale_huge",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: resized, target: "
                    "wall, scale_factors: [1e7, 1, 1]}\n",
                    3,
                    "scale_factors make 'wall' smaller than 1e-6 m or larger than 1e6 m"},
        BadScenario{"scale_tiny",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: resized, target: "
                    "wall, scale_factors: [1, 1e-300, 1]}\n",
                    3, "scale_factors make 'wall'"},
        BadScenario{"seed_huge", "scenario: {id: x, seed: 1e30}\ndeviations: []\n", 1,
                    "'seed' = 1e30 is outside"},
        BadScenario{"dup_target",
                    "scenario: {id: x}\ndeviations:\n  - id: c\n    type: displaced\n    "
                    "target: wall\n    translation: [1, 0, 0]\n    target: column\n",
                    7, "duplicate key 'target' (first at line 5)"},
        BadScenario{"overflow",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: displaced, "
                    "target: wall, translation: [0, 0, 1e400]}\n",
                    3, "overflows a double"},
        BadScenario{"severity",
                    "scenario: {id: x}\ndeviations:\n  - {id: c, type: missing, target: "
                    "wall, severity: 80}\n",
                    3, "'severity' = 80 is outside [0, 1]"},
        BadScenario{"syntax", "scenario: {id: x\ndeviations: []\n", 2,
                    "YAML syntax error"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace deltaseek
