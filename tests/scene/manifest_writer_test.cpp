#include "deltaseek/manifest_writer.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "deltaseek/manifest.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

Scene sample_scene() {
    Scene s;
    s.source.type = "ifc";
    s.source.file = "x.ifc";
    s.source.ifc_schema = "IFC2X3";
    s.source.geometry_approximation = "oriented_bounding_box";
    s.source.skipped_degenerate_products = 2;
    s.source.notes = "Length unit FOOT = 0.3048 m: it's \"quoted\"";
    SceneRoom room;
    room.id = "hall_b";
    room.bounds = {2.7, -6.55, 10.1, 6.5};
    room.z_range = {-0.2, 2.55};
    room.parent_elements = 131;
    s.source.room = room;
    s.world_name = "w";
    Element a;
    a.id = "0KvanlNQrCphrCb4tAxX$N";
    a.ifc_class = "IfcWallStandardCase";
    a.name = "Basic Wall:Generic - 8\":294750";
    a.pose.xyz = {2.796055385123, 0.104399145, 1.275};
    a.pose.rpy = {0.0, 0.0, -1.586517708};
    a.geometry.size = {12.510270769, 0.2032, 2.55};
    Element b = a;
    b.id = "mesh_one";
    b.geometry.type = GeometryType::kMesh;
    b.geometry.mesh_file = "meshes/mesh_one.ply";
    b.rgba = {0.25, 0.55, 0.72, 0.55};
    b.collision = false;
    s.elements = {a, b};
    return s;
}

TEST(ManifestWriter, RoundTripsThroughTheReader) {
    const Scene s = sample_scene();
    const std::string path = test::write_temp_file("writer/scene.yaml", "");
    write_manifest(s, path);
    const Scene back = load_manifest(path);
    ASSERT_EQ(back.elements.size(), 2u);
    EXPECT_EQ(back.source.skipped_degenerate_products, 2);
    EXPECT_EQ(back.source.notes, s.source.notes);
    ASSERT_TRUE(back.source.room);
    EXPECT_EQ(back.source.room->parent_elements, 131);
    EXPECT_DOUBLE_EQ(back.source.room->bounds[1], -6.55);
    for (std::size_t i = 0; i < 2; ++i) {
        const Element& x = s.elements[i];
        const Element& y = back.elements[i];
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.name, y.name);
        EXPECT_LT((x.pose.xyz - y.pose.xyz).cwiseAbs().maxCoeff(), 1e-9);
        EXPECT_LT((x.geometry.size - y.geometry.size).cwiseAbs().maxCoeff(), 1e-9);
        EXPECT_EQ(x.rgba, y.rgba);
        EXPECT_EQ(x.collision, y.collision);
    }
    EXPECT_EQ(back.elements[1].geometry.type, GeometryType::kMesh);
    EXPECT_EQ(std::filesystem::path(back.elements[1].geometry.mesh_file),
              std::filesystem::path(path).parent_path() / "meshes/mesh_one.ply");
}

// Whatever the reader accepted reads back bit for bit: the shipped scene, and small
// values that 9 decimals would round (1e-308 used to come out as 0.0).
// round(x, 9) as PyYAML writes it: python3 -c "import yaml; print(yaml.safe_dump(
// [round(x, 9) for x in (5e-05, -7e-08, 2.0, 1.5e-06, 2.796055385123)]))" prints
// 5.0e-05, -7.0e-08, 2.0, 1.5e-06, 2.796055385; a value under 1e-3 that 9 decimals
// would change keeps all its digits (1.2345678e-05).
TEST(ManifestWriter, NumbersAsPyYamlWritesThem) {
    Scene s = sample_scene();
    s.elements.resize(1);
    s.elements[0].pose.rpy = {5e-05, -7e-08, -0.0};
    s.elements[0].geometry.size = {2.0, 1.5e-06, 1.2345678e-05};
    const std::string text = manifest_yaml(s);
    EXPECT_NE(
        text.find("      rpy:\n        - 5.0e-05\n        - -7.0e-08\n        - 0.0\n"),
        std::string::npos)
        << text;
    EXPECT_NE(
        text.find(
            "      size:\n        - 2.0\n        - 1.5e-06\n        - 1.2345678e-05\n"),
        std::string::npos)
        << text;
    EXPECT_NE(text.find("    - 2.796055385\n"), std::string::npos) << text;
    const std::string path = test::write_temp_file("writer/small.yaml", text);
    const Scene back = load_manifest(path);
    ASSERT_EQ(back.elements.size(), 1u);
    EXPECT_EQ(back.elements[0].pose.rpy, Eigen::Vector3d(5e-05, -7e-08, 0.0));
    EXPECT_EQ(back.elements[0].geometry.size, s.elements[0].geometry.size);
}

// yaml-cpp writes these plain; PyYAML would read them as an int, a float, a bool and
// a date (python3 -c "import yaml; print(yaml.safe_dump(['1200', '4.5', 'yes',
// '2001-12-14']))" quotes each as '1200'), so they are quoted; 1e5 is a string to
// PyYAML (no dot) and stays plain.
TEST(ManifestWriter, StringsPyYamlWouldReadAsOtherValuesAreQuoted) {
    Scene s = sample_scene();
    s.elements.resize(1);
    s.elements[0].id = "4.5";
    s.elements[0].name = "1200";
    s.elements[0].ifc_class = "yes";
    s.world_name = "2001-12-14";
    s.frame_id = "1e5";
    const std::string text = manifest_yaml(s);
    for (const char* line : {"- id: '4.5'\n", "  name: '1200'\n", "  ifc_class: 'yes'\n",
                             "  name: '2001-12-14'\n", "  frame_id: 1e5\n"}) {
        EXPECT_NE(text.find(line), std::string::npos) << line << text;
    }
    const std::string path = test::write_temp_file("writer/strings.yaml", text);
    const Scene back = load_manifest(path);
    ASSERT_EQ(back.elements.size(), 1u);
    EXPECT_EQ(back.elements[0].id, "4.5");
    EXPECT_EQ(back.elements[0].name, "1200");
    EXPECT_EQ(back.elements[0].ifc_class, "yes");
    EXPECT_EQ(back.world_name, "2001-12-14");
    EXPECT_EQ(back.frame_id, "1e5");
}

TEST(ManifestWriter, WhatTheReaderAcceptedReadsBackExactly) {
    Scene s = load_manifest(test::hall_b_dir() + "/nominal.yaml");
    Element& small = s.elements.front();
    small.geometry.size = {1.234567e-6, 2.5e-5, 7.77777777777e-4};
    small.pose.rpy = {1e-12, -3.3e-10, 0.0};
    const std::string path = test::write_temp_file("writer/exact.yaml", "");
    write_manifest(s, path);
    const Scene back = load_manifest(path);
    ASSERT_EQ(back.elements.size(), s.elements.size());
    for (std::size_t i = 0; i < s.elements.size(); ++i) {
        EXPECT_EQ(back.elements[i].pose.xyz, s.elements[i].pose.xyz) << i;
        EXPECT_EQ(back.elements[i].pose.rpy, s.elements[i].pose.rpy) << i;
        EXPECT_EQ(back.elements[i].geometry.size, s.elements[i].geometry.size) << i;
        EXPECT_EQ(back.elements[i].rgba, s.elements[i].rgba) << i;
    }
    const std::string text = manifest_yaml(s);
    EXPECT_NE(text.find("- 1.234567e-06\n"), std::string::npos) << text;
    EXPECT_NE(text.find("- 2.5e-05\n"), std::string::npos) << text;  // PyYAML's form
    EXPECT_NE(text.find("- -3.3e-10\n"), std::string::npos) << text;
}

TEST(ManifestWriter, WritesTheReferenceLayout) {
    const std::string text = manifest_yaml(sample_scene());
    EXPECT_EQ(text.rfind("schema_version: 1\nsource:\n  type: ifc\n", 0), 0u) << text;
    EXPECT_NE(text.find("- 1.275\n"), std::string::npos);        // trailing zeros dropped
    EXPECT_NE(text.find("- 2.796055385\n"), std::string::npos);  // 9 decimals
    EXPECT_NE(text.find("- 0.0\n"), std::string::npos);
    EXPECT_NE(text.find("- -9.81\n"), std::string::npos);
    EXPECT_NE(text.find("file: meshes/mesh_one.ply"), std::string::npos);
    EXPECT_NE(text.find("static: true"), std::string::npos);
}

// The reference manifests survive a read-write-read cycle.
TEST(ManifestWriter, ReferenceRoundTrip) {
    const std::string reference = test::shared_reference_dir() +
                                  "/ros2_ws/src/deltaseek_gazebo/config/benchmarks/"
                                  "hall_b_ablation_nominal.yaml";
    if (!std::filesystem::exists(reference)) GTEST_SKIP() << "no " << reference;
    const Scene a = load_manifest(reference);
    const std::string path = test::write_temp_file("writer/hall_b.yaml", "");
    write_manifest(a, path);
    const Scene b = load_manifest(path);
    ASSERT_EQ(a.elements.size(), b.elements.size());
    for (std::size_t i = 0; i < a.elements.size(); ++i) {
        EXPECT_EQ(a.elements[i].id, b.elements[i].id);
        EXPECT_EQ(a.elements[i].pose.xyz, b.elements[i].pose.xyz);
        EXPECT_EQ(a.elements[i].geometry.size, b.elements[i].geometry.size);
        EXPECT_EQ(a.elements[i].name, b.elements[i].name);
    }
    EXPECT_EQ(a.source.room->parent_elements, b.source.room->parent_elements);
    EXPECT_EQ(a.source.notes, b.source.notes);
}

}  // namespace
}  // namespace deltaseek
