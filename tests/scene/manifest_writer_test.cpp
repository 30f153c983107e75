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
    EXPECT_NE(text.find("- 0.000025\n"), std::string::npos) << text;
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
