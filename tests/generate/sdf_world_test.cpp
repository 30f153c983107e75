// Gazebo SDF worlds: the reference layout, model names, determinism, the Hall B golden
// file, and mesh elements placed where deltaseek places them.
#include "deltaseek/sdf_world.h"

#include <filesystem>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "deltaseek/manifest.h"
#include "deltaseek/mesh_io.h"
#include "deltaseek/pose.h"
#include "deltaseek/scenario.h"
#include "deltaseek/scene_bundle.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

TEST(SdfModelName, MatchesTheReferenceCleaningAndSha1) {
    // Values from python3 -c "import hashlib, re; v = ID; c = re.sub(r'[^A-Za-z0-9_]+',
    //   '_', v).strip('_') or 'element';
    //   print(f'ifc_{c[:48]}_{hashlib.sha1(v.encode()).hexdigest()[:8]}')"
    EXPECT_EQ(sdf_model_name("05LeiFLbH7dBxLmOb3F9W7"),
              "ifc_05LeiFLbH7dBxLmOb3F9W7_5cc353a7");
    EXPECT_EQ(sdf_model_name("0fZ$MiOnzIshQgTqMC2x8T"),
              "ifc_0fZ_MiOnzIshQgTqMC2x8T_36bd11d2");
    EXPECT_EQ(sdf_model_name("__a--b  c__"), "ifc_a_b_c_1b23d9f0");
    EXPECT_EQ(sdf_model_name("!!!"), "ifc_element_9a7b006d");
    EXPECT_EQ(sdf_model_name(""), "ifc_element_da39a3ee");
    EXPECT_EQ(sdf_model_name(std::string(60, 'x')),
              "ifc_xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx_06ced2e0");
    // The cut is of the cleaned id: "ab---" becomes "ab_" first.
    EXPECT_EQ(sdf_model_name("ab---" + std::string(50, 'y')),
              "ifc_ab_yyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyyy_adc2d8cb");
    // A two-byte UTF-8 letter is one run; the hash is of the UTF-8 bytes.
    EXPECT_EQ(sdf_model_name("Tr\xc3\xa4ger 1"), "ifc_Tr_ger_1_a9072600");
    EXPECT_EQ(sdf_model_name("_keep_inner__underscores_"),
              "ifc_keep_inner__underscores_e47c2bda");
}

Scene small_scene() {
    Scene scene;
    scene.gravity = {0.0, 0.0, -1.625};
    Element b = test::box_element("b", {1.0, 2.0, 0.5}, {1.0, 0.5, 1.0}, 0.1);
    b.rgba = {0.1, 0.2, 0.3, 1.0};
    b.collision = false;
    Element pipe = test::box_element("A pipe", {0.0, 0.0, 2.0}, {0, 0, 0});
    pipe.geometry.type = GeometryType::kCylinder;
    pipe.geometry.radius = 0.05;
    pipe.geometry.length = 3.0;
    pipe.is_static = false;
    Element ball = test::box_element("a", {1.0 / 3.0, 0.0, 0.2}, {0, 0, 0});
    ball.geometry.type = GeometryType::kSphere;
    ball.geometry.radius = 0.2;
    scene.elements = {b, pipe, ball};
    return scene;
}

TEST(SdfWorld, WritesTheReferenceLayout) {
    const Scene scene = small_scene();
    const std::string sdf = sdf_world(scene, scene.elements, "w<&\">").sdf;
    const std::string head =
        "<?xml version=\"1.0\"?>\n"
        "<sdf version=\"1.10\">\n"
        "  <world name=\"w&lt;&amp;&quot;&gt;\">\n"
        "    <physics name=\"default_physics\" type=\"ignored\">\n"
        "      <max_step_size>0.003</max_step_size>\n"
        "      <real_time_factor>1.0</real_time_factor>\n"
        "    </physics>\n"
        "    <plugin filename=\"gz-sim-physics-system\" "
        "name=\"gz::sim::systems::Physics\" />\n"
        "    <plugin filename=\"gz-sim-user-commands-system\" "
        "name=\"gz::sim::systems::UserCommands\" />\n"
        "    <plugin filename=\"gz-sim-scene-broadcaster-system\" "
        "name=\"gz::sim::systems::SceneBroadcaster\" />\n"
        "    <plugin filename=\"gz-sim-sensors-system\" "
        "name=\"gz::sim::systems::Sensors\">\n"
        "      <render_engine>ogre2</render_engine>\n"
        "    </plugin>\n"
        "    <plugin filename=\"gz-sim-imu-system\" name=\"gz::sim::systems::Imu\" />\n"
        "    <gravity>0 0 -1.625</gravity>\n"
        "    <scene>\n"
        "      <ambient>0.55 0.55 0.55 1</ambient>\n"
        "      <background>0.78 0.84 0.92 1</background>\n"
        "      <shadows>false</shadows>\n"
        "    </scene>\n"
        "    <light type=\"directional\" name=\"sun\">\n"
        "      <cast_shadows>false</cast_shadows>\n"
        "      <pose>0 0 10 0 0 0</pose>\n"
        "      <diffuse>0.9 0.9 0.9 1</diffuse>\n"
        "      <direction>-0.4 0.2 -0.9</direction>\n"
        "    </light>\n";
    ASSERT_EQ(sdf.substr(0, head.size()), head);
    // Sorted by id in byte order: "A pipe" < "a" < "b".
    const std::size_t pipe = sdf.find(sdf_model_name("A pipe"));
    const std::size_t ball = sdf.find(sdf_model_name("a"));
    const std::size_t box = sdf.find(sdf_model_name("b"));
    ASSERT_NE(box, std::string::npos);
    EXPECT_LT(pipe, ball);
    EXPECT_LT(ball, box);
    // A box without collision, numbers as %.9g.
    const std::string box_model = "    <model name=\"" + sdf_model_name("b") +
                                  "\">\n"
                                  "      <static>true</static>\n"
                                  "      <pose>1 2 0.5 0 0 0.1</pose>\n"
                                  "      <link name=\"link\">\n"
                                  "        <visual name=\"visual\">\n"
                                  "          <geometry>\n"
                                  "            <box>\n"
                                  "              <size>1 0.5 1</size>\n"
                                  "            </box>\n"
                                  "          </geometry>\n"
                                  "          <material>\n"
                                  "            <ambient>0.1 0.2 0.3 1</ambient>\n"
                                  "            <diffuse>0.1 0.2 0.3 1</diffuse>\n"
                                  "          </material>\n"
                                  "        </visual>\n"
                                  "      </link>\n"
                                  "    </model>\n"
                                  "  </world>\n"
                                  "</sdf>\n";
    EXPECT_EQ(sdf.substr(box - 17), box_model);
    EXPECT_NE(sdf.find("<static>false</static>"), std::string::npos);
    EXPECT_NE(sdf.find("<radius>0.05</radius>\n              <length>3</length>"),
              std::string::npos);
    EXPECT_NE(sdf.find("<pose>0.333333333 0 0.2 0 0 0</pose>"), std::string::npos);
    EXPECT_NE(sdf.find("<sphere>\n              <radius>0.2</radius>"),
              std::string::npos);
}

TEST(SdfWorld, SameInputSameBytes) {
    const SceneBundle hall_b = load_scene_folder(test::hall_b_dir());
    const std::string once = sdf_world(hall_b.actual, hall_b.actual.elements, "w").sdf;
    const SceneBundle again = load_scene_folder(test::hall_b_dir());
    EXPECT_EQ(sdf_world(again.actual, again.actual.elements, "w").sdf, once);
}

// Regenerate with: deltaseek generate world --scene scenes/hall_b --out
// tests/generate/golden (then review the diff by eye).
TEST(SdfWorld, HallBMatchesTheGoldenFiles) {
    const SceneBundle hall_b = load_scene_folder(test::hall_b_dir());
    const std::string golden = test::source_dir() + "/tests/generate/golden/";
    const std::string world = hall_b.nominal.world_name;
    EXPECT_EQ(sdf_world(hall_b.nominal, hall_b.nominal.elements, world).sdf,
              test::read_file(golden + "hall_b_ablation_nominal.sdf"));
    EXPECT_EQ(
        sdf_world(hall_b.nominal, hall_b.actual.elements, world + "_hall_b_ablation").sdf,
        test::read_file(golden + "hall_b_ablation_deviated.sdf"));
}

// --- mesh elements ---------------------------------------------------------------

struct MeshModel {
    std::string uri;
    Eigen::Vector3d scale;
    Pose model;
    Pose visual;
};

Eigen::Vector3d three(const std::string& text, int first = 0) {
    std::istringstream in(text);
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return {v.at(first), v.at(first + 1), v.at(first + 2)};
}

MeshModel mesh_model(const std::string& sdf, const std::string& id) {
    const std::size_t at = sdf.find("<model name=\"" + sdf_model_name(id) + "\">");
    EXPECT_NE(at, std::string::npos);
    const std::string model = sdf.substr(at, sdf.find("</model>", at) - at);
    const std::string visual = model.substr(model.find("<visual"));
    const auto tag = [](const std::string& text, const std::string& name) {
        const std::size_t open = text.find("<" + name + ">") + name.size() + 2;
        return text.substr(open, text.find("</" + name + ">", open) - open);
    };
    MeshModel m;
    m.uri = tag(visual, "uri");
    m.scale = three(tag(visual, "scale"));
    const std::string model_pose = tag(model, "pose");
    m.model = {three(model_pose), three(model_pose, 3)};
    const std::string visual_pose = tag(visual, "pose");
    m.visual = {three(visual_pose), three(visual_pose, 3)};
    return m;
}

// Imports the wall-with-an-opening fixture as a mesh into a fresh folder.
Scene imported_mesh_scene(const fs::path& dir) {
    fs::remove_all(dir);
    const auto r =
        test::run_cli("import --quiet --geometry mesh --ifc " + test::source_dir() +
                      "/scenes/fixtures/ifc/wall_opening.ifc --out " + dir.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return load_manifest((dir / "nominal.yaml").string());
}

// Every vertex where the simulator puts it (model pose, visual pose, scale) equals
// where deltaseek puts it (world_from_file), to %.9g.
void expect_placed_as_deltaseek(const Element& e, const MeshModel& m,
                                const TriangleMesh& file_mesh,
                                const TriangleMesh& named) {
    ASSERT_EQ(named.vertices.size(), file_mesh.vertices.size());
    const Eigen::Isometry3d world_from_visual =
        isometry_from_pose(m.model) * isometry_from_pose(m.visual);
    double worst = 0.0;
    for (std::size_t i = 0; i < named.vertices.size(); ++i) {
        const Eigen::Vector3d sim =
            world_from_visual * named.vertices[i].cwiseProduct(m.scale);
        const Eigen::Vector4d ours =
            e.geometry.world_from_file * file_mesh.vertices[i].homogeneous();
        worst = std::max(worst, (sim - ours.head<3>()).norm());
    }
    EXPECT_LT(worst, 1e-5);  // float32 PLY vertices, 9 significant digits in the SDF
}

TEST(SdfWorld, MeshIsNamedRelativeToTheOutputFolderAndPlacedExactly) {
    const fs::path root =
        fs::path(test::write_temp_file("sdf_mesh/.keep", "")).parent_path();
    const Scene nominal = imported_mesh_scene(root / "scene");
    const Element& wall = nominal.elements[0];
    ASSERT_EQ(wall.geometry.type, GeometryType::kMesh);
    const TriangleMesh file_mesh = read_ply(wall.geometry.mesh_file);

    // Turned about its centre: world_from_file stays a rotation, so the PLY is named.
    Scenario scenario;
    Change turn;
    turn.type = ChangeType::kRotated;
    turn.target = wall.id;
    turn.rotation = {0.0, 0.1, 0.4};
    scenario.changes = {turn};
    const Scene actual = apply_scenario(nominal, scenario);
    for (const Scene* scene : {&nominal, &actual}) {
        SdfOptions options;
        options.out_dir = (root / "worlds").string();
        const SdfWorld world = sdf_world(*scene, scene->elements, "w", options);
        EXPECT_TRUE(world.meshes.empty());
        const MeshModel m = mesh_model(world.sdf, wall.id);
        EXPECT_EQ(
            m.uri,
            "../scene/" +
                fs::path(wall.geometry.mesh_file).parent_path().filename().string() +
                "/" + fs::path(wall.geometry.mesh_file).filename().string());
        EXPECT_EQ(m.scale, Eigen::Vector3d::Ones());
        const TriangleMesh named =
            read_ply((root / "worlds" / m.uri).lexically_normal().string());
        expect_placed_as_deltaseek(scene->elements[0], m, file_mesh, named);
    }
}

TEST(SdfWorld, ResizedRotatedMeshIsWrittenTransformedBesideTheWorld) {
    const fs::path root =
        fs::path(test::write_temp_file("sdf_shear/.keep", "")).parent_path();
    Scene nominal = imported_mesh_scene(root / "scene");
    Element& wall = nominal.elements[0];
    wall.pose.rpy = {0.0, 0.0, 0.5};  // the box turned against the file's axes
    Scenario scenario;
    Change resize;
    resize.type = ChangeType::kResized;
    resize.target = wall.id;
    resize.scale_factors = {2.0, 1.0, 1.0};
    scenario.changes = {resize};
    const Scene actual = apply_scenario(nominal, scenario);
    SdfOptions options;
    options.out_dir = (root / "worlds").string();
    options.mesh_folder = "moved";
    const SdfWorld world = sdf_world(actual, actual.elements, "w", options);
    ASSERT_EQ(world.meshes.size(), 1u);
    EXPECT_EQ(world.meshes[0].first, "moved/" + sdf_model_name(wall.id) + ".ply");
    const MeshModel m = mesh_model(world.sdf, wall.id);
    EXPECT_EQ(m.uri, world.meshes[0].first);
    EXPECT_EQ(m.scale, Eigen::Vector3d::Ones());
    const std::string written =
        test::write_temp_file("sdf_shear/moved.ply", world.meshes[0].second);
    expect_placed_as_deltaseek(actual.elements[0], m, read_ply(wall.geometry.mesh_file),
                               read_ply(written));
    // The nominal world of the same scene names the file itself.
    EXPECT_TRUE(sdf_world(nominal, nominal.elements, "w", options).meshes.empty());
}

}  // namespace
}  // namespace deltaseek
