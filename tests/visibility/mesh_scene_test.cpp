// Mesh scenes as `deltaseek import --geometry mesh` writes them, through the visibility
// engine and the sweep.
#include "deltaseek/visibility.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/manifest.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
    const fs::path dir =
        fs::path(test::write_temp_file("mesh_scene/" + name + ".keep", ""))
            .parent_path() /
        name;
    fs::remove_all(dir);
    return dir;
}

Scene imported(const std::string& ifc, const std::string& name, const std::string& args) {
    const fs::path out = fresh_dir(name);
    const auto r = test::run_command(test::cli_path() + " import --quiet --ifc " + ifc +
                                     " --out " + out.string() + " " + args);
    EXPECT_EQ(r.status, 0) << r.err;
    return load_manifest((out / "nominal.yaml").string());
}

// The fixture's 4 x 0.2 x 2.5 m wall (x 1 to 5, y 2 to 2.2) has a 1 x 2.1 m door
// opening at x 2.5 to 3.5. A camera at (3, -1, 1) looking +y sees the nine front
// samples of a 0.4 m box 1 m behind the wall through the opening in mesh mode; the obb
// wall hides them. A box behind the solid part is hidden in both.
TEST(MeshScene, ImportedDoorOpeningIsSeeThrough) {
    const std::string ifc = test::source_dir() + "/scenes/fixtures/ifc/wall_opening.ifc";
    Scene mesh = imported(ifc, "door_mesh", "--geometry mesh");
    Scene obb = imported(ifc, "door_obb", "");
    ASSERT_EQ(mesh.elements.size(), 1u);
    ASSERT_EQ(mesh.elements[0].geometry.type, GeometryType::kMesh);
    ASSERT_EQ(obb.elements[0].geometry.type, GeometryType::kBox);
    for (Scene* scene : {&mesh, &obb}) {
        scene->elements.push_back(test::box_element("behind_door", {3.0, 3.2, 1.0},
                                                    Eigen::Vector3d::Constant(0.4)));
        scene->elements.push_back(test::box_element("behind_wall", {1.8, 3.2, 1.0},
                                                    Eigen::Vector3d::Constant(0.4)));
    }
    const std::vector<Eigen::Isometry3d> camera = {
        isometry_from_pose(Pose{{3.0, -1.0, 1.0}, {0.0, 0.0, M_PI / 2}})};
    const auto count = [&](const Scene& scene) {
        const VisibilityEngine engine(scene);
        const std::vector<SurfaceSamples> targets = {engine.element_samples(1),
                                                     engine.element_samples(2)};
        return engine.visible_samples(targets, camera, CameraModel{});
    };
    const CountMatrix through_mesh = count(mesh), through_box = count(obb);
    EXPECT_EQ(through_mesh(0, 0), 9);
    EXPECT_EQ(through_box(0, 0), 0);
    EXPECT_EQ(through_mesh(1, 0), 0);
    EXPECT_EQ(through_box(1, 0), 0);
}

// Hall B imported as meshes (11 meshes, the overlay's 2 boxes) with the shipped
// scenario: the sweep's pose counts recorded in docs/ifc-import.md ("Hall B study, box
// vs mesh"). Only I1, whose window is a mesh here, differs from the box scene.
TEST(MeshScene, HallBMeshSweep) {
    const std::string ifc = test::shared_reference_dir() + "/ERS_B_STRUCT.ifc";
    if (!fs::exists(ifc)) GTEST_SKIP() << "reference IFC " << ifc << " not found";
    const fs::path out = fresh_dir("hall_b_mesh");
    const auto import = test::run_command(
        test::cli_path() + " import --quiet --ifc " + ifc + " --out " + out.string() +
        " --geometry mesh --room 2.7 -6.55 10.1 6.5 --z -0.2 2.55 --room-id hall_b "
        "--overlay " +
        test::source_dir() + "/scenes/overlays/hall_b_fitout.yaml");
    ASSERT_EQ(import.status, 0) << import.err;
    const Scene scene = load_manifest((out / "nominal.yaml").string());
    ASSERT_NE(scene.find("1s7WttW8LF3wo3GFHzG4IH"), nullptr);  // I1's window
    EXPECT_EQ(scene.find("1s7WttW8LF3wo3GFHzG4IH")->geometry.type, GeometryType::kMesh);
    const VisibilityEngine engine(scene);
    EXPECT_EQ(engine.element_count(), 13);
    EXPECT_EQ(engine.mesh_count(), 11);
    EXPECT_EQ(engine.geometry_id(scene.elements.size() - 2), 0);  // fitout-rack-a
    EXPECT_EQ(engine.geometry_id(scene.elements.size() - 1), 1);  // fitout-cabinet-b

    const auto sweep =
        test::run_command(test::cli_path() + " sweep --threads 1 --json --manifest " +
                          (out / "nominal.yaml").string() + " --scenario " +
                          test::hall_b_dir() + "/changes.yaml --room 2.9 -6.2 9.9 6.3");
    ASSERT_EQ(sweep.status, 0) << sweep.err;
    const auto doc = nlohmann::ordered_json::parse(sweep.out);
    const std::vector<int> chassis = {30, 23, 0, 0, 10, 14, 16, 29};
    const std::vector<int> wrist = {163, 107, 69, 35, 62, 76, 74, 98};
    std::vector<int> got_chassis, got_wrist;
    for (const auto& [id, n] : doc["per_sensor"]["chassis"]["counts"].items()) {
        got_chassis.push_back(n.get<int>());
    }
    for (const auto& [id, n] : doc["per_sensor"]["wrist"]["counts"].items()) {
        got_wrist.push_back(n.get<int>());
    }
    EXPECT_EQ(got_chassis, chassis);
    EXPECT_EQ(got_wrist, wrist);
    EXPECT_EQ(doc["per_sensor"]["chassis"]["distinct_poses"], 240);
    EXPECT_EQ(doc["per_sensor"]["wrist"]["distinct_poses"], 1200);
}

}  // namespace
}  // namespace deltaseek
