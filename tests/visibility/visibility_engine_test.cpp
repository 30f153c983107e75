#include "deltaseek/visibility.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/capability.h"
#include "deltaseek/error.h"
#include "deltaseek/scenario.h"
#include "test_elements.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

using test::box_element;

// A box's 8 corners (bit 0/1/2 = +x/+y/+z half) and 12 triangles, counter-clockwise
// seen from outside.
TriangleMesh box_mesh(const OrientedBox& box) {
    TriangleMesh mesh;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d local((corner & 1) ? 1.0 : -1.0, (corner & 2) ? 1.0 : -1.0,
                                    (corner & 4) ? 1.0 : -1.0);
        mesh.vertices.push_back(box.center +
                                box.rotation * local.cwiseProduct(box.half_extents));
    }
    mesh.triangles = {{0, 6, 2}, {0, 4, 6}, {1, 7, 5}, {1, 3, 7}, {0, 5, 4}, {0, 1, 5},
                      {2, 7, 3}, {2, 6, 7}, {0, 3, 1}, {0, 2, 3}, {4, 7, 6}, {4, 5, 7}};
    return mesh;
}

void append(TriangleMesh* to, const TriangleMesh& from) {
    const int base = static_cast<int>(to->vertices.size());
    to->vertices.insert(to->vertices.end(), from.vertices.begin(), from.vertices.end());
    for (const Eigen::Vector3i& t : from.triangles) {
        to->triangles.push_back(t + Eigen::Vector3i::Constant(base));
    }
}

// The same element as a mesh: its box's triangles (or `mesh`), written to a PLY file.
Element mesh_element(const Element& box, const std::string& file,
                     const TriangleMesh* mesh = nullptr) {
    Element e = box;
    e.geometry.type = GeometryType::kMesh;
    e.geometry.mesh_file =
        test::write_temp_file("visibility_engine/" + file,
                              ply_bytes(mesh ? *mesh : box_mesh(oriented_box(box))));
    return e;
}

Eigen::Isometry3d camera_at(const Eigen::Vector3d& xyz, double yaw) {
    return isometry_from_pose(Pose{xyz, {0.0, 0.0, yaw}});
}

CountMatrix counts(const Scene& scene, int target,
                   const std::vector<Eigen::Isometry3d>& cameras,
                   VisibilityBackend backend = VisibilityBackend::kEmbree) {
    VisibilityOptions options;
    options.backend = backend;
    const VisibilityEngine engine(scene, options);
    const std::vector<SurfaceSamples> targets = {engine.element_samples(target)};
    return engine.visible_samples(targets, cameras, CameraModel{});
}

// By hand: the target's -x face (9 samples at x = 1.7) faces a camera at the origin
// looking +x; a 2 x 2 m plate at x = 1 hides all nine, as a box or as its 12 triangles.
// On seeded random cameras the counts agree exactly, both backends.
TEST(VisibilityEngine, MeshOccluderEqualsTheBoxItWasMadeFrom) {
    const Element target = box_element("target", {2.0, 0.0, 0.0}, {0.6, 0.6, 0.6});
    const Element plate = box_element("plate", {1.0, 0.0, 0.0}, {0.1, 2.0, 2.0});
    const Element post = box_element("post", {1.2, 0.9, 0.1}, {0.3, 0.25, 1.4}, 0.3);
    Scene open, boxes, meshes;
    open.elements = {target};
    boxes.elements = {target, plate, post};
    meshes.elements = {target, mesh_element(plate, "plate.ply"),
                       mesh_element(post, "post.ply")};
    const std::vector<Eigen::Isometry3d> hand = {camera_at({0, 0, 0}, 0.0)};
    EXPECT_EQ(counts(open, 0, hand)(0, 0), 9);
    EXPECT_EQ(counts(boxes, 0, hand)(0, 0), 0);
    EXPECT_EQ(counts(meshes, 0, hand)(0, 0), 0);

    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> angle(-1.4, 1.4), radius(1.0, 4.0),
        z(-1.0, 1.0), jitter(-0.3, 0.3);
    std::vector<Eigen::Isometry3d> cameras;
    for (int i = 0; i < 300; ++i) {
        const double a = angle(rng);
        const Eigen::Vector3d c(2.0 - radius(rng) * std::cos(a), 2.5 * std::sin(a),
                                z(rng));
        const Eigen::Vector3d d = Eigen::Vector3d(2.0, 0.0, 0.0) - c;
        cameras.push_back(camera_at(c, std::atan2(d.y(), d.x()) + jitter(rng)));
    }
    for (const VisibilityBackend backend :
         {VisibilityBackend::kEmbree, VisibilityBackend::kScalar}) {
        const CountMatrix free = counts(open, 0, cameras, backend);
        const CountMatrix as_boxes = counts(boxes, 0, cameras, backend);
        const CountMatrix as_meshes = counts(meshes, 0, cameras, backend);
        EXPECT_EQ(as_meshes, as_boxes);
        int partly = 0, hidden = 0;  // the cameras test something
        for (int p = 0; p < as_boxes.cols(); ++p) {
            partly += as_boxes(0, p) > 0 && as_boxes(0, p) < free(0, p);
            hidden += free(0, p) > 0 && as_boxes(0, p) == 0;
        }
        EXPECT_GT(partly, 10);
        EXPECT_GT(hidden, 10);
    }
}

// A 4 x 0.2 x 2.5 m wall with a 1 x 2.1 m door opening, as the IFC importer's meshes
// keep it: a camera 3 m in front sees the 9 front samples of a box 1 m behind it through
// the opening; the wall's box hides them. Beside the opening both hide it.
TEST(VisibilityEngine, DoorOpeningInAWallMeshIsSeeThrough) {
    const Element wall = box_element("wall", {0.0, 0.0, 1.25}, {4.0, 0.2, 2.5});
    TriangleMesh opening;
    append(&opening,
           box_mesh(oriented_box(box_element("l", {-1.25, 0, 1.25}, {1.5, 0.2, 2.5}))));
    append(&opening,
           box_mesh(oriented_box(box_element("r", {1.25, 0, 1.25}, {1.5, 0.2, 2.5}))));
    append(&opening,
           box_mesh(oriented_box(box_element("top", {0, 0, 2.3}, {1.0, 0.2, 0.4}))));
    const Element behind = box_element("behind", {0.0, 1.0, 1.0}, {0.4, 0.4, 0.4});
    const Element aside = box_element("aside", {1.3, 1.0, 1.0}, {0.4, 0.4, 0.4});
    Scene box_scene, mesh_scene;
    box_scene.elements = {behind, aside, wall};
    mesh_scene.elements = {behind, aside, mesh_element(wall, "wall_door.ply", &opening)};
    const std::vector<Eigen::Isometry3d> camera = {camera_at({0.0, -3.0, 1.0}, M_PI / 2)};
    EXPECT_EQ(counts(mesh_scene, 0, camera)(0, 0), 9);
    EXPECT_EQ(counts(box_scene, 0, camera)(0, 0), 0);
    EXPECT_EQ(counts(mesh_scene, 1, camera)(0, 0), 0);
    EXPECT_EQ(counts(box_scene, 1, camera)(0, 0), 0);
}

// Boxes come first in the kernel: in [mesh A, box B, mesh C, box D] the ids are B 0,
// D 1, A 2, C 3. Box D sits behind mesh C; were D to exclude geometry 3 (its element
// index), C would stop hiding it.
TEST(VisibilityEngine, MixedSceneMapsElementsToGeometryIds) {
    const Element d = box_element("D", {2.0, 0.0, 0.0}, {0.6, 0.6, 0.6});
    const Element c = box_element("C", {1.0, 0.0, 0.0}, {0.1, 2.0, 2.0});
    const Element a = box_element("A", {0.0, 3.0, 0.0}, {0.5, 0.5, 0.5});
    const Element b = box_element("B", {0.0, -3.0, 0.0}, {0.5, 0.5, 0.5});
    Scene scene;
    scene.elements = {mesh_element(a, "a.ply"), b, mesh_element(c, "c.ply"), d};
    const VisibilityEngine engine(scene);
    EXPECT_EQ(engine.element_count(), 4);
    EXPECT_EQ(engine.mesh_count(), 2);
    EXPECT_EQ(engine.geometry_id(0), 2);
    EXPECT_EQ(engine.geometry_id(1), 0);
    EXPECT_EQ(engine.geometry_id(2), 3);
    EXPECT_EQ(engine.geometry_id(3), 1);
    EXPECT_EQ(engine.element_samples(1).excluded_geometry, 0);
    EXPECT_EQ(engine.element_samples(3).excluded_geometry, 1);
    EXPECT_EQ(engine.element_samples(0).excluded_geometry, -1);
    EXPECT_EQ(engine.element_samples(2).excluded_geometry, -1);
    EXPECT_EQ(engine.element_samples(3).size(), 54);
    // round(area 8.8 m2 x 16) mesh samples for C.
    EXPECT_EQ(engine.element_samples(2).size(), 141);

    const std::vector<Eigen::Isometry3d> camera = {camera_at({0, 0, 0}, 0.0)};
    const std::vector<SurfaceSamples> targets = {engine.element_samples(3)};
    EXPECT_EQ(engine.visible_samples(targets, camera, CameraModel{})(0, 0), 0);
    SurfaceSamples wrong = targets[0];
    wrong.excluded_geometry = 3;
    EXPECT_EQ(engine.visible_samples({&wrong, 1}, camera, CameraModel{})(0, 0), 9);
    EXPECT_THROW(engine.geometry_id(4), ArgumentError);
}

Scene one_mesh_scene(const Element& element, const std::string& file) {
    Scene scene;
    scene.elements = {box_element("other", {5.0, 5.0, 0.5}, {1.0, 1.0, 1.0}),
                      mesh_element(element, file)};
    return scene;
}

Scenario one_change(ChangeType type, const std::string& target) {
    Change change;
    change.id = "change";
    change.type = type;
    change.target = target;
    Scenario scenario;
    scenario.changes = {change};
    return scenario;
}

// Displaced: every sample moves by the translation (same count, same order); the
// vacated nominal mesh is the change's second target, excluded -1 like the first.
TEST(VisibilityEngine, DisplacingAMeshElementMovesItsSamples) {
    const Element window = box_element("window", {1.0, 2.0, 1.2}, {1.2, 0.1, 1.4}, 0.4);
    SceneBundle bundle;
    bundle.nominal = one_mesh_scene(window, "window.ply");
    bundle.scenario = one_change(ChangeType::kDisplaced, "window");
    const Eigen::Vector3d d(0.35, 0.0, -0.18);
    bundle.scenario.changes[0].translation = d;
    bundle.actual = apply_scenario(bundle.nominal, bundle.scenario);
    EXPECT_TRUE(bundle.actual.elements[1].pose.xyz.isApprox(window.pose.xyz + d));

    const VisibilityEngine nominal(bundle.nominal), actual(bundle.actual);
    const SurfaceSamples before = nominal.element_samples(1);
    const SurfaceSamples after = actual.element_samples(1);
    ASSERT_EQ(before.size(), after.size());
    ASSERT_EQ(before.size(), 62);  // round(3.88 m2 x 16)
    for (int i = 0; i < before.size(); ++i) {
        EXPECT_LT((after.points[i] - before.points[i] - d).norm(), 1e-12) << i;
        EXPECT_LT((after.normals[i] - before.normals[i]).norm(), 1e-12) << i;
    }

    const std::vector<ChangeEvidence> evidence = change_evidence(bundle, actual);
    ASSERT_EQ(evidence.size(), 1u);
    ASSERT_EQ(evidence[0].targets.size(), 2u);
    EXPECT_EQ(evidence[0].targets[0].points, after.points);
    EXPECT_EQ(evidence[0].targets[1].points, before.points);
    EXPECT_EQ(evidence[0].targets[0].excluded_geometry, -1);
    EXPECT_EQ(evidence[0].targets[1].excluded_geometry, -1);
}

// Missing: the one target is the nominal mesh, excluded -1, read through the actual
// engine (which no longer holds the element).
TEST(VisibilityEngine, MissingMeshElementEvidenceIsItsNominalMesh) {
    const Element crate = box_element("crate", {1.0, 2.0, 0.3}, {0.6, 0.5, 0.6});
    SceneBundle bundle;
    bundle.nominal = one_mesh_scene(crate, "crate.ply");
    bundle.scenario = one_change(ChangeType::kMissing, "crate");
    bundle.actual = apply_scenario(bundle.nominal, bundle.scenario);
    ASSERT_EQ(bundle.actual.elements.size(), 1u);
    const VisibilityEngine nominal(bundle.nominal), actual(bundle.actual);
    const std::vector<ChangeEvidence> evidence = change_evidence(bundle, actual);
    ASSERT_EQ(evidence[0].targets.size(), 1u);
    EXPECT_EQ(evidence[0].targets[0].points, nominal.element_samples(1).points);
    EXPECT_EQ(evidence[0].targets[0].excluded_geometry, -1);
    EXPECT_EQ(evidence[0].targets[0].size(), 31);  // round(1.92 m2 x 16)
}

// Rotated and resized: the moved mesh is the box of the changed pose and size, corner
// for corner (rotation about the centre, scaling along the element's own axes).
TEST(VisibilityEngine, RotatingAndResizingAMeshFollowTheBox) {
    const Element unit = box_element("unit", {3.0, -1.0, 1.1}, {0.8, 0.5, 2.2}, 0.3);
    for (const ChangeType type : {ChangeType::kRotated, ChangeType::kResized}) {
        const Scene nominal = one_mesh_scene(unit, "unit.ply");
        Scenario scenario = one_change(type, "unit");
        scenario.changes[0].rotation = {0.0, 0.0, 0.4};
        scenario.changes[0].scale_factors = {2.0, 1.0, 0.5};
        const Scene actual = apply_scenario(nominal, scenario);
        const Element& moved = actual.elements[1];
        const TriangleMesh expected = box_mesh(oriented_box(moved));
        const VisibilityEngine engine(actual);
        const TriangleMesh got =
            world_mesh(moved, engine.mesh_file(moved.geometry.mesh_file));
        ASSERT_EQ(got.vertices.size(), 8u);
        for (int k = 0; k < 8; ++k) {  // the PLY file holds float32
            EXPECT_LT((got.vertices[k] - expected.vertices[k]).norm(), 1e-6)
                << to_string(type) << " corner " << k;
        }
    }
}

// A box element's evidence is unchanged: 54 samples, its own id excluded when it
// stands in the scene, -1 for the vacated one.
TEST(VisibilityEngine, BoxElementEvidenceIsUnchanged) {
    Element pallet = box_element("pallet", {1.0, 2.0, 0.4}, {1.2, 0.9, 0.8});
    SceneBundle bundle;
    bundle.nominal =
        one_mesh_scene(box_element("wall", {0, 0, 1}, {4, 0.2, 2}), "wall2.ply");
    bundle.nominal.elements.push_back(pallet);
    bundle.scenario = one_change(ChangeType::kDisplaced, "pallet");
    bundle.scenario.changes[0].translation = {0.5, 0.0, 0.0};
    bundle.actual = apply_scenario(bundle.nominal, bundle.scenario);
    const VisibilityEngine actual(bundle.actual);
    const std::vector<ChangeEvidence> evidence = change_evidence(bundle, actual);
    ASSERT_EQ(evidence[0].targets.size(), 2u);
    EXPECT_EQ(evidence[0].targets[0].size(), 54);
    EXPECT_EQ(evidence[0].targets[0].excluded_geometry, 1);  // boxes "other", "pallet"
    EXPECT_EQ(evidence[0].targets[1].excluded_geometry, -1);
    EXPECT_EQ(evidence[0].targets[1].points, box_samples(oriented_box(pallet)).points);
}

TEST(VisibilityEngine, BadMeshFilesAreInputErrors) {
    Scene scene;
    Element missing = box_element("ghost", {0, 0, 0}, {1, 1, 1});
    missing.geometry.type = GeometryType::kMesh;
    missing.geometry.mesh_file = "/nonexistent/ghost.ply";
    scene.elements = {missing};
    EXPECT_THROW(VisibilityEngine{scene}, InputError);

    TriangleMesh flat;
    flat.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    flat.triangles = {{0, 1, 2}};
    scene.elements = {
        mesh_element(box_element("flat", {0, 0, 0}, {1, 1, 1}), "flat.ply", &flat)};
    try {
        const VisibilityEngine engine(scene);
        FAIL() << "no throw";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("flat.ply: element 'flat'"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW(element_target_samples(scene.elements[0], -1, nullptr),
                 std::invalid_argument);
}

}  // namespace
}  // namespace deltaseek
