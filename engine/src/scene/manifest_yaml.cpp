#include <filesystem>
#include <unordered_map>

#include "deltaseek/manifest.h"
#include "io/yaml_fields_yaml.h"
#include "scene/element_yaml.h"

namespace deltaseek {
namespace {

// The georeference offset an import subtracted: projected coordinates on Earth stay
// within 1e8 m (its circumference is 4e7 m).
constexpr yaml::Range kGeoreference{-1e8, 1e8, "m"};
// Gravity: the Moon's 1.6 and Jupiter's 25 m/s^2 are inside; 1e3 is a mistake.
constexpr yaml::Range kAcceleration{-1e3, 1e3, "m/s^2"};

SceneSource parse_source(const yaml::Fields& fields) {
    SceneSource source;
    source.type = fields.string_or("type", "");
    source.file = fields.string_or("file", "");
    source.generator = fields.string_or("generator", "");
    if (fields.has("seed")) source.seed = fields.integer("seed");
    source.layout = fields.string_or("layout", "");
    source.ifc_schema = fields.string_or("ifc_schema", "");
    source.units = fields.string_or("units", "metre");
    source.geometry_approximation = fields.string_or("geometry_approximation", "");
    source.origin_offset =
        fields.vector3_in_or("origin_offset", kGeoreference, Eigen::Vector3d::Zero());
    source.skipped_degenerate_products =
        fields.integer_or("skipped_degenerate_products", 0);
    if (source.skipped_degenerate_products < 0) {
        fields.fail_at(fields.required("skipped_degenerate_products"),
                       "'skipped_degenerate_products' must be >= 0");
    }
    source.notes = fields.string_or("notes", fields.string_or("fitout_note", ""));
    if (const auto room = fields.optional_map("room")) {
        SceneRoom r;
        r.id = room->string_or("id", "");
        const Eigen::VectorXd bounds = room->numbers_in("bounds", 4, yaml::kCoordinate);
        const Eigen::VectorXd z = room->numbers_in("z_range", 2, yaml::kCoordinate);
        for (int i = 0; i < 4; ++i) r.bounds[i] = bounds[i];
        r.z_range = {z[0], z[1]};
        r.parent_elements = room->integer_or("parent_elements", 0);
        if (r.parent_elements < 0) {
            room->fail_at(room->required("parent_elements"),
                          "'parent_elements' must be >= 0");
        }
        source.room = r;
    }
    return source;
}

}  // namespace

Scene load_manifest(const std::string& path) {
    const yaml::Fields root(path, yaml::load_file(path), "");
    Scene scene;
    scene.path = path;
    scene.schema_version = root.schema_version();
    if (const auto source = root.optional_map("source"))
        scene.source = parse_source(*source);
    if (const auto world = root.optional_map("world")) {
        scene.world_name = world->string_or("name", "");
        scene.frame_id = world->string_or("frame_id", "world");
        scene.gravity = world->vector3_in_or("gravity", kAcceleration, scene.gravity);
    }
    std::unordered_map<std::string, int> first_line;
    for (const yaml::Fields& item : root.list_of_maps("elements")) {
        Element element = parse_element(item);
        if (const auto [it, inserted] = first_line.emplace(element.id, element.line);
            !inserted) {
            item.fail("duplicate element id '" + element.id + "' (first at line " +
                      std::to_string(it->second) + ")");
        }
        scene.elements.push_back(std::move(element));
    }
    return scene;
}

}  // namespace deltaseek
