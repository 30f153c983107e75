#include "deltaseek/ifc_import.h"
#include "io/yaml_fields_yaml.h"
#include "scene/element_yaml.h"

namespace deltaseek {

std::vector<Element> load_overlay(const std::string& path) {
    const yaml::Fields root(path, yaml::load_file(path), "overlay");
    std::vector<Element> elements;
    for (const yaml::Fields& item : root.list_of_maps("elements")) {
        Element element = parse_element(item);
        if (element.geometry.type == GeometryType::kMesh) {
            // The imported manifest is written elsewhere: a mesh path would not follow.
            item.fail("overlay element '" + element.id +
                      "' is a mesh; an overlay adds box, cylinder or sphere elements");
        }
        elements.push_back(std::move(element));
    }
    return elements;
}

}  // namespace deltaseek
