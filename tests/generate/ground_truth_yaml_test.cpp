// The ground truth against the reference pipeline's own files, loaded as YAML and
// compared field by field (numbers as exact doubles).
#include "deltaseek/ground_truth.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "deltaseek/scenario.h"
#include "deltaseek/scene_bundle.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

// A scalar that reads as an integer or float, and whether it was written as one.
bool is_integer_text(const std::string& s) {
    return !s.empty() && s.find_first_not_of("-0123456789") == std::string::npos;
}

// Every path where `ours` and `reference` differ: a key in one only, a key out of
// order, a list length, a scalar. Numbers compare as exact doubles (and integer with
// integer), other scalars as text.
void compare(const YAML::Node& ours, const YAML::Node& reference, const std::string& path,
             std::vector<std::string>& differences) {
    if (ours.Type() != reference.Type()) {
        differences.push_back(path + ": node kinds differ");
        return;
    }
    if (ours.IsMap()) {
        std::vector<std::string> our_keys, reference_keys;
        for (const auto& item : ours) our_keys.push_back(item.first.as<std::string>());
        for (const auto& item : reference)
            reference_keys.push_back(item.first.as<std::string>());
        for (const std::string& key : our_keys) {
            if (!reference[key])
                differences.push_back(path + "/" + key + ": only in ours");
        }
        for (const std::string& key : reference_keys) {
            if (!ours[key]) {
                differences.push_back(path + "/" + key + ": only in the reference");
            } else {
                compare(ours[key], reference[key], path + "/" + key, differences);
            }
        }
        std::vector<std::string> shared;
        for (const std::string& key : our_keys)
            if (reference[key]) shared.push_back(key);
        std::vector<std::string> reference_shared;
        for (const std::string& key : reference_keys)
            if (ours[key]) reference_shared.push_back(key);
        if (shared != reference_shared)
            differences.push_back(path + ": key order differs");
        return;
    }
    if (ours.IsSequence()) {
        if (ours.size() != reference.size()) {
            differences.push_back(path + ": " + std::to_string(ours.size()) + " vs " +
                                  std::to_string(reference.size()) + " items");
            return;
        }
        for (std::size_t i = 0; i < ours.size(); ++i) {
            compare(ours[i], reference[i], path + "[" + std::to_string(i) + "]",
                    differences);
        }
        return;
    }
    if (!ours.IsScalar()) return;  // both null
    const std::string a = ours.Scalar(), b = reference.Scalar();
    double x = 0.0, y = 0.0;
    const bool numbers = YAML::convert<double>::decode(ours, x) &&
                         YAML::convert<double>::decode(reference, y);
    if (numbers) {
        if (x != y || is_integer_text(a) != is_integer_text(b))
            differences.push_back(path + ": " + a + " vs " + b);
    } else if (a != b) {
        differences.push_back(path + ": '" + a + "' vs '" + b + "'");
    }
}

std::vector<std::string> differences(const std::string& manifest,
                                     const std::string& scenario,
                                     const std::string& reference) {
    const SceneBundle bundle = load_scene_files(manifest, scenario);
    const std::string text =
        ground_truth_yaml(bundle.nominal, bundle.scenario, bundle.actual);
    std::vector<std::string> found;
    compare(YAML::Load(text), YAML::LoadFile(reference), "", found);
    return found;
}

std::string reference(const std::string& path) {
    return test::shared_reference_dir() + "/" + path;
}

const std::string kBenchmarks = "ros2_ws/src/deltaseek_gazebo/config/benchmarks/";

TEST(GroundTruth, ErsStoreyAgreesFieldByFieldWithTheReference) {
    const auto found =
        differences(reference("generated/ers/ers_nominal.yaml"),
                    reference("generated/ers/ers_deviations.yaml"),
                    reference("generated/ers/ers_d20_s1_ground_truth.yaml"));
    EXPECT_TRUE(found.empty()) << found.size() << " differences, first " << found[0];
}

TEST(GroundTruth, DemoAndHallBTaskAgreeWithTheReference) {
    auto found = differences(
        reference(kBenchmarks + "demo_nominal.yaml"),
        reference(kBenchmarks + "demo_deviations.yaml"),
        reference(
            "ros2_ws/src/deltaseek_gazebo/worlds/generated/demo_ground_truth.yaml"));
    EXPECT_TRUE(found.empty()) << found[0];
    found = differences(reference("generated/room/room_nominal.yaml"),
                        reference(kBenchmarks + "hall_b_deviations.yaml"),
                        reference("generated/room/hall_b_task_ground_truth.yaml"));
    EXPECT_TRUE(found.empty()) << found[0];
}

TEST(GroundTruth, HallBAblationDiffersOnlyInTheNoteKey) {
    // Our manifest reader keeps source.fitout_note as source.notes (manifest.h).
    const auto found =
        differences(reference(kBenchmarks + "hall_b_ablation_nominal.yaml"),
                    reference(kBenchmarks + "hall_b_ablation_deviations.yaml"),
                    reference("generated/ablation/hall_b_ablation_ground_truth.yaml"));
    const std::vector<std::string> expected = {
        "/source/notes: only in ours", "/source/fitout_note: only in the reference"};
    EXPECT_EQ(found, expected);
}

TEST(GroundTruth, MagnitudesAndNullsWorkedByHand) {
    const std::string nominal =
        test::write_temp_file("gt/nominal.yaml", R"(schema_version: 1
source: {type: manual}
world: {name: w, frame_id: site}
elements:
  - id: a
    pose: {xyz: [0, 0, 1]}
    geometry: {type: box, size: [1, 2, 3]}
  - id: b
    ifc_class: IfcColumn
    pose: {xyz: [2, 0, 1]}
    geometry: {type: cylinder, radius: 0.5, length: 2}
  - id: c
    pose: {xyz: [4, 0, 1]}
    geometry: {type: box, size: [1, 1, 1]}
)");
    const std::string scenario =
        test::write_temp_file("gt/scenario.yaml", R"(scenario: {id: s, seed: 7}
deviations:
  - {id: d1, type: displaced, target: a, severity: 0.25, class: height, translation: [0.1, 0.2, 0]}
  - {id: d2, type: resized, target: b, severity: 0.5, scale_factors: [1.2, 0.6, 1.1]}
  - {id: d3, type: missing, target: c, severity: 1}
)");
    const SceneBundle bundle = load_scene_files(nominal, scenario);
    const YAML::Node gt =
        YAML::Load(ground_truth_yaml(bundle.nominal, bundle.scenario, bundle.actual));
    EXPECT_EQ(gt["scenario_id"].as<std::string>(), "s");
    EXPECT_EQ(gt["seed"].as<int>(), 7);
    EXPECT_EQ(gt["frame_id"].as<std::string>(), "site");
    EXPECT_EQ(gt["source"]["type"].as<std::string>(), "manual");
    EXPECT_EQ(gt["summary"]["nominal_element_count"].as<int>(), 3);
    EXPECT_EQ(gt["summary"]["actual_element_count"].as<int>(), 2);
    EXPECT_EQ(gt["summary"]["deviation_count"].as<int>(), 3);
    const YAML::Node d = gt["discrepancies"];
    ASSERT_EQ(d.size(), 3u);
    // python3 -c "import math; print(round(math.sqrt(0.1**2 + 0.2**2), 9))"
    EXPECT_EQ(d[0]["magnitude"].Scalar(), "0.223606798");
    EXPECT_EQ(d[0]["class"].Scalar(), "height");
    EXPECT_EQ(d[0]["element_class"].Scalar(), "IfcBuildingElementProxy");
    EXPECT_EQ(d[0]["actual_pose"]["xyz"][1].Scalar(), "0.2");
    EXPECT_FALSE(d[1]["class"]);  // not given: not written, as the reference does
    // max(|1.2 - 1|, |0.6 - 1|, |1.1 - 1|) = 0.4 (0.4 exactly after round(x, 9)).
    EXPECT_EQ(d[1]["magnitude"].Scalar(), "0.4");
    EXPECT_EQ(d[1]["element_class"].Scalar(), "IfcColumn");
    // radius 0.5 x (1.2 + 0.6) / 2, length 2 x 1.1, as CPython prints them.
    EXPECT_EQ(d[1]["actual_geometry"]["radius"].Scalar(), "0.44999999999999996");
    EXPECT_EQ(d[1]["actual_geometry"]["length"].Scalar(), "2.2");
    EXPECT_EQ(d[2]["magnitude"].Scalar(), "1.0");
    EXPECT_TRUE(d[2]["actual_pose"].IsNull());
    EXPECT_TRUE(d[2]["actual_geometry"].IsNull());
    EXPECT_EQ(d[2]["reference_geometry"]["size"][0].Scalar(), "1.0");
}

// A turn of 4e-06 rad (storey 1, seed 6): the magnitude round(4e-06, 9) and the
// actual rpy as PyYAML writes them (4.0e-06; a bare 4e-06 is a string to PyYAML).
TEST(GroundTruth, NumbersAsPyYamlWritesThem) {
    Scene nominal;
    nominal.elements = {test::box_element("wall", {0, 0, 1}, {4, 0.2, 2})};
    Scenario scenario;
    scenario.id = "small";
    Change turn;
    turn.id = "r";
    turn.type = ChangeType::kRotated;
    turn.target = "wall";
    turn.rotation = {4e-06, 0.0, 0.0};
    scenario.changes = {turn};
    const Scene actual = apply_scenario(nominal, scenario);
    const std::string text = ground_truth_yaml(nominal, scenario, actual);
    EXPECT_NE(text.find("    magnitude: 4.0e-06\n"), std::string::npos) << text;
    EXPECT_NE(text.find("      rpy:\n        - 4.0e-06\n"), std::string::npos) << text;
}

TEST(GroundTruth, MeshFilesAreNamedRelativeToTheOutputFolder) {
    Scene nominal;
    Element wall;
    wall.id = "wall";
    wall.geometry.type = GeometryType::kMesh;
    wall.geometry.size = {4.0, 0.2, 3.0};
    wall.geometry.mesh_file = "/data/site/scene/meshes/wall.ply";
    nominal.elements = {wall};
    Scenario scenario;
    scenario.id = "m";
    Change move;
    move.id = "d";
    move.type = ChangeType::kDisplaced;
    move.target = "wall";
    move.translation = {0.5, 0.0, 0.0};
    scenario.changes = {move};
    const Scene actual = apply_scenario(nominal, scenario);
    const YAML::Node gt =
        YAML::Load(ground_truth_yaml(nominal, scenario, actual, "/data/site/worlds"));
    const YAML::Node d = gt["discrepancies"][0];
    EXPECT_EQ(d["reference_geometry"]["type"].Scalar(), "mesh");
    EXPECT_EQ(d["reference_geometry"]["file"].Scalar(), "../scene/meshes/wall.ply");
    EXPECT_EQ(d["actual_geometry"]["file"].Scalar(), "../scene/meshes/wall.ply");
    EXPECT_EQ(d["actual_pose"]["xyz"][0].Scalar(), "0.5");
    EXPECT_EQ(d["magnitude"].Scalar(), "0.5");
}

}  // namespace
}  // namespace deltaseek
