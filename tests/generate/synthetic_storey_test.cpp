#include "deltaseek/synthetic_storey.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/error.h"
#include "deltaseek/footprint.h"
#include "deltaseek/manifest.h"
#include "deltaseek/manifest_writer.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

Scene storey(long long seed, StoreyOptions options = {}) {
    options.seed = seed;
    return generate_storey(options);
}

std::map<std::string, int> class_counts(const Scene& scene) {
    std::map<std::string, int> counts;
    for (const Element& e : scene.elements) ++counts[e.ifc_class];
    return counts;
}

const Element& named(const Scene& scene, const std::string& name) {
    const auto it = std::find_if(scene.elements.begin(), scene.elements.end(),
                                 [&](const Element& e) { return e.name == name; });
    if (it == scene.elements.end()) throw std::runtime_error("no element " + name);
    return *it;
}

void expect_same_elements(const Scene& a, const Scene& b) {
    ASSERT_EQ(a.elements.size(), b.elements.size());
    for (std::size_t i = 0; i < a.elements.size(); ++i) {
        const Element& x = a.elements[i];
        const Element& y = b.elements[i];
        EXPECT_EQ(x.id, y.id);
        EXPECT_EQ(x.ifc_class, y.ifc_class) << x.id;
        EXPECT_EQ(x.name, y.name) << x.id;
        EXPECT_EQ(x.pose.xyz, y.pose.xyz) << x.id;  // exactly
        EXPECT_EQ(x.pose.rpy, y.pose.rpy) << x.id;
        EXPECT_EQ(x.geometry.type, y.geometry.type) << x.id;
        EXPECT_EQ(x.geometry.size, y.geometry.size) << x.id;
        EXPECT_EQ(x.rgba, y.rgba) << x.id;
        EXPECT_EQ(x.is_static, y.is_static) << x.id;
        EXPECT_EQ(x.collision, y.collision) << x.id;
    }
}

bool same_elements(const Scene& a, const Scene& b) {
    if (a.elements.size() != b.elements.size()) return false;
    for (std::size_t i = 0; i < a.elements.size(); ++i) {
        const Element& x = a.elements[i];
        const Element& y = b.elements[i];
        if (x.id != y.id || x.name != y.name || x.pose.xyz != y.pose.xyz ||
            x.geometry.size != y.geometry.size) {
            return false;
        }
    }
    return true;
}

// ---- The stream.

TEST(StoreyRandom, SeedOneDrawsTheCheckValues) {
    StoreyRandom rng(1);
    EXPECT_EQ(rng.next(), 0.5094074428837206);
    EXPECT_EQ(rng.next(), 0.6483593939634306);
    EXPECT_EQ(rng.next(), 0.3828633905082601);
}

TEST(StoreyRandom, StateWrapsModuloTwoToThe64) {
    // Seed 0 starts at c; its first draw is (c * a + c mod 2^64) >> 11 over 2^53,
    // worked out with Python's integers.
    StoreyRandom zero(0);
    EXPECT_EQ(zero.next(), 0.10169876029679303);
    StoreyRandom rng(7);
    for (int i = 0; i < 10000; ++i) {
        const double u = rng.uniform(0.25, 0.85);
        ASSERT_GE(u, 0.25);
        ASSERT_LT(u, 0.85);
    }
}

// ---- The reference's tests (reference-pipeline.md §5), seed 1 unless noted.

TEST(SyntheticStorey, ManifestIsValidWithUniqueIds) {
    const Scene scene = storey(1);
    const std::string path =
        test::write_temp_file("storey_valid/nominal.yaml", manifest_yaml(scene));
    const Scene read = load_manifest(path);
    std::set<std::string> ids;
    for (const Element& e : read.elements) ids.insert(e.id);
    EXPECT_EQ(ids.size(), read.elements.size());
    EXPECT_GT(read.elements.size(), 50u);
}

TEST(SyntheticStorey, ReproducibleAndSeedSensitive) {
    const Scene first = storey(3);
    const Scene again = storey(3);
    expect_same_elements(first, again);
    EXPECT_EQ(manifest_yaml(first), manifest_yaml(again));  // byte for byte
    EXPECT_FALSE(same_elements(first, storey(4)));
}

TEST(SyntheticStorey, ScalesWithRoomCount) {
    StoreyOptions two;
    two.rooms_per_side = 2;
    StoreyOptions five;
    five.rooms_per_side = 5;
    EXPECT_GT(storey(1, five).elements.size(), storey(1, two).elements.size());
    EXPECT_EQ(storey(1, two).elements.size(), 58u);  // 26 n + 6
    EXPECT_EQ(storey(1, five).elements.size(), 136u);
}

TEST(SyntheticStorey, DoorwayIsARealOpening) {
    const Scene scene = storey(1);
    const double door_x = 6.0 / 2.0;  // centre of the first north room's door
    const double corridor_face = 2.6 / 2.0;
    std::vector<std::string> spanning;
    int checked = 0;
    for (const Element& e : scene.elements) {
        if (e.ifc_class != "IfcWall") continue;
        if (std::abs(e.pose.xyz.y() - corridor_face) > 0.01) continue;
        if (std::abs(e.pose.xyz.x() - door_x) > e.geometry.size.x() / 2.0) continue;
        ++checked;
        if (vertical_extent(e).bottom < kStoreyDoorHeight - 0.01)
            spanning.push_back(e.name);
    }
    EXPECT_EQ(checked, 1);  // the lintel
    EXPECT_TRUE(spanning.empty()) << "doorway blocked by " << spanning.front();
}

TEST(SyntheticStorey, ALintelSpansEachDoorway) {
    const Scene scene = storey(1);
    int lintels = 0;
    for (const Element& e : scene.elements) {
        if (!e.name.ends_with("lintel")) continue;
        ++lintels;
        EXPECT_GE(vertical_extent(e).bottom, kStoreyDoorHeight - 1e-6) << e.name;
        EXPECT_NEAR(vertical_extent(e).top, 3.0, 1e-9) << e.name;
        EXPECT_NEAR(e.geometry.size.x(), 1.3, 1e-9) << e.name;
    }
    EXPECT_EQ(lintels, 8);  // one per room
}

TEST(SyntheticStorey, RoomInteriorsHaveFreeBasePoses) {
    const Scene scene = storey(1);
    CandidateOptions options;
    options.spacing = 1.0;
    options.yaws = 1;
    const CandidateSet candidates = generate_candidates(scene, options);
    ASSERT_FALSE(candidates.positions.empty());
    const int inside_rooms = static_cast<int>(std::count_if(
        candidates.positions.begin(), candidates.positions.end(),
        [](const Eigen::Vector2d& p) { return std::abs(p.y()) > 1.3 + 0.5; }));
    EXPECT_GT(inside_rooms, 0);
}

TEST(SyntheticStorey, SlabAndOverheadServicesAreDrivenOnAndUnder) {
    const Scene scene = storey(1);
    int slabs = 0;
    int overhead = 0;
    for (const Element& e : scene.elements) {
        if (e.ifc_class == "IfcSlab") {
            ++slabs;
            EXPECT_FALSE(blocks_driving(e)) << e.name;
        }
        if (e.ifc_class == "IfcFlowSegment" && vertical_extent(e).bottom >= 1.0) {
            ++overhead;
            EXPECT_FALSE(blocks_driving(e)) << e.name;
        }
    }
    EXPECT_EQ(slabs, 1);
    EXPECT_EQ(overhead, 10);  // every flow segment is overhead
}

TEST(SyntheticStorey, WallsBlockDriving) {
    const Scene scene = storey(1);
    int walls = 0;
    for (const Element& e : scene.elements) {
        if (e.ifc_class != "IfcWall") continue;
        ++walls;
        if (!e.name.ends_with("panel")) continue;
        EXPECT_TRUE(blocks_driving(e)) << e.name;
        EXPECT_TRUE(is_in_inflated_footprint(e, e.pose.xyz.head<2>(), 0.6056616))
            << e.name;
    }
    EXPECT_EQ(walls, 41);
    // And no candidate pose stands on a wall panel's centre.
    const CandidateSet candidates = generate_candidates(scene, CandidateOptions{});
    const Element& panel = named(scene, "north room 0 west wall panel");
    for (const Eigen::Vector2d& p : candidates.positions) {
        EXPECT_FALSE(is_in_inflated_footprint(panel, p, 0.0)) << p.transpose();
    }
}

// ---- Counts, names, values.

TEST(SyntheticStorey, DefaultCountsPerClass) {
    const Scene scene = storey(1);
    EXPECT_EQ(scene.elements.size(), 110u);
    EXPECT_EQ(class_counts(scene), (std::map<std::string, int>{
                                       {"IfcBuildingElementProxy", 24},
                                       {"IfcColumn", 10},
                                       {"IfcFlowSegment", 10},
                                       {"IfcFurnishingElement", 24},
                                       {"IfcSlab", 1},
                                       {"IfcWall", 41},
                                   }));
}

TEST(SyntheticStorey, EmissionOrderIdsAndNames) {
    const Scene scene = storey(1);
    const std::vector<std::pair<std::string, std::string>> first = {
        {"SYN-IfcSlab-0000", "Storey slab"},
        {"SYN-IfcWall-0000", "north room 0 corridor wall jamb west"},
        {"SYN-IfcWall-0001", "north room 0 corridor wall jamb east"},
        {"SYN-IfcWall-0002", "north room 0 corridor wall lintel"},
        {"SYN-IfcWall-0003", "north room 0 outer wall panel"},
        {"SYN-IfcWall-0004", "north room 0 west wall panel"},
        {"SYN-IfcFurnishingElement-0000", "north room 0 equipment 0"},
        {"SYN-IfcBuildingElementProxy-0000", "north room 0 low fitting 0"},
        {"SYN-IfcFurnishingElement-0001", "north room 0 equipment 1"},
        {"SYN-IfcFurnishingElement-0002", "north room 0 equipment 2"},
        {"SYN-IfcBuildingElementProxy-0001", "north room 0 low fitting 2"},
        {"SYN-IfcFlowSegment-0000", "north room 0 branch duct"},
        {"SYN-IfcBuildingElementProxy-0002", "north room 0 wall panel"},
        {"SYN-IfcWall-0005", "north room 1 corridor wall jamb west"},
    };
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(scene.elements[i].id, first[i].first) << i;
        EXPECT_EQ(scene.elements[i].name, first[i].second) << i;
    }
    // The south side follows the north; then the end wall, the services, the columns.
    EXPECT_EQ(scene.elements[49].name, "south room 0 corridor wall jamb west");
    EXPECT_EQ(scene.elements[97].name, "east end wall panel");
    EXPECT_EQ(scene.elements[97].id, "SYN-IfcWall-0040");
    EXPECT_EQ(scene.elements[98].name, "Corridor pipe run");
    EXPECT_EQ(scene.elements[99].name, "Corridor duct");
    // y = -1.3 - 0.35 is just above -1.65 in binary, so "%.1f" gives -1.6 (as Python).
    EXPECT_EQ(scene.elements[100].name, "Column 0 at -1.6");
    EXPECT_EQ(scene.elements[101].name, "Column 0 at 1.6");
    EXPECT_EQ(scene.elements[109].name, "Column 4 at 1.6");
    EXPECT_EQ(scene.elements[109].id, "SYN-IfcColumn-0009");
}

TEST(SyntheticStorey, ValuesByHand) {
    const Scene scene = storey(1);
    const Element& slab = scene.elements[0];
    EXPECT_EQ(slab.pose.xyz, Eigen::Vector3d(12.0, 0.0, -0.1));
    EXPECT_EQ(slab.geometry.size, Eigen::Vector3d(26.0, 14.6, 0.2));
    const Element& jamb = scene.elements[1];  // x 0 .. 2.35 at y 1.3
    EXPECT_EQ(jamb.pose.xyz, Eigen::Vector3d(1.175, 1.3, 1.5));
    EXPECT_EQ(jamb.geometry.size, Eigen::Vector3d(2.35, 0.2, 3.0));
    const Element& west = named(scene, "south room 2 west wall panel");
    EXPECT_EQ(west.pose.xyz, Eigen::Vector3d(12.0, -3.8, 1.5));
    EXPECT_EQ(west.geometry.size, Eigen::Vector3d(0.2, 5.0, 3.0));
    const Element& duct = named(scene, "south room 1 branch duct");
    EXPECT_EQ(duct.pose.xyz, Eigen::Vector3d(9.0, -3.5, 2.5));
    EXPECT_EQ(duct.geometry.size, Eigen::Vector3d(0.3, 4.4, 0.3));
    const Element& panel = named(scene, "south room 3 wall panel");
    EXPECT_EQ(panel.pose.xyz, Eigen::Vector3d(18.5, -6.12, 1.5));

    // The first equipment from seed 1's first four draws: near 1.9, far 5.7.
    const double u[3] = {0.5094074428837206, 0.6483593939634306, 0.3828633905082601};
    const Element& equipment = scene.elements[6];
    EXPECT_NEAR(equipment.pose.xyz.x(), 0.8 + (0.5 / 3.0) * 4.4, 5e-7);
    EXPECT_NEAR(equipment.pose.xyz.y(), 1.9 + 3.8 * (0.25 + 0.6 * u[0]), 5e-7);
    EXPECT_NEAR(equipment.geometry.size.x(), 0.6 + 0.5 * u[1], 5e-7);
    EXPECT_NEAR(equipment.geometry.size.y(), 0.5 + 0.4 * u[2], 5e-7);
    EXPECT_NEAR(equipment.pose.xyz.z(), equipment.geometry.size.z() / 2.0, 5e-7);
    // An independent implementation of §5 (Python, CPython round()) gives, exactly:
    EXPECT_EQ(equipment.pose.xyz, Eigen::Vector3d(1.533333, 4.011449, 0.718179));
    EXPECT_EQ(equipment.geometry.size, Eigen::Vector3d(0.92418, 0.653145, 1.436358));
    const Element& fitting = scene.elements[7];
    EXPECT_EQ(fitting.pose.xyz, Eigen::Vector3d(1.533333, 4.618022, 0.22));
    EXPECT_EQ(fitting.geometry.size, Eigen::Vector3d(0.3, 0.24, 0.3));
    EXPECT_EQ(scene.elements[8].pose.xyz, Eigen::Vector3d(3.0, 3.991166, 0.73589));
    EXPECT_EQ(scene.elements[9].geometry.size,
              Eigen::Vector3d(0.972883, 0.714303, 1.426947));
    EXPECT_EQ(scene.elements[10].pose.xyz, Eigen::Vector3d(4.466667, 3.939595, 0.22));
}

TEST(SyntheticStorey, ColoursFromTheClassTable) {
    const Scene scene = storey(1);
    const std::map<std::string, Eigen::Vector4d> expected = {
        {"IfcSlab", {0.5, 0.5, 0.48, 1.0}},
        {"IfcWall", {0.72, 0.69, 0.62, 1.0}},
        {"IfcColumn", {0.55, 0.58, 0.62, 1.0}},
        {"IfcFlowSegment", {0.8, 0.34, 0.1, 1.0}},
        {"IfcFurnishingElement", {0.65, 0.68, 0.72, 1.0}},
        {"IfcBuildingElementProxy", {0.65, 0.68, 0.72, 1.0}},
    };
    for (const Element& e : scene.elements) {
        EXPECT_EQ(e.rgba, expected.at(e.ifc_class)) << e.id;
        EXPECT_TRUE(e.is_static);
        EXPECT_TRUE(e.collision);
        EXPECT_EQ(e.pose.rpy, Eigen::Vector3d::Zero());
        EXPECT_EQ(e.geometry.type, GeometryType::kBox);
    }
}

TEST(SyntheticStorey, SourceAndWorld) {
    StoreyOptions options;
    options.world_name = "my_storey";
    const Scene scene = storey(17, options);
    EXPECT_EQ(scene.source.type, "synthetic");
    EXPECT_EQ(scene.source.generator, "deltaseek_gazebo.synthetic_storey");
    ASSERT_TRUE(scene.source.seed);
    EXPECT_EQ(*scene.source.seed, 17);
    EXPECT_EQ(scene.source.units, "metre");
    EXPECT_EQ(scene.source.geometry_approximation, "primitive_boxes_with_openings");
    EXPECT_EQ(scene.source.layout, "central corridor, rooms both sides");
    EXPECT_EQ(scene.world_name, "my_storey");
    EXPECT_EQ(scene.frame_id, "world");
    EXPECT_EQ(scene.gravity, Eigen::Vector3d(0.0, 0.0, -9.81));
    EXPECT_EQ(storey(1).world_name, "deltaseek_synthetic_storey");
}

TEST(SyntheticStorey, ManifestReadsBackToTheSameElements) {
    const Scene scene = storey(5);
    const std::string text = manifest_yaml(scene);
    const Scene read =
        load_manifest(test::write_temp_file("storey_roundtrip/nominal.yaml", text));
    expect_same_elements(scene, read);
    EXPECT_EQ(read.source.type, "synthetic");
    EXPECT_EQ(read.source.generator, scene.source.generator);
    ASSERT_TRUE(read.source.seed);
    EXPECT_EQ(*read.source.seed, 5);
    EXPECT_EQ(read.source.layout, scene.source.layout);
    EXPECT_EQ(read.source.geometry_approximation, scene.source.geometry_approximation);
    EXPECT_EQ(read.world_name, scene.world_name);
    EXPECT_EQ(read.gravity, scene.gravity);
    // And it writes back to the same bytes.
    EXPECT_EQ(manifest_yaml(read), text);
}

// ---- Property: over seeds and layouts, every corridor-wall door is a gap with no
// wall below 2.09 m over its whole width, and the counts follow the layout.
TEST(SyntheticStorey, EveryDoorLeavesAGap) {
    std::mt19937 rng(2026);
    const auto uniform = [&](double lo, double hi) {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    for (int trial = 0; trial < 60; ++trial) {
        StoreyOptions o;
        o.seed = static_cast<long long>(rng() % 100000);
        if (trial > 0) {  // trial 0: the defaults
            o.rooms_per_side = 1 + static_cast<int>(rng() % 6);
            o.room_width = uniform(1.5, 9.0);
            o.door_width = uniform(0.5, o.room_width - 0.05);
            o.room_depth = uniform(1.5, 8.0);
            o.corridor_width = uniform(1.0, 4.0);
            o.wall_height = uniform(2.2, 4.5);
            o.wall_thickness = uniform(0.05, 0.4);
            o.equipment_per_room = static_cast<int>(rng() % 6);
        }
        const Scene scene = generate_storey(o);
        const double hc = o.corridor_width / 2.0;
        for (const double sign : {1.0, -1.0}) {
            for (int i = 0; i < o.rooms_per_side; ++i) {
                const double centre = i * o.room_width + o.room_width / 2.0;
                // Points across the door's width, inside it by 1 mm (rounding to 6
                // decimals moves an edge by at most 5e-7 m).
                for (int s = 0; s <= 20; ++s) {
                    const double x = centre - o.door_width / 2.0 + 1e-3 +
                                     s * (o.door_width - 2e-3) / 20;
                    for (const Element& e : scene.elements) {
                        if (e.ifc_class != "IfcWall") continue;
                        // The corridor wall's segments, centred on its line (as the
                        // reference's check takes them).
                        const Eigen::Vector3d half = e.geometry.size / 2.0;
                        if (std::abs(e.pose.xyz.y() - sign * hc) > 0.01) continue;
                        if (std::abs(e.pose.xyz.x() - x) > half.x()) continue;
                        EXPECT_GE(vertical_extent(e).bottom, kStoreyDoorHeight - 0.01)
                            << "trial " << trial << ": " << e.name
                            << " blocks the door of " << (sign > 0 ? "north" : "south")
                            << " room " << i << " at x " << x;
                    }
                }
            }
        }
        // Jambs are skipped only when they are 1 cm long or less.
        const double jamb = (o.room_width - o.door_width) / 2.0;
        const int per_room = (jamb > 0.0101 ? 3 : 1) + 2 + o.equipment_per_room +
                             (o.equipment_per_room + 1) / 2 + 2;
        const std::size_t expected =
            1 + 2 * o.rooms_per_side * per_room + 3 + 2 * (o.rooms_per_side + 1);
        EXPECT_EQ(scene.elements.size(), expected) << "trial " << trial;
        for (const Element& e : scene.elements) {
            ASSERT_GE(e.geometry.size.minCoeff(), 0.01) << e.id;
            ASSERT_TRUE(e.pose.xyz.allFinite()) << e.id;
        }
    }
}

TEST(SyntheticStorey, ThreeItemsARoomGive26NPlus6) {
    for (int n = 1; n <= 7; ++n) {
        StoreyOptions o;
        o.rooms_per_side = n;
        EXPECT_EQ(storey(2, o).elements.size(), static_cast<std::size_t>(26 * n + 6))
            << n;
    }
}

// ---- Bad options.

void expect_refused(const StoreyOptions& options, const std::string& message) {
    try {
        generate_storey(options);
        FAIL() << "accepted: " << message;
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), message);
    }
}

TEST(SyntheticStorey, RefusesBadOptions) {
    StoreyOptions o;
    o.rooms_per_side = 0;
    expect_refused(o, "--rooms-per-side: must be a whole number from 1 to 1000, got 0");
    o = {};
    o.rooms_per_side = 1001;
    expect_refused(o,
                   "--rooms-per-side: must be a whole number from 1 to 1000, got 1001");
    o = {};
    o.equipment_per_room = -1;
    expect_refused(o,
                   "--equipment-per-room: must be a whole number from 0 to 100, got -1");
    o = {};
    o.door_width = 6.0;
    expect_refused(o, "--door-width: must be less than the room width 6 m, got 6");
    o = {};
    o.room_width = 1.0;
    expect_refused(o, "--door-width: must be less than the room width 1 m, got 1.3");
    o = {};
    o.wall_height = 2.1;
    expect_refused(o, "--wall-height: must be more than the door height 2.1 m, got 2.1");
    o = {};
    o.room_depth = -5.0;
    expect_refused(o, "--room-depth: must be a positive finite number, got -5");
    o = {};
    o.corridor_width = std::nan("");
    expect_refused(o, "--corridor-width: must be a positive finite number, got nan");
    o = {};
    o.wall_thickness = 0.0;
    expect_refused(o, "--wall-thickness: must be a positive finite number, got 0");
    o = {};
    o.room_width = 1e4;
    expect_refused(o, "--room-width: must be at most 1000 m, got 10000");
    o = {};
    o.world_name = "";
    expect_refused(o, "--world-name: must not be empty");
}

}  // namespace
}  // namespace deltaseek
