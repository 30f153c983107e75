#include "scene/element_yaml.h"
#include "deltaseek/error.h"

#include <filesystem>

namespace deltaseek {
namespace {

Geometry parse_geometry(const yaml::Fields& fields) {
    Geometry geometry;
    const std::string type = fields.string("type");
    if (type == "box") {
        geometry.type = GeometryType::kBox;
    } else if (type == "cylinder") {
        geometry.type = GeometryType::kCylinder;
        geometry.radius = fields.number_in("radius", yaml::kLength);
        geometry.length = fields.number_in("length", yaml::kLength);
        return geometry;
    } else if (type == "sphere") {
        geometry.type = GeometryType::kSphere;
        geometry.radius = fields.number_in("radius", yaml::kLength);
        return geometry;
    } else if (type == "mesh") {
        geometry.type = GeometryType::kMesh;
        // Relative to the YAML file that names it, whether manifest or scenario.
        geometry.mesh_file =
            (std::filesystem::path(fields.file()).parent_path() / fields.string("file"))
                .string();
    } else {
        fields.fail_at(fields.required("type"), "unknown geometry type '" + type +
                                                    "' (expected box, cylinder, sphere "
                                                    "or mesh)");
    }
    geometry.size = fields.vector3("size");
    for (int i = 0; i < 3; ++i) {
        if (geometry.size[i] <= 0.0) {
            fields.fail_at(fields.required("size"),
                           "size needs 3 positive numbers, got [" +
                               std::to_string(geometry.size[0]) + ", " +
                               std::to_string(geometry.size[1]) + ", " +
                               std::to_string(geometry.size[2]) + "]");
        }
    }
    geometry.size = fields.vector3_in("size", yaml::kLength);
    return geometry;
}

}  // namespace

Element parse_element(const yaml::Fields& fields) {
    Element element;
    element.id = fields.string("id");
    const yaml::Fields located(fields.file(), fields.node(),
                               "element " + quote_value(element.id));
    element.line = located.line();
    element.ifc_class = located.string_or("ifc_class", "");
    element.name = located.string_or("name", "");
    const yaml::Fields pose = located.map("pose");
    element.pose.xyz = pose.vector3_in("xyz", yaml::kCoordinate);
    element.pose.rpy = pose.vector3_in_or("rpy", yaml::kAngle, Eigen::Vector3d::Zero());
    element.geometry = parse_geometry(located.map("geometry"));
    if (const auto material = located.optional_map("material")) {
        if (material->has("rgba"))
            element.rgba = material->numbers_in("rgba", 4, yaml::kUnit);
    }
    element.is_static = located.boolean_or("static", true);
    element.collision = located.boolean_or("collision", true);
    return element;
}

}  // namespace deltaseek
