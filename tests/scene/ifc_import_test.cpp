#include "deltaseek/ifc_import.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "deltaseek/manifest.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

std::string fixture(const std::string& name) {
    return test::source_dir() + "/scenes/fixtures/ifc/" + name;
}

std::string ers_ifc() { return test::shared_reference_dir() + "/ERS_B_STRUCT.ifc"; }

const SceneRoom& hall_b() {
    static const SceneRoom room = [] {
        SceneRoom r;
        r.id = "hall_b";
        r.bounds = {2.7, -6.55, 10.1, 6.5};
        r.z_range = {-0.2, 2.55};
        return r;
    }();
    return room;
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Differences of two boxes up to their symmetries: a yaw of pi, or pi/2 with x
// and y sizes swapped (the reference boxes are yaw-only).
struct BoxError {
    double centre = 0.0, size = 0.0, yaw = 0.0;
};
BoxError box_error(const Element& a, const Element& b) {
    BoxError best{(a.pose.xyz - b.pose.xyz).norm(), 1e9, 1e9};
    for (int quarter = 0; quarter < 4; ++quarter) {
        Eigen::Vector3d size = a.geometry.size;
        if (quarter % 2) std::swap(size.x(), size.y());
        const double yaw = std::abs(
            wrap(a.pose.rpy.z() + quarter * std::numbers::pi / 2 - b.pose.rpy.z()));
        const double ds = (size - b.geometry.size).cwiseAbs().maxCoeff();
        if (ds + yaw < best.size + best.yaw) {
            best.size = ds;
            best.yaw = yaw;
        }
    }
    return best;
}

const Element& only(const Scene& scene) {
    EXPECT_EQ(scene.elements.size(), 1u);
    return scene.elements.at(0);
}

// Worked by hand: a 4 x 0.2 x 2.5 m wall at (1, 2, 0): centre (3, 2.1, 1.25).
// The message import_ifc throws for wall_opening.ifc with `from` replaced by `to`.
std::string import_error(const std::string& name, const std::string& from,
                         const std::string& to) {
    std::ifstream in(fixture("wall_opening.ifc"));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    EXPECT_NE(s.find(from), std::string::npos) << from;
    if (s.find(from) != std::string::npos) s.replace(s.find(from), from.size(), to);
    const std::string path = test::write_temp_file("ifc_import/" + name + ".ifc", s);
    try {
        import_ifc(path);
    } catch (const InputError& e) {
        const std::string what = e.what();
        return what.substr(std::min(what.size(), path.size() + 1));
    }
    return "no error";
}

// Coordinates assimp returns are bounded before they are stored: beyond 1e6 m (or
// past float range, where assimp gives inf) is an error on the product's line.
TEST(IfcImport, AbsurdCoordinatesAreInputErrors) {
    const std::string placement = "#100=IFCCARTESIANPOINT((1.0,2.0,0.0));";
    EXPECT_EQ(
        import_error("far", placement, "#100=IFCCARTESIANPOINT((1.E7,2.0,0.0));"),
        "43: IFCWALLSTANDARDCASE has a vertex at (1e+07, 2.2, 2.5) m, not a number or "
        "beyond 1e6 m from the origin (single-precision ray tracing: move the model "
        "near the origin)");
    EXPECT_EQ(
        import_error("huge", placement, "#100=IFCCARTESIANPOINT((1.E200,2.0,0.0));"),
        "43: IFCWALLSTANDARDCASE: its placement is not a finite rotation and "
        "translation");
    EXPECT_EQ(import_error("near", placement, "#100=IFCCARTESIANPOINT((9.E5,2.0,0.0));"),
              "no error");
}

TEST(IfcImport, WallWithOpeningIsItsBox) {
    const IfcImportResult r = import_ifc(fixture("wall_opening.ifc"));
    const Element& wall = only(r.scene);
    EXPECT_EQ(wall.id, "2O2Fr$t4X7Zf8NOew3FLOH");
    EXPECT_EQ(wall.ifc_class, "IfcWallStandardCase");
    EXPECT_EQ(wall.name, "Wall with door opening");  // spaces kept (assimp drops them)
    EXPECT_LT((wall.pose.xyz - Eigen::Vector3d(3.0, 2.1, 1.25)).norm(), 1e-6);
    EXPECT_LT((wall.geometry.size - Eigen::Vector3d(4.0, 0.2, 2.5)).norm(), 1e-6);
    EXPECT_NEAR(wall.pose.rpy.norm(), 0.0, 1e-9);
    EXPECT_EQ(r.scene.source.ifc_schema, "IFC2X3");
    EXPECT_EQ(r.scene.source.units, "metre");
    EXPECT_EQ(r.scene.source.geometry_approximation, "oriented_bounding_box");
    EXPECT_TRUE(r.meshes.empty());
    EXPECT_TRUE(r.warnings.empty());
}

// The opening is cut: the surface is the box's 22.6 m2 minus the two 1 x 2.1 m
// faces and the 1 x 0.2 m floor strip, plus the reveals 2 x 2.1 x 0.2 and the
// 1 x 0.2 m head: 19.24 m2. assimp 5.2 also cuts the opening's footprint out of
// the wall's top face (1 x 0.2 m above the door; docs/ifc-import.md), so 19.04.
TEST(IfcImport, MeshModeCutsTheOpening) {
    IfcImportOptions options;
    options.geometry = IfcGeometry::kMesh;
    const IfcImportResult r = import_ifc(fixture("wall_opening.ifc"), options);
    ASSERT_EQ(r.meshes.size(), 1u);
    EXPECT_NEAR(r.meshes[0].area(), 19.04, 1e-4);
    const Element& wall = only(r.scene);
    EXPECT_EQ(wall.geometry.type, GeometryType::kMesh);
    EXPECT_EQ(wall.geometry.mesh_file, "meshes/2O2Fr-24t4X7Zf8NOew3FLOH.ply");
    EXPECT_LT((wall.geometry.size - Eigen::Vector3d(4.0, 0.2, 2.5)).norm(), 1e-6);
    EXPECT_EQ(r.scene.source.geometry_approximation, "triangle_mesh");
}

// Cut through the doorway at z = 1: what is left below is two jambs, 1.5 m and
// 1.5 m long, 0.2 m thick, 1 m high: 0.6 m3, and closed (the divergence-theorem
// volume is only right for a closed surface).
TEST(IfcImport, MeshClipThroughTheDoorwayIsClosed) {
    IfcImportOptions options;
    options.geometry = IfcGeometry::kMesh;
    SceneRoom room;
    room.id = "low";
    room.bounds = {-10, -10, 10, 10};
    room.z_range = {-1, 1};
    options.room = room;
    const IfcImportResult r = import_ifc(fixture("wall_opening.ifc"), options);
    ASSERT_EQ(r.meshes.size(), 1u);
    double volume = 0.0;
    const TriangleMesh& m = r.meshes[0];
    for (const Eigen::Vector3i& t : m.triangles) {
        volume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
    }
    EXPECT_NEAR(std::abs(volume), 0.6, 1e-5);
    // Area by hand: jamb faces 2 x (2 x 1.5 x 1) + outer ends 2 x 0.2 x 1 + reveals
    // 2 x 0.2 x 1 + bottoms and caps 2 x 2 x 1.5 x 0.2.
    EXPECT_NEAR(m.area(), 6.0 + 0.4 + 0.4 + 1.2, 1e-4);
}

// A 5 x 0.3 x 3 m wall at (3, -1, 0) turned 30 deg: centre
// (3 + 2.5 cos30 - 0.15 sin30, -1 + 2.5 sin30 + 0.15 cos30, 1.5).
TEST(IfcImport, RotatedPlacementGivesYaw) {
    const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
    const Eigen::Vector3d centre(3 + 2.5 * c - 0.15 * s, -1 + 2.5 * s + 0.15 * c, 1.5);
    const Element wall = only(import_ifc(fixture("rotated_placement.ifc")).scene);
    EXPECT_LT((wall.pose.xyz - centre).norm(), 1e-6);
    EXPECT_LT((wall.geometry.size - Eigen::Vector3d(5.0, 0.3, 3.0)).norm(), 1e-6);
    EXPECT_NEAR(wall.pose.rpy.z(), std::numbers::pi / 6, 1e-7);

    IfcImportOptions aabb;
    aabb.geometry = IfcGeometry::kAabb;
    const Element box = only(import_ifc(fixture("rotated_placement.ifc"), aabb).scene);
    EXPECT_LT((box.geometry.size - Eigen::Vector3d(5 * c + 0.3 * s, 5 * s + 0.3 * c, 3.0))
                  .norm(),
              1e-6);
    EXPECT_LT((box.pose.xyz - centre).norm(), 1e-6);
    EXPECT_EQ(box.pose.rpy, Eigen::Vector3d::Zero());
}

// The door's body is a mapped item moved 0.1 m along the door's x; the door is at
// (5, 1, 0) with x along world +y: centre (5 - 0.025, 1 + 0.55, 1).
TEST(IfcImport, MappedItemBelongsToItsProduct) {
    const Element door = only(import_ifc(fixture("mapped_item.ifc")).scene);
    EXPECT_EQ(door.id, "0pLnFZGMb1hQQxRgOeVz5U");
    EXPECT_EQ(door.ifc_class, "IfcDoor");
    EXPECT_EQ(door.name, "Door:Single 900 x 2000");
    EXPECT_LT((door.pose.xyz - Eigen::Vector3d(4.975, 1.55, 1.0)).norm(), 1e-6);
    EXPECT_LT((door.geometry.size - Eigen::Vector3d(0.9, 0.05, 2.0)).norm(), 1e-6);
    EXPECT_NEAR(door.pose.rpy.z(), std::numbers::pi / 2, 1e-7);
}

// FOOT (0.3048 m), which assimp leaves unconverted: a 20 x 10 x 0.5 ft slab at
// (2, 3, -0.5) ft, centre (12, 8, -0.25) ft.
TEST(IfcImport, FeetBecomeMetres) {
    const IfcImportResult r = import_ifc(fixture("feet.ifc"));
    ASSERT_EQ(r.scene.elements.size(), 2u);
    const Element* slab = r.scene.find("1s7WttW8LF3wo3GFHzG7VQ");
    ASSERT_NE(slab, nullptr);
    EXPECT_LT((slab->pose.xyz - 0.3048 * Eigen::Vector3d(12, 8, -0.25)).norm(), 1e-6);
    EXPECT_LT((slab->geometry.size - 0.3048 * Eigen::Vector3d(20, 10, 0.5)).norm(), 1e-6);
    EXPECT_EQ(slab->name, "Floor:Concrete Slab - 6\":1");  // \X\22 decoded
    const Element* wall = r.scene.find("0KvanlNQrCphrCb4tAx$pN");
    ASSERT_NE(wall, nullptr);
    EXPECT_NEAR(wall->geometry.size.y(), 0.2032, 1e-6);  // 8 inches
    EXPECT_NE(r.scene.source.notes.find("FOOT = 0.3048 m"), std::string::npos);
}

// MILLI METRE, which assimp does apply itself: nothing more to scale.
TEST(IfcImport, MillimetresBecomeMetres) {
    const IfcImportResult r = import_ifc(fixture("millimetres.ifc"));
    const Element& wall = only(r.scene);
    EXPECT_LT((wall.pose.xyz - Eigen::Vector3d(3.0, 2.1, 1.25)).norm(), 1e-6);
    EXPECT_LT((wall.geometry.size - Eigen::Vector3d(4.0, 0.2, 2.5)).norm(), 1e-6);
    EXPECT_NE(r.scene.source.notes.find("MILLIMETRE = 0.001 m"), std::string::npos);
}

TEST(IfcImport, RoomClipCutsInTheElementFrame) {
    IfcImportOptions options;
    SceneRoom room;
    room.id = "left_half";
    room.bounds = {0.0, 0.0, 4.0, 5.0};
    room.z_range = {0.0, 2.0};
    options.room = room;
    const IfcImportResult r = import_ifc(fixture("wall_opening.ifc"), options);
    const Element& wall = only(r.scene);
    EXPECT_LT((wall.pose.xyz - Eigen::Vector3d(2.5, 2.1, 1.0)).norm(), 1e-6);
    EXPECT_LT((wall.geometry.size - Eigen::Vector3d(3.0, 0.2, 2.0)).norm(), 1e-6);
    ASSERT_TRUE(r.scene.source.room);
    EXPECT_EQ(r.scene.source.room->parent_elements, 1);
    EXPECT_EQ(r.scene.world_name, "deltaseek_ifc_nominal_left_half");

    options.geometry = IfcGeometry::kMesh;
    const IfcImportResult m = import_ifc(fixture("wall_opening.ifc"), options);
    ASSERT_EQ(m.meshes.size(), 1u);
    for (const Eigen::Vector3d& v : m.meshes[0].vertices) {
        EXPECT_LE(v.x(), 4.0 + 1e-9);
        EXPECT_LE(v.z(), 2.0 + 1e-9);
    }
    EXPECT_LT((only(m.scene).geometry.size - Eigen::Vector3d(3.0, 0.2, 2.0)).norm(),
              1e-6);
}

// Importing the wall fixture with options.overlay fails at line 2 of the overlay.
void expect_overlay_error(const IfcImportOptions& options, const std::string& words) {
    try {
        import_ifc(fixture("wall_opening.ifc"), options);
        ADD_FAILURE() << options.overlay << ": expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), options.overlay);
        EXPECT_EQ(e.line(), 2);
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

TEST(IfcImport, OverlayAddsElements) {
    IfcImportOptions options;
    options.overlay = test::source_dir() + "/scenes/overlays/hall_b_fitout.yaml";
    const IfcImportResult r = import_ifc(fixture("wall_opening.ifc"), options);
    ASSERT_EQ(r.scene.elements.size(), 3u);
    EXPECT_EQ(r.scene.elements[1].id, "fitout-rack-a");
    EXPECT_EQ(r.scene.elements[2].id, "fitout-cabinet-b");

    options.overlay = test::write_temp_file(
        "ifc/dup_overlay.yaml",
        "elements:\n- id: 2O2Fr$t4X7Zf8NOew3FLOH\n  pose: {xyz: [0, 0, 0]}\n"
        "  geometry: {type: box, size: [1, 1, 1]}\n");
    expect_overlay_error(options, "has the id of");

    // The manifest is written elsewhere, so an overlay mesh's file would not follow.
    options.overlay = test::write_temp_file(
        "ifc/mesh_overlay.yaml",
        "elements:\n- id: tank\n  pose: {xyz: [0, 0, 0]}\n"
        "  geometry: {type: mesh, file: tank.ply, size: [1, 1, 1]}\n");
    expect_overlay_error(options, "is a mesh");
}

void expect_input_error(const std::string& path, const std::string& words,
                        const IfcImportOptions& options = {}) {
    try {
        import_ifc(path, options);
        ADD_FAILURE() << path << ": expected InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
}

TEST(IfcImport, BadInputSaysWhat) {
    expect_input_error(fixture("not_ifc.ifc"), "not an IFC file");
    expect_input_error(fixture("ifc4.ifc"), "reads IFC2X3 only");
    expect_input_error(fixture("ifc4.ifc"), "the file is IFC4");
    expect_input_error(fixture("truncated.ifc"), "truncated");
    expect_input_error(fixture("no_such_file.ifc"), "cannot open");
    IfcImportOptions empty_room;
    SceneRoom room;
    room.id = "nowhere";
    room.bounds = {50, 50, 60, 60};
    room.z_range = {0, 3};
    empty_room.room = room;
    expect_input_error(fixture("wall_opening.ifc"), "holds none of the 1 elements",
                       empty_room);
}

TEST(IfcImport, DegenerateProductIsSkippedAndCounted) {
    const IfcImportResult r = import_ifc(fixture("degenerate_product.ifc"));
    EXPECT_EQ(only(r.scene).id, "2O2Fr$t4X7Zf8NOew3FLOH");
    EXPECT_EQ(r.scene.source.skipped_degenerate_products, 1);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("1Bad$Wall_Degenerate01"), std::string::npos)
        << r.warnings[0];
}

TEST(IfcImport, MeshFileStemsAreDistinct) {
    EXPECT_EQ(mesh_file_stem("3gljDZ0OT2dP6dBNqcIW$p"), "3gljDZ0OT2dP6dBNqcIW-24p");
    EXPECT_EQ(mesh_file_stem("a_b"), "a_b");
    EXPECT_NE(mesh_file_stem("a-b"), mesh_file_stem("a$b"));
    EXPECT_NE(mesh_file_stem("a-2db"), mesh_file_stem("a-b"));
}

// ---- The reference building (skipped when ../shared is not beside the checkout).

#define REQUIRE_ERS()                              \
    if (!std::filesystem::exists(ers_ifc()))       \
    GTEST_SKIP() << "reference IFC " << ers_ifc()  \
                 << " not found: clone ../shared " \
                    "beside the checkout to run this"

TEST(IfcImportErs, ObbMatchesErsNominal) {
    REQUIRE_ERS();
    const Scene ours = import_ifc(ers_ifc()).scene;
    const Scene theirs =
        load_manifest(test::shared_reference_dir() + "/generated/ers/ers_nominal.yaml");
    ASSERT_EQ(theirs.elements.size(), 131u);
    BoxError worst;
    int matched = 0;
    for (const Element& t : theirs.elements) {
        const Element* o = ours.find(t.id);
        ASSERT_NE(o, nullptr) << t.id << " " << t.name;
        EXPECT_EQ(o->ifc_class, t.ifc_class) << t.id;
        EXPECT_EQ(o->name, t.name) << t.id;
        EXPECT_EQ(o->rgba, t.rgba) << t.id;
        const BoxError e = box_error(*o, t);
        EXPECT_LT(e.centre, 0.01) << t.id;
        EXPECT_LT(e.size, 0.02) << t.id;
        EXPECT_LT(e.yaw, 0.01) << t.id;
        worst = {std::max(worst.centre, e.centre), std::max(worst.size, e.size),
                 std::max(worst.yaw, e.yaw)};
        ++matched;
    }
    EXPECT_EQ(matched, 131);
    // Ours and not theirs: the stair's and the ramp's flights (the reference keeps
    // their stringers and railings but not the flights themselves).
    std::set<std::string> extra;
    for (const Element& o : ours.elements) {
        if (!theirs.find(o.id)) extra.insert(o.ifc_class + " " + o.id);
    }
    EXPECT_EQ(extra, (std::set<std::string>{"IfcRampFlight 08jQIdmstQA0mCKPqUyFjo",
                                            "IfcStairFlight 1ccFJmoz1FOhtUmg41tuON"}));
    EXPECT_EQ(ours.source.skipped_degenerate_products, 0);
    RecordProperty("max_centre_error_m", std::to_string(worst.centre));
    RecordProperty("max_size_error_m", std::to_string(worst.size));
    RecordProperty("max_yaw_error_rad", std::to_string(worst.yaw));
}

TEST(IfcImportErs, RoomClipMatchesRoomNominal) {
    REQUIRE_ERS();
    IfcImportOptions options;
    options.room = hall_b();
    options.exclude_classes = {"IfcStairFlight", "IfcRampFlight"};
    const Scene ours = import_ifc(ers_ifc(), options).scene;
    const Scene theirs =
        load_manifest(test::shared_reference_dir() + "/generated/room/room_nominal.yaml");
    ASSERT_EQ(theirs.elements.size(), 12u);
    ASSERT_EQ(ours.elements.size(), 12u);
    for (std::size_t i = 0; i < theirs.elements.size(); ++i) {
        const Element& o = ours.elements[i];
        const Element& t = theirs.elements[i];
        ASSERT_EQ(o.id, t.id);
        const BoxError e = box_error(o, t);
        EXPECT_LT(e.centre, 0.01) << t.id;
        EXPECT_LT(e.size, 0.01) << t.id;
        EXPECT_LT(e.yaw, 0.01) << t.id;
    }
    ASSERT_TRUE(ours.source.room);
    EXPECT_EQ(ours.source.room->parent_elements, 131);
    EXPECT_EQ(ours.world_name, "deltaseek_ifc_nominal_hall_b");
}

// Room clip + the fit-out overlay = the 14 elements of hall_b_ablation_nominal.yaml.
TEST(IfcImportErs, HallBWithOverlayIsTheAblationScene) {
    REQUIRE_ERS();
    IfcImportOptions options;
    options.room = hall_b();
    options.exclude_classes = {"IfcStairFlight", "IfcRampFlight"};
    options.overlay = test::source_dir() + "/scenes/overlays/hall_b_fitout.yaml";
    const Scene ours = import_ifc(ers_ifc(), options).scene;
    const Scene theirs = load_manifest(test::shared_reference_dir() +
                                       "/ros2_ws/src/deltaseek_gazebo/config/benchmarks/"
                                       "hall_b_ablation_nominal.yaml");
    ASSERT_EQ(ours.elements.size(), 14u);
    ASSERT_EQ(theirs.elements.size(), 14u);
    for (std::size_t i = 0; i < 14; ++i) {
        const Element& o = ours.elements[i];
        const Element& t = theirs.elements[i];
        EXPECT_EQ(o.id, t.id);
        EXPECT_EQ(o.name, t.name);
        EXPECT_LT((o.pose.xyz - t.pose.xyz).cwiseAbs().maxCoeff(), 1e-5) << t.id;
        EXPECT_LT((o.pose.rpy - t.pose.rpy).cwiseAbs().maxCoeff(), 1e-6) << t.id;
        EXPECT_LT((o.geometry.size - t.geometry.size).cwiseAbs().maxCoeff(), 1e-5)
            << t.id;
        EXPECT_EQ(o.rgba, t.rgba) << t.id;
    }
}

// The 39 m south wall (8 in thick) turned 0.90 deg: its world box is
// 39.2 * sin(0.0157) + 0.2032 = 0.82 m thick.
TEST(IfcImportErs, AabbInflatesRotatedWalls) {
    REQUIRE_ERS();
    IfcImportOptions options;
    options.geometry = IfcGeometry::kAabb;
    const Scene aabb = import_ifc(ers_ifc(), options).scene;
    const Element* wall = aabb.find("1abtvTofT8EB1v01F0Dkt3");
    ASSERT_NE(wall, nullptr);
    EXPECT_NEAR(wall->geometry.size.y(), 0.82, 0.005);
    EXPECT_EQ(aabb.source.geometry_approximation, "axis_aligned_bounding_box");
}

TEST(IfcImportErs, HallBMeshesStayInTheRoom) {
    REQUIRE_ERS();
    IfcImportOptions options;
    options.room = hall_b();
    options.geometry = IfcGeometry::kMesh;
    const IfcImportResult r = import_ifc(ers_ifc(), options);
    ASSERT_EQ(r.meshes.size(), r.scene.elements.size());
    EXPECT_EQ(r.scene.elements.size(), 11u);  // the ceiling strip 2twF3... is a sliver
    for (std::size_t i = 0; i < r.meshes.size(); ++i) {
        ASSERT_FALSE(r.meshes[i].empty()) << r.scene.elements[i].id;
        for (const Eigen::Vector3d& v : r.meshes[i].vertices) {
            EXPECT_GE(v.x(), 2.7 - 1e-6);
            EXPECT_LE(v.x(), 10.1 + 1e-6);
            EXPECT_GE(v.y(), -6.55 - 1e-6);
            EXPECT_LE(v.y(), 6.5 + 1e-6);
            EXPECT_LE(v.z(), 2.55 + 1e-6);
        }
    }
}

}  // namespace
}  // namespace deltaseek
