// The synthetic storey (reference-pipeline.md §5). The arithmetic follows the
// reference's order of operations, so every coordinate is the same double before
// rounding (the build does not contract a * b + c into fused multiply-adds).
#include "deltaseek/synthetic_storey.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>

#include "deltaseek/error.h"
#include "io/python_repr.h"
#include "scene/class_rgba.h"

namespace deltaseek {
namespace {

constexpr std::uint64_t kLcgMultiplier = 6364136223846793005ULL;
constexpr std::uint64_t kLcgIncrement = 1442695040888963407ULL;
constexpr double kMinSize = 0.01;      // §5: size entries are clamped to >= 0.01
constexpr double kMinSegment = 0.01;   // §5: wall segments this short are skipped
constexpr double kMaxLength = 1000.0;  // a storey option beyond this is a mistake
constexpr int kMaxRoomsPerSide = 1000;
constexpr int kMaxEquipmentPerRoom = 100;

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

void check_length(const char* option, double value) {
    if (!std::isfinite(value) || !(value > 0.0)) {
        throw InputError(option,
                         "must be a positive finite number, got " + number_text(value));
    }
    if (value > kMaxLength) {
        throw InputError(option, "must be at most " + number_text(kMaxLength) +
                                     " m, got " + number_text(value));
    }
}

void validate(const StoreyOptions& o) {
    if (o.rooms_per_side < 1 || o.rooms_per_side > kMaxRoomsPerSide) {
        throw InputError("--rooms-per-side", "must be a whole number from 1 to " +
                                                 std::to_string(kMaxRoomsPerSide) +
                                                 ", got " +
                                                 std::to_string(o.rooms_per_side));
    }
    if (o.equipment_per_room < 0 || o.equipment_per_room > kMaxEquipmentPerRoom) {
        throw InputError("--equipment-per-room",
                         "must be a whole number from 0 to " +
                             std::to_string(kMaxEquipmentPerRoom) + ", got " +
                             std::to_string(o.equipment_per_room));
    }
    check_length("--room-width", o.room_width);
    check_length("--room-depth", o.room_depth);
    check_length("--corridor-width", o.corridor_width);
    check_length("--wall-height", o.wall_height);
    check_length("--wall-thickness", o.wall_thickness);
    check_length("--door-width", o.door_width);
    if (o.door_width >= o.room_width) {
        throw InputError("--door-width", "must be less than the room width " +
                                             number_text(o.room_width) + " m, got " +
                                             number_text(o.door_width));
    }
    if (o.wall_height <= kStoreyDoorHeight) {
        throw InputError("--wall-height", "must be more than the door height " +
                                              number_text(kStoreyDoorHeight) +
                                              " m, got " + number_text(o.wall_height));
    }
    if (o.world_name.empty()) throw InputError("--world-name", "must not be empty");
}

class StoreyBuilder {
  public:
    explicit StoreyBuilder(Scene& scene) : scene_(scene) {}

    void add(const std::string& ifc_class, std::string name, const Eigen::Vector3d& xyz,
             const Eigen::Vector3d& size) {
        int& count = counts_[ifc_class];
        char id[160];
        std::snprintf(id, sizeof id, "SYN-%s-%04d", ifc_class.c_str(), count);
        ++count;
        Element e;
        e.id = id;
        e.ifc_class = ifc_class;
        e.name = std::move(name);
        for (int i = 0; i < 3; ++i) {
            e.pose.xyz[i] = python_round(xyz[i], 6);
            e.geometry.size[i] = python_round(std::max(size[i], kMinSize), 6);
        }
        e.pose.rpy = Eigen::Vector3d::Zero();
        e.geometry.type = GeometryType::kBox;
        e.rgba = class_rgba(ifc_class);
        e.is_static = true;
        e.collision = true;
        scene_.elements.push_back(std::move(e));
    }

  private:
    Scene& scene_;
    std::map<std::string, int> counts_;
};

// One wall segment from `low` to `high` along axis `along` (0 x, 1 y), centred at
// `fixed` on the other axis, from z_low to z_high; skipped when too short.
struct WallLine {
    int along = 0;
    double fixed = 0.0;
    double thickness = 0.0;
};

void wall_segment(StoreyBuilder& builder, const std::string& name, const WallLine& line,
                  double low, double high, double z_low, double z_high) {
    const double length = high - low;
    if (length <= kMinSegment) return;
    Eigen::Vector3d centre(0.0, 0.0, (z_low + z_high) / 2.0);
    centre[line.along] = (low + high) / 2.0;
    centre[1 - line.along] = line.fixed;
    Eigen::Vector3d size(0.0, 0.0, z_high - z_low);
    size[line.along] = length;
    size[1 - line.along] = line.thickness;
    builder.add("IfcWall", name, centre, size);
}

std::string column_name(int index, double y) {
    char text[64];
    std::snprintf(text, sizeof text, "Column %d at %.1f", index, y);
    return text;
}

}  // namespace

StoreyRandom::StoreyRandom(long long seed)
    : state_(static_cast<std::uint64_t>(seed) * kLcgMultiplier + kLcgIncrement) {}

double StoreyRandom::next() {
    state_ = state_ * kLcgMultiplier + kLcgIncrement;
    return static_cast<double>(state_ >> 11) / 9007199254740992.0;  // 2^53
}

Scene generate_storey(const StoreyOptions& o) {
    validate(o);
    Scene scene;
    scene.source.type = "synthetic";
    scene.source.generator = "deltaseek_gazebo.synthetic_storey";
    scene.source.seed = o.seed;
    scene.source.units = "metre";
    scene.source.geometry_approximation = "primitive_boxes_with_openings";
    scene.source.layout = "central corridor, rooms both sides";
    scene.world_name = o.world_name;
    scene.frame_id = "world";
    scene.gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
    const int e = o.equipment_per_room;
    scene.elements.reserve(1 + 2 * o.rooms_per_side * (7 + e + (e + 1) / 2) + 3 +
                           2 * (o.rooms_per_side + 1));

    StoreyRandom rng(o.seed);
    StoreyBuilder builder(scene);
    const double W = o.room_width;
    const double H = o.wall_height;
    const double t = o.wall_thickness;
    const double span = o.rooms_per_side * W;
    const double hc = o.corridor_width / 2.0;
    const double oy = hc + o.room_depth;

    builder.add("IfcSlab", "Storey slab", {span / 2.0, 0.0, -0.1},
                {span + 2.0, 2.0 * oy + 2.0, 0.2});

    for (const auto& [side, sign] : {std::pair{"north", 1.0}, std::pair{"south", -1.0}}) {
        const double cf = sign * hc;
        const double of = sign * oy;
        for (int i = 0; i < o.rooms_per_side; ++i) {
            const double x0 = i * W;
            const double x1 = x0 + W;
            const std::string room = std::string(side) + " room " + std::to_string(i);

            // The corridor wall carries the door: jambs either side, a lintel above.
            const WallLine corridor{0, cf, t};
            const double door_centre = x0 + W / 2.0;
            const double left = door_centre - o.door_width / 2.0;
            const double right = door_centre + o.door_width / 2.0;
            wall_segment(builder, room + " corridor wall jamb west", corridor, x0, left,
                         0.0, H);
            wall_segment(builder, room + " corridor wall jamb east", corridor, right, x1,
                         0.0, H);
            wall_segment(builder, room + " corridor wall lintel", corridor, left, right,
                         kStoreyDoorHeight, H);
            wall_segment(builder, room + " outer wall panel", WallLine{0, of, t}, x0, x1,
                         0.0, H);
            wall_segment(builder, room + " west wall panel", WallLine{1, x0, t},
                         std::min(cf, of), std::max(cf, of), 0.0, H);

            const double near = cf + sign * 0.6;
            const double far = of - sign * 0.6;
            for (int k = 0; k < e; ++k) {
                const double fraction = (k + 0.5) / e;
                const double x = x0 + 0.8 + fraction * (W - 1.6);
                // §5: four draws, in this order.
                const double y = near + (far - near) * rng.uniform(0.25, 0.85);
                const double width = rng.uniform(0.6, 1.1);
                const double depth = rng.uniform(0.5, 0.9);
                const double height = rng.uniform(0.8, 1.6);
                const std::string slot = std::to_string(k);
                builder.add("IfcFurnishingElement", room + " equipment " + slot,
                            {x, y, height / 2.0}, {width, depth, height});
                if (k % 2 == 0) {
                    builder.add("IfcBuildingElementProxy", room + " low fitting " + slot,
                                {x, y + sign * (depth / 2.0 + 0.28), 0.22},
                                {0.3, 0.24, 0.3});
                }
            }
            builder.add("IfcFlowSegment", room + " branch duct",
                        {x0 + W / 2.0, (cf + far) / 2.0, 2.5},
                        {0.3, std::abs(far - cf), 0.3});
            builder.add("IfcBuildingElementProxy", room + " wall panel",
                        {x0 + 0.5, of - sign * 0.18, 1.5}, {0.5, 0.12, 0.7});
        }
    }

    // The east end wall closes the corridor; its west end stays open.
    wall_segment(builder, "east end wall panel", WallLine{1, span, t}, -oy, oy, 0.0, H);
    builder.add("IfcFlowSegment", "Corridor pipe run", {span / 2.0, -0.6, 2.55},
                {span, 0.22, 0.22});
    builder.add("IfcFlowSegment", "Corridor duct", {span / 2.0, 0.7, 2.45},
                {span, 0.55, 0.4});
    for (int i = 0; i <= o.rooms_per_side; ++i) {
        const double x = i * W;
        for (const double y : {-hc - 0.35, hc + 0.35}) {
            builder.add("IfcColumn", column_name(i, y), {x, y, H / 2.0}, {0.4, 0.4, H});
        }
    }
    return scene;
}

}  // namespace deltaseek
